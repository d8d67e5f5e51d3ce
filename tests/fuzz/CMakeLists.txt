# Fuzz targets (docs/development.md, "Fuzzing"). Each <name>_fuzz.cc defines
# LLVMFuzzerTestOneInput for one reader of outside input. Built two ways:
#   SWARMSIM_FUZZ (preset `fuzz`, clang, `make fuzz`): bin/fuzz-<name>, a libFuzzer program
#       with ASan and UBSan; tests/fuzz/run.sh runs each on its seed corpus.
#   otherwise (with the tests): tests/fuzz-<name>, replay_main.cc, which runs the seed corpus
#       and the stored inputs once; CTest test Fuzz.<name>.
# The seed corpus is the repository's own files of the target's format, found in the folders
# listed here when the fuzzer or the test runs, plus tests/fuzz/<name>/ (seeds no repository
# file provides, and crash-* inputs that once failed: regression inputs).

set(fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(fuzz_list ${CMAKE_BINARY_DIR}/fuzz-targets.txt)
file(WRITE ${fuzz_list} "")
add_custom_target(fuzz-all)

# The LCM types, one X(type) each, for lcm_messages_fuzz.cc.
set(lcm_x "")
foreach(type ${SWARMSIM_LCM_TYPE_NAMES})
  string(APPEND lcm_x " X(${type})")
  string(APPEND lcm_includes "#include \"swarmsim/${type}.hpp\"\n")
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/gen/fuzz_lcmtypes.h
     CONTENT "#pragma once\n${lcm_includes}#define SWARMSIM_FUZZ_LCM_TYPES(X)${lcm_x}\n")

add_library(swarmsim_fuzz_input STATIC fuzz_input.cc)
swarmsim_target_options(swarmsim_fuzz_input)

# swarmsim_add_fuzz_target(<name> [EXT <endings>] [SEEDS <folders>] DEPS ...): fuzz-<name>
# from <name>_fuzz.cc; its seeds are the files of SEEDS (source-relative folders) whose names
# end in one of EXT, and tests/fuzz/<name>/.
function(swarmsim_add_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "EXT;SEEDS;DEPS" ${ARGN})
  set(target fuzz-${name})
  if(SWARMSIM_FUZZ)
    add_executable(${target} ${name}_fuzz.cc)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${target} ${name}_fuzz.cc replay_main.cc)
    set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  endif()
  target_link_libraries(${target} PRIVATE swarmsim_fuzz_input swarmsim::core ${ARG_DEPS})
  target_include_directories(${target} PRIVATE ${fuzz_dir} ${CMAKE_CURRENT_BINARY_DIR}/gen)
  target_compile_definitions(${target} PRIVATE SWARMSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  swarmsim_target_options(${target})
  add_dependencies(fuzz-all ${target})

  set(seed_dirs)
  foreach(dir ${ARG_SEEDS})
    list(APPEND seed_dirs ${CMAKE_SOURCE_DIR}/${dir})
  endforeach()
  list(JOIN ARG_EXT "," ext)
  list(JOIN seed_dirs " " dirs)
  file(APPEND ${fuzz_list} "${name}\t${ext}\t${dirs}\n")
  if(NOT SWARMSIM_FUZZ)
    add_test(NAME Fuzz.${name}
             COMMAND ${target} --ext=${ext} ${seed_dirs} --ext= ${fuzz_dir}/${name})
  endif()
endfunction()

swarmsim_add_fuzz_target(scenario EXT .yaml SEEDS scenarios tests/scenarios DEPS swarmsim::cli_catalogue)
swarmsim_add_fuzz_target(netsim_traffic EXT .yaml SEEDS netsim/test/data DEPS swarmsim::netsim)
swarmsim_add_fuzz_target(netsim_positions EXT .csv SEEDS netsim/test/data DEPS swarmsim::netsim)
swarmsim_add_fuzz_target(geojson EXT .geojson SEEDS scenarios DEPS swarmsim::world)
swarmsim_add_fuzz_target(esri_ascii EXT .asc DEPS swarmsim::world)
swarmsim_add_fuzz_target(qgc_wpl EXT .waypoints SEEDS scenarios DEPS swarmsim::muscop)
if(TARGET swarmsim::osm_import)
  swarmsim_add_fuzz_target(osm EXT .osm SEEDS world/test/data DEPS swarmsim::osm_import)
  if(SWARMSIM_FUZZ)
    # UBSan is fatal in this build, and libosmium's coordinate parser overflows a long on
    # lat="1e999" (a seed has one): that header is left out of UBSan (the list says why).
    foreach(target swarmsim_osm_import fuzz-osm)
      target_compile_options(${target} PRIVATE
                             -fsanitize-ignorelist=${fuzz_dir}/osmium_ubsan_ignorelist.txt)
    endforeach()
  endif()
endif()
swarmsim_add_fuzz_target(lcm_messages DEPS swarmsim::interface)
# The decoders alone, not the agent libraries around them (which the fuzz build would compile).
swarmsim_add_fuzz_target(protocol_messages)
set(protocols ${CMAKE_SOURCE_DIR}/algorithms)
target_sources(fuzz-protocol_messages PRIVATE ${protocols}/takeoff/src/takeoff_messages.cc
               ${protocols}/muscop/src/muscop_messages.cc ${protocols}/reconfig/src/reconfig_messages.cc)
target_include_directories(fuzz-protocol_messages PRIVATE ${protocols}/common/include
  ${protocols}/takeoff/include ${protocols}/muscop/include ${protocols}/reconfig/include)
