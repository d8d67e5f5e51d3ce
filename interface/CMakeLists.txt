# The message interface: LCM types generated for C++ and Python, channel
# names, the co-simulation participant library and the scenario reader.

file(GLOB SWARMSIM_LCM_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lcmtypes/*.lcm)
set(GEN_DIR ${CMAKE_BINARY_DIR}/generated)
set(GEN_CPP_HEADERS)
set(GEN_PY_FILES)
foreach(lcm_file ${SWARMSIM_LCM_FILES})
  get_filename_component(type_name ${lcm_file} NAME_WE)
  list(APPEND GEN_CPP_HEADERS ${GEN_DIR}/cpp/swarmsim/${type_name}.hpp)
  list(APPEND GEN_PY_FILES ${GEN_DIR}/python/swarmsim_lcm/${type_name}.py)
endforeach()

# lcm-gen writes one header per type; Python types go to package swarmsim_lcm
# so that they do not shadow the swarmsim Python package.
add_custom_command(
  OUTPUT ${GEN_CPP_HEADERS} ${GEN_PY_FILES}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${GEN_DIR}/cpp ${GEN_DIR}/python
  COMMAND ${LCM_GEN} --cpp --cpp-hpath ${GEN_DIR}/cpp ${SWARMSIM_LCM_FILES}
  COMMAND ${LCM_GEN} --python --ppath ${GEN_DIR}/python/tmp ${SWARMSIM_LCM_FILES}
  COMMAND ${CMAKE_COMMAND} -E rename ${GEN_DIR}/python/tmp/swarmsim ${GEN_DIR}/python/swarmsim_lcm
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${GEN_DIR}/python/tmp
  DEPENDS ${SWARMSIM_LCM_FILES}
  COMMENT "Generating LCM types for C++ and Python"
  VERBATIM)
add_custom_target(swarmsim_lcmtypes DEPENDS ${GEN_CPP_HEADERS} ${GEN_PY_FILES})

add_library(swarmsim_interface INTERFACE)
add_library(swarmsim::interface ALIAS swarmsim_interface)
add_dependencies(swarmsim_interface swarmsim_lcmtypes)
target_include_directories(swarmsim_interface SYSTEM INTERFACE ${GEN_DIR}/cpp)
target_include_directories(swarmsim_interface INTERFACE ${GEN_DIR}/version ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarmsim_interface INTERFACE PkgConfig::LCM)

configure_file(src/version.h.in ${GEN_DIR}/version/swarmsim/interface/version.h @ONLY)

swarmsim_add_library(cosim
  SOURCES
    src/cosim/memory_transport.cc
    src/cosim/lcm_transport.cc
    src/cosim/lossy_transport.cc
    src/cosim/inbox.cc
    src/cosim/outbox.cc
    src/cosim/participant.cc
    src/cosim/coordinator.cc
  DEPS swarmsim::interface nlohmann_json::nlohmann_json Threads::Threads)

swarmsim_add_library(scenario
  SOURCES
    src/scenario/schema.cc
    src/scenario/scenario_schema.cc
    src/scenario/scenario.cc
    src/scenario/schema_markdown.cc
  DEPS yaml-cpp nlohmann_json::nlohmann_json)

swarmsim_add_library(participant_main
  SOURCES src/cosim/participant_main.cc
  DEPS swarmsim::cosim swarmsim::scenario CLI11::CLI11)

swarmsim_add_test(cosim_test
  SOURCES test/inbox_test.cc test/participant_test.cc
  DEPS swarmsim::cosim)
swarmsim_add_test(scenario_test
  SOURCES test/scenario_test.cc
  DEPS swarmsim::scenario)
