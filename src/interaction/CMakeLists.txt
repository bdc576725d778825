add_library(airclay_interaction STATIC
  grab_system.cpp)
target_link_libraries(airclay_interaction PUBLIC airclay_scene airclay_input)
