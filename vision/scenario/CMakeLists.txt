# vision_scenario: the scenario's pads and camera as vision types (engine and landing module).
swarmsim_add_library(vision_scenario SOURCES src/vision_scenario.cc
                     DEPS swarmsim::fiducial swarmsim::camera swarmsim::scenario)
swarmsim_add_test(vision_scenario_test SOURCES test/vision_scenario_test.cc
                  DEPS swarmsim::vision_scenario swarmsim::world)
