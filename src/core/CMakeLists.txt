add_library(airclay_core STATIC
  atomic_file.cpp
  bvh.cpp
  deformation_files.cpp
  gltf_io.cpp
  input_file.cpp
  json_text.cpp
  log.cpp
  math.cpp
  memory_policy.cpp
  mesh_build.cpp
  mesh_checks.cpp
  mesh_file_scan.cpp
  mesh_io.cpp
  message_text.cpp
  output_paths.cpp
  polygon.cpp)
target_include_directories(airclay_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(airclay_core PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_ENABLE_EXPERIMENTAL)
target_link_libraries(airclay_core PUBLIC OpenMeshCore glm::glm PRIVATE TinyGLTF::TinyGLTF)
