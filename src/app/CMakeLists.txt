add_library(airclay_app STATIC
  cli_boolean.cpp
  cli_info.cpp
  cli_render.cpp
  cli_replay.cpp
  cli_run.cpp
  cli_deform.cpp
  cli_subdivide.cpp
  cli_surface.cpp
  cli_pen_accuracy.cpp
  cli_track.cpp
  cli_pen_tune.cpp
  cli_pen_setup.cpp
  pen_config.cpp
  common.cpp
  config_file.cpp
  document.cpp
  cli_progress.cpp
  panel.cpp
  view_controls.cpp
  view_options.cpp
  file_dialog.cpp
  window_app.cpp
  window_document.cpp
  window_keys.cpp
  modal_transform.cpp
  stereo_ui.cpp)
target_link_libraries(airclay_app PUBLIC airclay_render airclay_interaction airclay_input glfw CLI11::CLI11 PkgConfig::IMGUI)
target_compile_definitions(airclay_app PRIVATE AIRCLAY_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets"
                                               AIRCLAY_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")

add_executable(airclay main.cpp)
target_link_libraries(airclay PRIVATE airclay_app)
set_target_properties(airclay PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
