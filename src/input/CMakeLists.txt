add_library(airclay_input STATIC
  hand_frame.cpp
  hand_recording.cpp
  working_volume.cpp)
target_link_libraries(airclay_input PUBLIC airclay_core PRIVATE nlohmann_json::nlohmann_json)
