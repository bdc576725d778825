find_package(GTest REQUIRED)
include(GoogleTest)

# CGAL's sample meshes (Debian package libcgal-demo), unpacked into the build tree, never copied into
# the repository.
set(CGAL_DATA_TARBALL /usr/share/doc/libcgal-dev/data.tar.gz)
set(CGAL_DATA_DIR ${CMAKE_BINARY_DIR}/cgal-data/data/meshes)
if(NOT EXISTS ${CGAL_DATA_DIR}/cow.off)
  if(NOT EXISTS ${CGAL_DATA_TARBALL})
    message(FATAL_ERROR "tests need CGAL's sample meshes: install libcgal-demo (scripts/install-deps.sh)")
  endif()
  file(ARCHIVE_EXTRACT INPUT ${CGAL_DATA_TARBALL} DESTINATION ${CMAKE_BINARY_DIR}/cgal-data PATTERNS data/meshes)
endif()
get_filename_component(SHARED_DATA_DIR ${PROJECT_SOURCE_DIR}/../shared/data ABSOLUTE)

# Tests render through lavapipe with the Khronos validation layer forced on (for the GoogleTest
# executables test_main.cpp sets the same).
set(AIRCLAY_TEST_ENV
  "VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json"
  "AIRCLAY_VALIDATION=1"
  "XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/xdg-runtime"
  "XDG_CONFIG_HOME=${CMAKE_BINARY_DIR}/test-output/config-home"
  "XDG_STATE_HOME=${CMAKE_BINARY_DIR}/test-output/state-home")
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/xdg-runtime)
file(CHMOD ${CMAKE_BINARY_DIR}/xdg-runtime DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)

# A scripted OpenXR runtime (tests/xr_runtime) for the OpenXR hand source: the tests point the real
# loader at its manifest with XR_RUNTIME_JSON.
add_library(airclay_fake_xr_runtime MODULE xr_runtime/fake_xr_runtime.cpp)
target_link_libraries(airclay_fake_xr_runtime PRIVATE PkgConfig::OPENXR)
set_target_properties(airclay_fake_xr_runtime PROPERTIES CXX_VISIBILITY_PRESET hidden)
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/fake_xr_runtime.json
     CONTENT "{\"file_format_version\": \"1.0.0\", \"runtime\": {\"name\": \"airclay test runtime\", \"library_path\": \"$<TARGET_FILE:airclay_fake_xr_runtime>\"}}\n")

# A stand-in libLeapC.so (tests/leapc_fake) for the Ultraleap hand source, found through AIRCLAY_LEAPC.
add_library(airclay_fake_leapc MODULE leapc_fake/fake_leapc.cpp)
target_include_directories(airclay_fake_leapc PRIVATE ${PROJECT_SOURCE_DIR}/src)
set_target_properties(airclay_fake_leapc PROPERTIES CXX_VISIBILITY_PRESET hidden)

function(airclay_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/test_main.cpp)
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    AIRCLAY_CGAL_DATA="${CGAL_DATA_DIR}"
    AIRCLAY_SHARED_DATA="${SHARED_DATA_DIR}"
    AIRCLAY_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    AIRCLAY_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
    AIRCLAY_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets"
    AIRCLAY_BINARY="$<TARGET_FILE:airclay>"
    AIRCLAY_TEST_OUTPUT="${CMAKE_BINARY_DIR}/test-output"
    AIRCLAY_XDG_RUNTIME="${CMAKE_BINARY_DIR}/xdg-runtime"
    AIRCLAY_FAKE_XR_RUNTIME="${CMAKE_BINARY_DIR}/fake_xr_runtime.json"
    AIRCLAY_FAKE_LEAPC="$<TARGET_FILE:airclay_fake_leapc>")
  # The environment (lavapipe, validation) is set by test_main.cpp: gtest_discover_tests cannot pass
  # a list-valued ENVIRONMENT property.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30)
endfunction()
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/test-output)

airclay_test(unit_core
  SOURCES unit/mesh_io_test.cpp unit/mesh_checks_test.cpp unit/bad_input_test.cpp unit/bvh_test.cpp unit/mesh_build_test.cpp
          unit/memory_policy_test.cpp unit/polygon_test.cpp unit/safe_write_test.cpp
  LIBS airclay_core)
airclay_test(unit_modelling
  SOURCES unit/local_edits_test.cpp unit/mesh_intersection_test.cpp unit/boolean_test.cpp
          unit/coplanar_boolean_test.cpp unit/rounding_snap_test.cpp unit/face_frame_test.cpp unit/deformation_test.cpp unit/deformation_proxy_test.cpp unit/deformation_experiments_test.cpp
          unit/subdivision_test.cpp unit/stroke_fit_test.cpp unit/sketch_network_test.cpp unit/sketch_surface_test.cpp unit/sketch_assets_test.cpp unit/sketch_hand_drawn_test.cpp unit/triquadrify_test.cpp
  LIBS airclay_modelling)
