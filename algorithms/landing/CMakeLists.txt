# landing: pad detection and marker selection for vision landing (thesis ch. 8).
# See docs/landing.md.
swarmsim_add_library(landing SOURCES src/pad_detector.cc src/landing_agent.cc
                     DEPS swarmsim::fiducial swarmsim::camera swarmsim::engine)
swarmsim_add_test(landing_pad_detector_test SOURCES test/pad_detector_test.cc
                  DEPS swarmsim::landing swarmsim::camera)
swarmsim_add_test(landing_agent_test SOURCES test/landing_agent_test.cc
                  DEPS swarmsim::landing swarmsim::camera swarmsim::engine)
swarmsim_add_test(landing_strategies_test SOURCES test/strategies_test.cc
                  DEPS swarmsim::landing swarmsim::camera swarmsim::engine)

# The landing agents as a module process (docs/landing.md).
swarmsim_add_library(landing_agent SOURCES main/landing_module_agent.cc
                     DEPS swarmsim::landing swarmsim::agent)
target_include_directories(swarmsim_landing_agent PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/main)
swarmsim_add_executable(swarmsim-landing SOURCES main/main.cc
                        DEPS swarmsim::landing_agent swarmsim::participant_main)

# The `module: landing` descriptor (parameters, checks, bus commands), for the scenario catalogue.
swarmsim_add_library(landing_descriptor SOURCES src/descriptor.cc DEPS swarmsim::scenario)
