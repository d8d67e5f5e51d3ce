# camera: the simulated downward pinhole camera (ground + pads renderer).
#   swarmsim_camera_params: its parameters, engine.camera's declaration (CameraTable)
#                           and its mounting; core only, so the scenario schema links it.
#   swarmsim_camera:        intrinsics, pose and projection, the scene, the renderer (OpenCV).
swarmsim_add_library(camera_params SOURCES src/camera_params.cc DEPS swarmsim::core)
swarmsim_add_library(camera
  SOURCES src/camera_model.cc src/scene.cc src/renderer.cc
  DEPS swarmsim::camera_params swarmsim::fiducial)
target_link_libraries(swarmsim_camera PRIVATE opencv_core opencv_imgproc)
swarmsim_add_test(camera_renderer_test SOURCES test/renderer_test.cc DEPS swarmsim::camera)
swarmsim_add_test(camera_params_test SOURCES test/camera_params_test.cc DEPS swarmsim::camera_params)
