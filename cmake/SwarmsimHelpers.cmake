# Helpers that give every component the same shape, one per kind of target.
# Target names follow the folder (docs/development.md, "Target names"):
#   libraries   swarmsim_<component>[_<part>], alias swarmsim::<component>[_<part>]
#   programs    swarmsim-<x> (what users run; `swarmsim` itself)
#   benchmarks  bench-<folder>[-<name>] (bench/<folder>/)
#   tests       <component>_<file>_test (test/<file>_test.cc)

# Compile options shared by every swarmsim target.
function(swarmsim_target_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  if(SWARMSIM_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(SWARMSIM_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# swarmsim_add_library(<component> SOURCES ... [DEPS ...])
# Defines target swarmsim_<component> with alias swarmsim::<component>; its
# public headers are in <dir>/include.
function(swarmsim_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(swarmsim_${name} STATIC ${ARG_SOURCES})
  add_library(swarmsim::${name} ALIAS swarmsim_${name})
  target_include_directories(swarmsim_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                              PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(swarmsim_${name} PUBLIC ${ARG_DEPS})
  set_target_properties(swarmsim_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  swarmsim_target_options(swarmsim_${name})
endfunction()

# swarmsim_add_executable(<name> SOURCES ... [DEPS ...]): an executable in build/bin
# (the common part of programs and benchmarks).
function(swarmsim_add_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  swarmsim_target_options(${name})
endfunction()

# swarmsim_add_program(<name> SOURCES ... [DEPS ...]): a program users run, in
# build/bin; <name> is `swarmsim` or `swarmsim-<x>`.
function(swarmsim_add_program name)
  if(NOT name STREQUAL "swarmsim" AND NOT name MATCHES "^swarmsim-[a-z0-9-]+$")
    message(FATAL_ERROR "program ${name}: programs are named swarmsim-<x> (docs/development.md)")
  endif()
  swarmsim_add_executable(${name} ${ARGN})
endfunction()

# swarmsim_add_module(<m> DESCRIPTOR <sources> [DESCRIPTOR_DEPS ...] AGENT <sources>
#                     [AGENT_DEPS ...]): the three targets of algorithm module <m>
# (docs/development.md, "Adding a module"):
#   swarmsim_<m>_descriptor  its descriptor and parameter table, on the scenario library and
#                            DESCRIPTOR_DEPS only (the command line links every module's)
#   swarmsim_<m>_agent       its agents and their host (MakeHost), on the descriptor, the
#                            agent host and AGENT_DEPS
#   swarmsim-<m>             its program, src/main.cc (agent::ModuleMain)
function(swarmsim_add_module name)
  cmake_parse_arguments(ARG "" "" "DESCRIPTOR;DESCRIPTOR_DEPS;AGENT;AGENT_DEPS" ${ARGN})
  swarmsim_add_library(${name}_descriptor SOURCES ${ARG_DESCRIPTOR}
                       DEPS swarmsim::scenario ${ARG_DESCRIPTOR_DEPS})
  swarmsim_add_library(${name}_agent SOURCES ${ARG_AGENT}
                       DEPS swarmsim::${name}_descriptor swarmsim::agent ${ARG_AGENT_DEPS})
  swarmsim_add_program(swarmsim-${name} SOURCES src/main.cc
                       DEPS swarmsim::${name}_agent swarmsim::module_main)
endfunction()

# swarmsim_add_bench(<folder> [NAME <name>] SOURCES ... [DEPS ...]): a benchmark or
# experiment program of bench/<folder>/, target bench-<folder>[-<name>] in build/bin.
# Benchmarks are not tests: bench/run-all.sh runs them.
function(swarmsim_add_bench folder)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;DEPS" ${ARGN})
  set(target bench-${folder})
  if(ARG_NAME)
    set(target ${target}-${ARG_NAME})
  endif()
  if(NOT target MATCHES "^bench-[a-z0-9-]+$")
    message(FATAL_ERROR "benchmark ${target}: use lower-case words and dashes")
  endif()
  swarmsim_add_executable(${target} SOURCES ${ARG_SOURCES} DEPS ${ARG_DEPS})
endfunction()

# swarmsim_add_test(<name> SOURCES ... [DEPS ...]): a GoogleTest executable in
# build/tests, registered with CTest test by test.
function(swarmsim_add_test name)
  if(NOT SWARMSIM_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gmock GTest::gtest_main)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  swarmsim_target_options(${name})
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 30)
endfunction()
