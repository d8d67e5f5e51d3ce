# Multi-process integration tests: real processes over real LCM, each run in a
# private network namespace where one can be made (tests/netns-exec.sh).
swarmsim_add_test(integration_test
  SOURCES integration/run_helpers.cc integration/run_test.cc integration/failure_test.cc
          integration/takeoff_test.cc integration/muscop_test.cc
          integration/muscop_run.cc integration/muscop_split_test.cc integration/muscop_scale_test.cc
          integration/check_test.cc integration/terrain_test.cc
          integration/reconfig_test.cc integration/health_test.cc
          integration/progress_test.cc integration/outputs_test.cc integration/osm_buildings_test.cc
  DEPS nlohmann_json::nlohmann_json swarmsim::world)
target_compile_definitions(integration_test PRIVATE SWARMSIM_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
                                                   SWARMSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(integration_test swarmsim swarmsim-engine swarmsim-netsim swarmsim-heartbeat swarmsim-takeoff
                 swarmsim-muscop swarmsim-dem swarmsim-reconfig)
if(TARGET swarmsim-osm-to-geojson)  # osm_buildings_test.cc skips without it
  add_dependencies(integration_test swarmsim-osm-to-geojson)
endif()

# Vision landing through engine (camera) + landing module processes.
swarmsim_add_test(landing_cosim_test
  SOURCES integration/run_helpers.cc integration/landing_test.cc
  DEPS nlohmann_json::nlohmann_json)
target_compile_definitions(landing_cosim_test PRIVATE SWARMSIM_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
                                                      SWARMSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(landing_cosim_test swarmsim swarmsim-engine swarmsim-netsim swarmsim-landing)
# Debug twins against this build, byte for byte (only with SWARMSIM_DEBUG_TWINS).
if(SWARMSIM_DEBUG_TWINS)
  swarmsim_add_test(integration_debug_release_test
    SOURCES integration/run_helpers.cc integration/debug_release_test.cc
    DEPS nlohmann_json::nlohmann_json)
  target_compile_definitions(integration_debug_release_test PRIVATE
    SWARMSIM_BIN_DIR="${CMAKE_BINARY_DIR}/bin" SWARMSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    SWARMSIM_DEBUG_BIN_DIR="${SWARMSIM_DEBUG_TWIN_DIR}/bin")
  add_dependencies(integration_debug_release_test swarmsim_debug_twins
                   ${SWARMSIM_DEBUG_TWIN_PROGRAMS})
endif()

# Cases shared by the C++ libraries and the Python bindings (tests/shared_cases/*.json).
add_subdirectory(shared_cases)

# Lints of the source tree, in `make test`: docs and comments describe the current system
# (check_docs.py), components include only their own and lower layers (check_layers.py);
# lint_selftest shows that each lint fails on a tree that breaks its rule.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME lint_docs COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/lint/check_docs.py
                                ${CMAKE_SOURCE_DIR})
add_test(NAME lint_layers COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/lint/check_layers.py
                                  ${CMAKE_SOURCE_DIR})
add_test(NAME lint_selftest COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/lint/test_lints.py)

# Protocol-timing baselines (tests/baselines/*.json, docs/check.md): `swarmsim check` on
# every scenario each file holds; `make baselines` records them again.
file(GLOB baseline_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/baselines/*.json)
foreach(file ${baseline_files})
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME Baselines.${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/netns-exec.sh $<TARGET_FILE:swarmsim> check
                   --baseline ${file} --out ${CMAKE_BINARY_DIR}/test-runs/baseline_${name})
endforeach()

# The tutorials' shell commands, run as written (docs/tutorials/*.md,
# tests/tutorials/run_tutorial.py), and the runner's own test.
file(GLOB tutorials CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/docs/tutorials/*.md)
foreach(tutorial ${tutorials})
  get_filename_component(name ${tutorial} NAME_WE)
  add_test(NAME tutorial_${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/netns-exec.sh ${Python3_EXECUTABLE}
                   ${CMAKE_CURRENT_SOURCE_DIR}/tutorials/run_tutorial.py ${CMAKE_BINARY_DIR}/bin
                   ${tutorial})
endforeach()
add_test(NAME tutorial_runner_selftest
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tutorials/test_run_tutorial.py)
