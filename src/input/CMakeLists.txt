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
  pen/pen_recording.cpp
  pen/axis_carry.cpp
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
  pen/pen_tracker.cpp
  pen/stereo_calibration.cpp
  pen/stereo_cameras.cpp
  pen/synthetic_rig.cpp
  simulated_hand.cpp
  hand_recording.cpp
  working_volume.cpp
  xr_hand_joints.cpp)
target_link_libraries(airclay_input PUBLIC airclay_core Eigen3::Eigen ${OpenCV_LIBS} PRIVATE nlohmann_json::nlohmann_json PkgConfig::OPENXR PkgConfig::HIDAPI ${CMAKE_DL_LIBS})
target_include_directories(airclay_input PUBLIC ${OpenCV_INCLUDE_DIRS})
