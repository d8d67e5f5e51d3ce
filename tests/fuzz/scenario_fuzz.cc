// Fuzz target: scenario YAML through the whole catalogue (every section and module),
// then what `swarmsim validate` does with a valid one. Only ScenarioError may come out.
#include <cstdint>

#include "fuzz_input.h"
#include "swarmsim/cli/catalogue.h"
#include "swarmsim/scenario/run_params.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace swarmsim;
  try {
    // A path inside scenarios/, so that relative file names resolve as they would there.
    const scenario::Scenario s = cli::ScenarioCatalogue().LoadFromString(
        fuzz::AsText(data, size), SWARMSIM_SOURCE_DIR "/scenarios/fuzz.yaml");
    (void)scenario::ToYaml(s);
    (void)s.uav_count();
    (void)scenario::RunTable().Bind(s.resolved).duration_s;
  } catch (const scenario::ScenarioError&) {
  }
  return 0;
}
