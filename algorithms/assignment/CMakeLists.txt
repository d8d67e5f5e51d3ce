swarmsim_add_library(assignment SOURCES src/assignment.cc src/methods.cc src/lap.cc
                     DEPS swarmsim::geometry)
# The cost matrix and the solver's row scans are the hot loops: let them vectorise, with the
# same flags in every build type (-fno-math-errno only drops errno, IEEE results stay).
set_source_files_properties(src/lap.cc PROPERTIES COMPILE_OPTIONS "-O3;-fno-math-errno")
swarmsim_add_test(assignment_assignment_test SOURCES test/assignment_test.cc
                  DEPS swarmsim::assignment swarmsim::formation)
swarmsim_add_test(assignment_lap_test SOURCES test/lap_test.cc DEPS swarmsim::assignment)