# Against the peer: CGAL's corefinement, a test-only dependency (its own binary: CGAL's Boolean headers
# are slow to compile).
airclay_test(boolean_vs_cgal
  SOURCES unit/boolean_vs_cgal_test.cpp unit/figure_4_14_test.cpp
  LIBS airclay_modelling CGAL::CGAL)
# The deformation beside CGAL's Surface_mesh_deformation (ARAP, SRE-ARAP): the quality table.
airclay_test(deformation_vs_cgal
  SOURCES unit/deformation_vs_cgal_test.cpp
  LIBS airclay_modelling CGAL::CGAL)
# glTF in and out, read back by a second reader (assimp, a test-only dependency) and tried on the
# Khronos samples of Debian's assimp-testmodels and on Blender's own export.
find_package(assimp REQUIRED)
airclay_test(gltf_tests
  SOURCES unit/gltf_test.cpp
  LIBS airclay_scene assimp::assimp)
airclay_test(unit_scene
  SOURCES unit/registry_test.cpp unit/commands_test.cpp unit/scene_file_test.cpp unit/picking_test.cpp unit/autosave_test.cpp
  LIBS airclay_scene)
airclay_test(unit_render
  SOURCES unit/camera_test.cpp unit/mesh_geometry_test.cpp unit/stereo_camera_test.cpp unit/hands_test.cpp
  LIBS airclay_render)
airclay_test(unit_input
  SOURCES unit/gestures_test.cpp unit/openxr_test.cpp unit/leapc_test.cpp unit/pen_test.cpp unit/pen_room_test.cpp unit/sensor_gate_test.cpp unit/pen_drift_test.cpp unit/pen_timing_test.cpp unit/pen_outlier_test.cpp unit/pen_other_cameras_test.cpp unit/pen_filter_test.cpp unit/pen_tuning_test.cpp unit/sensor_unit_test.cpp unit/stereo_capture_test.cpp unit/pen_setup_test.cpp
  LIBS airclay_input nlohmann_json::nlohmann_json opencv_imgcodecs)
add_dependencies(unit_input airclay_fake_xr_runtime airclay_fake_leapc)
airclay_test(unit_interaction
  SOURCES unit/grab_test.cpp unit/local_tools_test.cpp unit/boolean_tool_test.cpp unit/boolean_hands_test.cpp
          unit/deform_hands_test.cpp unit/sketch_tool_test.cpp
  LIBS airclay_interaction)
airclay_test(unit_app
  SOURCES unit/view_controls_test.cpp unit/config_file_test.cpp unit/document_test.cpp unit/window_keys_test.cpp
          unit/modal_transform_test.cpp unit/stereo_ui_test.cpp
  LIBS airclay_app)
airclay_test(render_tests
  SOURCES render/render_test.cpp render/stereo_render_test.cpp render/cues_render_test.cpp render/image_compare.cpp
          render/sketch_gallery_test.cpp
  LIBS airclay_render airclay_interaction)
add_dependencies(render_tests airclay)
airclay_test(cli_tests
  SOURCES cli/cli_test.cpp cli/cli_files_test.cpp cli/cli_reliability_test.cpp
  LIBS airclay_scene)
add_dependencies(cli_tests airclay)

