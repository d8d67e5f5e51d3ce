# core: the bottom library every component may use — Eigen vectors, random streams,
# time, angles, enum name tables, checks, WGS84 <-> ENU, the grid index, and the
# parameter declarations with the one YAML validator built from them.
swarmsim_add_library(core
  SOURCES src/check.cc src/random.cc src/geodesy.cc src/grid_index.cc src/schema.cc
          src/schema_docs.cc src/params.cc src/output_file.cc
  DEPS Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json)
target_link_libraries(swarmsim_core PRIVATE PkgConfig::GEOGRAPHICLIB)

foreach(t random geodesy grid_index enum_table check schema params text output_file)
  swarmsim_add_test(core_${t}_test SOURCES test/${t}_test.cc DEPS swarmsim::core)
endforeach()
