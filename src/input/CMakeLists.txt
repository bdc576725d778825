add_library(airclay_input STATIC
  frame_checks.cpp
  gesture_thresholds.cpp
  gestures.cpp
  hand_frame.cpp
  hand_pose.cpp
  hand_source.cpp
  leapc_source.cpp
  live_sources.cpp
  openxr_source.cpp
  pen/bent_tip.cpp
  pen/led_blobs.cpp
  pen/orientation_filter.cpp
  pen/pen_kalman.cpp
  pen/opencv_io.cpp
  pen/pen_recording.cpp
  pen/axis_carry.cpp
  pen/camera_acceleration.cpp
  pen/pen_samples.cpp
  pen/pen_tuning.cpp
  pen/still_detector.cpp
  pen/windowed_spread.cpp
  pen/pen_settings.cpp
  pen/sensor_report.cpp
  pen/sensor_unit.cpp
  pen/stereo_capture.cpp
  pen/pen_source.cpp
  pen/pen_setup.cpp
  pen/pen_tip.cpp
  pen/led_identification.cpp
  pen/sensor_gate.cpp
  pen/pen_tracker.cpp
  pen/stereo_calibration.cpp
  pen/stereo_cameras.cpp
  pen/synthetic_rig.cpp
  simulated_hand.cpp
  hand_recording.cpp
  working_volume.cpp
  xr_hand_joints.cpp)
target_link_libraries(airclay_input PUBLIC airclay_core Eigen3::Eigen opencv_core opencv_imgproc opencv_calib3d PRIVATE nlohmann_json::nlohmann_json PkgConfig::OPENXR PkgConfig::HIDAPI ${CMAKE_DL_LIBS})
target_include_directories(airclay_input PUBLIC ${OpenCV_INCLUDE_DIRS})
# OpenCV's image files and cameras in a module loaded on first use (input/pen/opencv_io.hpp): their
# libraries are not loaded at every start. It goes beside the airclay binary.
add_library(airclay_opencv_io MODULE pen/opencv_io_module.cpp)
target_link_libraries(airclay_opencv_io PRIVATE opencv_core opencv_imgcodecs opencv_videoio)
target_include_directories(airclay_opencv_io PRIVATE ${PROJECT_SOURCE_DIR}/src ${OpenCV_INCLUDE_DIRS})
set_target_properties(airclay_opencv_io PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin PREFIX "lib")
target_compile_definitions(airclay_input PRIVATE AIRCLAY_MODULE_DIR="${PROJECT_BINARY_DIR}/bin")
add_dependencies(airclay_input airclay_opencv_io)
