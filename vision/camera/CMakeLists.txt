# camera: the simulated downward pinhole camera (ground + pads renderer).
swarmsim_add_library(camera
  SOURCES src/camera_params.cc src/camera_model.cc src/scene.cc src/renderer.cc
  DEPS swarmsim::core swarmsim::fiducial)
target_link_libraries(swarmsim_camera PRIVATE opencv_core opencv_imgproc)
swarmsim_add_test(camera_renderer_test SOURCES test/renderer_test.cc DEPS swarmsim::camera)
