swarmsim_add_library(formation SOURCES src/formation.cc src/offsets.cc src/ground_layout.cc src/groups.cc
                     src/ground_layout_section.cc
                     DEPS swarmsim::geometry swarmsim::scenario)
swarmsim_add_test(formation_formation_test SOURCES test/formation_test.cc DEPS swarmsim::formation)
swarmsim_add_test(formation_ground_layout_test SOURCES test/ground_layout_test.cc
                  DEPS swarmsim::formation)
swarmsim_add_test(formation_groups_test SOURCES test/groups_test.cc DEPS swarmsim::formation)
