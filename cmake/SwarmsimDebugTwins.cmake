# SWARMSIM_DEBUG_TWINS: the programs that the debug/release comparison runs
# (tests/integration/debug_release_test.cc), built a second time as a Debug build
# (-O0, assertions on, no sanitizers, no debug info: the comparison needs none and it
# keeps the twin build short) into <build>/debug-twins/bin. The twins are a
# build of this same source tree with CMAKE_BUILD_TYPE=Debug and neither tests nor
# Python, made inside this build by `cmake --build` (ExternalProject), so that one
# `make test` can run the same scenarios through both and compare their outputs
# byte for byte.
set(SWARMSIM_DEBUG_TWIN_PROGRAMS swarmsim swarmsim-engine swarmsim-netsim swarmsim-heartbeat
                                 swarmsim-muscop)
set(SWARMSIM_DEBUG_TWIN_DIR ${CMAKE_BINARY_DIR}/debug-twins)

include(ExternalProject)
set(twin_args
    -DCMAKE_BUILD_TYPE=Debug
    -DSWARMSIM_BUILD_TESTS=OFF
    -DSWARMSIM_BUILD_PYTHON=OFF
    -DSWARMSIM_SANITIZE=OFF
    -DSWARMSIM_DEBUG_TWINS=OFF
    -DSWARMSIM_WERROR=${SWARMSIM_WERROR})
if(CMAKE_CXX_COMPILER_LAUNCHER)
  list(APPEND twin_args -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER})
endif()
set(twin_build ${CMAKE_COMMAND} --build ${SWARMSIM_DEBUG_TWIN_DIR} --target
               ${SWARMSIM_DEBUG_TWIN_PROGRAMS})
cmake_host_system_information(RESULT twin_jobs QUERY NUMBER_OF_LOGICAL_CORES)
list(APPEND twin_build --parallel ${twin_jobs})
ExternalProject_Add(swarmsim_debug_twins
  SOURCE_DIR ${CMAKE_SOURCE_DIR}
  BINARY_DIR ${SWARMSIM_DEBUG_TWIN_DIR}
  CMAKE_ARGS ${twin_args}
  CMAKE_CACHE_ARGS "-DCMAKE_CXX_FLAGS_DEBUG:STRING=-O0 -g0" "-DCMAKE_C_FLAGS_DEBUG:STRING=-O0 -g0"
  BUILD_COMMAND ${twin_build}
  INSTALL_COMMAND ""
  BUILD_ALWAYS ON
  USES_TERMINAL_BUILD ON)
