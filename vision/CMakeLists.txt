# vision: the simulated downward camera and the fiducial (AprilTag) layer it
# shares with the landing module. See docs/landing.md.
#   fiducial/  swarmsim_fiducial: the one place that includes AprilTag
#              (families, tag bitmaps, detector + pose), pad layouts, world.pads as pads.
#   camera/    swarmsim_camera_params: engine.camera declared once (light);
#              swarmsim_camera: pinhole camera that renders ground and pads.
add_subdirectory(fiducial)
add_subdirectory(camera)