# The window: the application starts under a virtual X server, draws frames, exits 0. The server is
# told not to reset when its last client goes (-noreset): a test that starts a second airclay after
# the first exited could meet the server mid-reset ("GLFW could not initialise", 2026-12-17).
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME window.starts_draws_and_exits
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24 -noreset" $<TARGET_FILE:airclay> run --frames 30 --size 800x600)
  set_tests_properties(window.starts_draws_and_exits PROPERTIES ENVIRONMENT "${AIRCLAY_TEST_ENV}" TIMEOUT 120)
  # A recorded session played in the window: the grab moves the cube live, cues and link are drawn.
  add_test(NAME window.plays_recorded_hands
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24 -noreset" $<TARGET_FILE:airclay> run --frames 40 --size 640x480
                   --layout ortho-cues --hands ${PROJECT_SOURCE_DIR}/assets/sessions/grab_move_release.jsonl)
  set_tests_properties(window.plays_recorded_hands PROPERTIES ENVIRONMENT "${AIRCLAY_TEST_ENV}" TIMEOUT 120)
  # Swapchain recreation: the window is resized (and nearly closed to a point) while it draws.
  add_test(NAME window.survives_resizing
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24 -noreset" ${CMAKE_CURRENT_SOURCE_DIR}/window/resize_test.sh
                   $<TARGET_FILE:airclay>)
  set_tests_properties(window.survives_resizing PROPERTIES ENVIRONMENT "${AIRCLAY_TEST_ENV}" TIMEOUT 180)
  # No hand sensor here: --hands sensor says so once per sensor and falls back to the simulated hand;
  # with the scripted OpenXR runtime it takes OpenXR's hands until the runtime ends the session.
  add_test(NAME window.sensor_fallback_and_recording
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24 -noreset" ${CMAKE_CURRENT_SOURCE_DIR}/window/sensor_fallback_test.sh
                   $<TARGET_FILE:airclay> ${CMAKE_BINARY_DIR}/fake_xr_runtime.json $<TARGET_FILE:airclay_fake_leapc>)
  set_tests_properties(window.sensor_fallback_and_recording PROPERTIES ENVIRONMENT "${AIRCLAY_TEST_ENV}" TIMEOUT 120)
  # A Boolean in the window: select two, compute in the background, preview, apply, save.
  add_test(NAME window.boolean_preview_and_apply
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24 -noreset" ${CMAKE_CURRENT_SOURCE_DIR}/window/boolean_test.sh
                   $<TARGET_FILE:airclay>)
  set_tests_properties(window.boolean_preview_and_apply PROPERTIES ENVIRONMENT "${AIRCLAY_TEST_ENV}" TIMEOUT 120)
  # The pen in the window: a recording tracked and played, then live devices missing.
  add_test(NAME window.pen_recording_and_missing_devices
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24 -noreset" ${CMAKE_CURRENT_SOURCE_DIR}/window/pen_test.sh
                   $<TARGET_FILE:airclay>)
  set_tests_properties(window.pen_recording_and_missing_devices PROPERTIES ENVIRONMENT "${AIRCLAY_TEST_ENV}" TIMEOUT 120)
  # Sketching in the window: a file's strokes drawn, then a loop drawn with the mouse and undone.
  add_test(NAME window.sketch_strokes_mouse_and_undo
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24 -noreset" ${CMAKE_CURRENT_SOURCE_DIR}/window/sketch_test.sh
                   $<TARGET_FILE:airclay>)
  set_tests_properties(window.sketch_strokes_mouse_and_undo PROPERTIES ENVIRONMENT "${AIRCLAY_TEST_ENV}" TIMEOUT 120)
  # The windows a person meets, driven by xdotool (tests/window/document_helpers.sh): the document
  # (unsaved changes and the quit prompt, Save As on a shipped scene, Open / Import / Export through
  # the in-window dialog, recovery after SIGKILL; close_window presses the close button), the keys
  # from one table, moving with mouse and keys, the numpad's views, the simulated hand at 10 frames a
  # second, the sketch panel off the drawing area.
  find_package(X11 REQUIRED)
  add_executable(airclay_close_window window/close_window.cpp)
  target_link_libraries(airclay_close_window PRIVATE X11::X11)
  function(airclay_window_test name script)
    add_test(NAME window.${name}
             COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24 -noreset" ${CMAKE_CURRENT_SOURCE_DIR}/window/${script}
                     $<TARGET_FILE:airclay> $<TARGET_FILE:airclay_close_window>)
    set_tests_properties(window.${name} PROPERTIES ENVIRONMENT "${AIRCLAY_TEST_ENV}" TIMEOUT 180 RESOURCE_LOCK xvfb)
  endfunction()
  foreach(t quit save_as files recovery)
    airclay_window_test(document_${t} document_${t}_test.sh)
  endforeach()
  airclay_window_test(keys_from_one_table keys_test.sh)
  airclay_window_test(move_turn_scale_with_mouse_and_keys transform_test.sh)
  airclay_window_test(numpad_views_and_framing views_test.sh)
  airclay_window_test(simulated_hand_circle_at_ten_frames_a_second hand_circle_test.sh)
  airclay_window_test(sketch_panel_keeps_off_the_drawing_area sketch_panel_test.sh)
  airclay_window_test(object_panel_numbers object_panel_test.sh)
  # xvfb-run -a picks a free display by looking, so two starting at once can pick the same one: the
  # window tests take turns.
  set_tests_properties(window.starts_draws_and_exits window.plays_recorded_hands window.survives_resizing
                       window.sensor_fallback_and_recording window.boolean_preview_and_apply
                       window.pen_recording_and_missing_devices window.sketch_strokes_mouse_and_undo
                       PROPERTIES RESOURCE_LOCK xvfb)
else()
  message(WARNING "xvfb-run not found: the window test is not registered (install xvfb)")
endif()

add_subdirectory(bench)
