# swarmsim-engine. The point-mass model stands in until the rigid-body engine lands.
swarmsim_add_executable(swarmsim-engine
  SOURCES point_mass/point_mass_engine.cc point_mass/main.cc
  DEPS swarmsim::participant_main)
