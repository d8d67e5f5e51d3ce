# The airframe presets and the LiPo curve (plain parameter structs, no physics).
swarmsim_add_library(engine_presets SOURCES src/presets.cc DEPS swarmsim::core)

# engine: the swarm physics library (ODE rigid bodies, autopilot, sensors,
# wind, battery via SUNDIALS, terrain, buildings, faults). See docs/engine.md.
swarmsim_add_library(engine
  SOURCES
    src/autopilot.cc
    src/battery_bank.cc
    src/names.cc
    src/ode_world.cc
    src/proximity.cc
    src/rotors.cc
    src/swarm.cc
    src/swarm_commands.cc
    src/swarm_step.cc
    src/terrain.cc
    src/validation.cc
  DEPS swarmsim::world swarmsim::engine_presets)
# -O3: the per-UAV step relies on GCC inlining Eigen's quaternion rotation and small
# solves, which it does not at -O2 (18 % slower per UAV-step). Results are the same.
target_compile_options(swarmsim_engine PRIVATE -O3)
target_link_libraries(swarmsim_engine PRIVATE PkgConfig::ODE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared)

# The declaration of the scenario's `engine:` section (EngineTable), without the
# simulator: the scenario catalogue links it.
swarmsim_add_library(engine_section SOURCES src/scenario_section.cc
                     DEPS swarmsim::camera_params swarmsim::world swarmsim::engine_presets)

# Tests of internal pieces see the private headers in src/.
# swarmsim_engine_test(foo) builds test/foo_test.cc as engine_foo_test.
function(swarmsim_engine_test name)
  swarmsim_add_test(engine_${name}_test SOURCES test/${name}_test.cc DEPS swarmsim::engine)
  if(TARGET engine_${name}_test)
    target_include_directories(engine_${name}_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  endif()
endfunction()

swarmsim_engine_test(battery_bank)
swarmsim_engine_test(rotors)
swarmsim_engine_test(ode_world)
if(TARGET engine_ode_world_test)  # compares against raw ODE
  target_link_libraries(engine_ode_world_test PRIVATE PkgConfig::ODE)
endif()
swarmsim_engine_test(autopilot)
swarmsim_engine_test(proximity)
swarmsim_engine_test(gauss_markov)
swarmsim_engine_test(swarm)
swarmsim_engine_test(faults)
swarmsim_engine_test(determinism)
swarmsim_add_test(engine_scenario_section_test SOURCES test/scenario_section_test.cc
                  DEPS swarmsim::engine swarmsim::engine_section)

# The engine on the bus (swarmsim/engine/participant.h), and its program.
swarmsim_add_library(engine_participant
  SOURCES src/participant/engine_participant.cc src/participant/engine_config_from_scenario.cc
          src/participant/camera_publisher.cc src/participant/make_engine_model.cc
  DEPS swarmsim::engine swarmsim::engine_section swarmsim::cosim swarmsim::scenario swarmsim::camera
       swarmsim::fiducial)
swarmsim_add_executable(swarmsim-engine SOURCES src/main.cc
  DEPS swarmsim::engine_participant swarmsim::participant_main)
