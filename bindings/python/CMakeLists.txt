# swarmsim.core: the C++ core libraries as a Python extension module (pybind11,
# Debian package pybind11-dev), linked against the same static libraries the C++
# programs use. The module is written into the package folder src/swarmsim, so
# that the editable install of .venv and the pytest tests import it as
# swarmsim.core, and a non-editable `pip install bindings/python` copies it.
# The interpreter is the source tree's .venv when it exists (scripts/setup-deps.sh
# makes it before CMake runs), else the first Python 3 found.
# The sanitizer build writes its module into <build>/python/swarmsim instead, a package
# that takes every other submodule from src/swarmsim (sanitizer_package.py.in), so that
# it never replaces the release module; an interpreter loads it with the ASan runtime
# preloaded (`make test-sanitize`, docs/development.md "Sanitizers").
if(NOT DEFINED Python_EXECUTABLE AND EXISTS ${CMAKE_SOURCE_DIR}/.venv/bin/python)
  set(Python_EXECUTABLE ${CMAKE_SOURCE_DIR}/.venv/bin/python)
endif()
find_package(Python 3.10 COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG)
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "Python development files or pybind11 not found: swarmsim.core is not built "
                 "(scripts/setup-deps.sh installs python3-dev and pybind11-dev)")
  return()
endif()

pybind11_add_module(swarmsim_python_core MODULE
  core/module.cc core/arrays.cc core/formation_bindings.cc core/assignment_bindings.cc
  core/takeoff_bindings.cc core/netsim_bindings.cc core/terrain_bindings.cc
  core/random_bindings.cc core/python_calls.cc core/participant_bindings.cc core/agent_bindings.cc)
# swarmsim::cli for the scenario catalogue (which module takes which bus command),
# swarmsim::agent and swarmsim::participant_main for running a Python module as a participant.
target_link_libraries(swarmsim_python_core PRIVATE
  swarmsim::formation swarmsim::assignment swarmsim::takeoff swarmsim::netsim swarmsim::world
  swarmsim::cli swarmsim::agent swarmsim::participant_main)
if(SWARMSIM_SANITIZE)
  set(module_dir ${CMAKE_BINARY_DIR}/python/swarmsim)
  set(SWARMSIM_PACKAGE_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/src/swarmsim)
  configure_file(sanitizer_package.py.in ${module_dir}/__init__.py @ONLY)
else()
  set(module_dir ${CMAKE_CURRENT_SOURCE_DIR}/src/swarmsim)
endif()
set_target_properties(swarmsim_python_core PROPERTIES
  OUTPUT_NAME core
  LIBRARY_OUTPUT_DIRECTORY ${module_dir})
swarmsim_target_options(swarmsim_python_core)
message(STATUS "swarmsim.core: built for ${Python_EXECUTABLE} into ${module_dir}")
