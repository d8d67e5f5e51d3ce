# fiducial: RAII wrappers around the AprilTag C library (the only files that
# include <apriltag/...>), tag bitmaps generated from the family codes, and
# landing-pad layouts (world.pads as PadSpecs, pad boards).
swarmsim_add_library(fiducial
  SOURCES src/tag_family.cc src/tag_detector.cc src/pad.cc
  DEPS swarmsim::core swarmsim::world)
target_link_libraries(swarmsim_fiducial PRIVATE PkgConfig::APRILTAG)
swarmsim_add_test(fiducial_tag_family_test SOURCES test/tag_family_test.cc DEPS swarmsim::fiducial PkgConfig::APRILTAG)
swarmsim_add_test(fiducial_pad_test SOURCES test/pad_test.cc DEPS swarmsim::fiducial)
