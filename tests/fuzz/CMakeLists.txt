# libFuzzer harnesses, one a reader (AIRCLAY_FUZZ, clang, with AIRCLAY_SANITIZE): scripts/sanitize
# builds and runs them on the seeds of corpus/<harness>/.
function(airclay_fuzzer name library)
  add_executable(${name}_fuzz ${name}_fuzz.cpp)
  target_link_libraries(${name}_fuzz PRIVATE ${library})
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name}_fuzz PRIVATE AIRCLAY_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
endfunction()
airclay_fuzzer(mesh_reader airclay_core)
airclay_fuzzer(json airclay_core)
airclay_fuzzer(deformation_files airclay_core)
airclay_fuzzer(scene airclay_scene)
airclay_fuzzer(curve_network airclay_modelling)
airclay_fuzzer(hand_recording airclay_input)
airclay_fuzzer(pen_recording airclay_input)
add_custom_target(fuzzers DEPENDS mesh_reader_fuzz json_fuzz deformation_files_fuzz scene_fuzz curve_network_fuzz
                                  hand_recording_fuzz pen_recording_fuzz)
