add_library(airclay_interaction STATIC
  boolean_hand_system.cpp
  boolean_tool.cpp
  deform_system.cpp
  grab_system.cpp
  grasp_system.cpp
  hand_tools.cpp
  local_edit_system.cpp
  navigation_system.cpp
  sketch_tool.cpp
  tools.cpp)
target_link_libraries(airclay_interaction PUBLIC airclay_scene airclay_input airclay_modelling Threads::Threads)
