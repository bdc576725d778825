add_library(airclay_render STATIC
  camera.cpp
  frame.cpp
  frame_images.cpp
  grid.cpp
  mesh_geometry.cpp
  stereo_camera.cpp
  stereo_setup.cpp
  view_settings.cpp
  eye_images.cpp
  compositor.cpp
  cues.cpp
  ortho_layout.cpp
  offscreen_target.cpp
  png.cpp
  scene_renderer.cpp
  swapchain_target.cpp
  ui_overlay.cpp
  vk/buffer.cpp
  vk/check.cpp
  vk/context.cpp
  vk/descriptors.cpp
  vk/sampler.cpp
  vk/image.cpp
  vk/pipeline.cpp)
target_link_libraries(airclay_render PUBLIC airclay_scene airclay_input airclay_interaction Vulkan::Vulkan PRIVATE airclay_shaders PkgConfig::STB PkgConfig::IMGUI)
