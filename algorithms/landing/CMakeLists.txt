# landing: vision landing on AprilTag pads (the thesis §8). See docs/landing.md.

# The `module: landing` descriptor, its parameter table and checks, for the scenario catalogue;
# the landing agents and their host (MakeHost); the program.
swarmsim_add_module(landing
  DESCRIPTOR src/descriptor.cc src/landing_params.cc
  AGENT src/landing_module_agent.cc src/host.cc
  AGENT_DEPS swarmsim::landing swarmsim::camera_params swarmsim::world)

# Pad detection and Algorithms 8.1 / 8.2 on the agent interface.
swarmsim_add_library(landing
  SOURCES src/pad_detector.cc src/landing_agent.cc
  DEPS swarmsim::landing_descriptor swarmsim::fiducial swarmsim::camera_params swarmsim::agent)

swarmsim_add_test(landing_pad_detector_test SOURCES test/pad_detector_test.cc
                  DEPS swarmsim::landing swarmsim::camera)
# Closed loop on the engine's physics and the camera renderer (test/closed_loop.h).
swarmsim_add_test(landing_agent_test SOURCES test/landing_agent_test.cc
                  DEPS swarmsim::landing swarmsim::camera swarmsim::engine)
swarmsim_add_test(landing_strategies_test SOURCES test/strategies_test.cc
                  DEPS swarmsim::landing swarmsim::camera swarmsim::engine)
# The module in the in-process test bed (agents, engine and channel in the real lockstep).
swarmsim_add_test(landing_module_test SOURCES test/landing_module_test.cc
                  DEPS swarmsim::landing_agent swarmsim::test_bed)
