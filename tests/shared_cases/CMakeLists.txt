# The shared cases of the C++ libraries and their Python bindings: the JSON files
# here are asserted by these tests and by bindings/python/tests/test_core_shared_cases.py.
swarmsim_add_test(shared_cases_test
  SOURCES assignment_cases_test.cc conflict_cases_test.cc channel_cases_test.cc dem_cases_test.cc
          random_cases_test.cc
  DEPS swarmsim::formation swarmsim::assignment swarmsim::takeoff swarmsim::netsim swarmsim::world
       swarmsim::core nlohmann_json::nlohmann_json)
target_compile_definitions(shared_cases_test PRIVATE SWARMSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
