add_library(airclay_scene STATIC
  autosave.cpp
  command.cpp
  edit_commands.cpp
  picking.cpp
  components.cpp
  scene.cpp
  scene_commands.cpp
  scene_file.cpp
  systems.cpp)
target_link_libraries(airclay_scene PUBLIC airclay_core airclay_modelling nlohmann_json::nlohmann_json)
