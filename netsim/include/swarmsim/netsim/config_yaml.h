// Reading ChannelConfig from a YAML `radio:` mapping (the standalone traffic
// description, and the scenario's resolved `radio:` section). Its keys, defaults
// and ranges are ChannelTable() (channel_params.h; listed in docs/scenario.md).
#pragma once

#include <string>

#include "swarmsim/netsim/config.h"

namespace YAML {
class Node;
}

namespace swarmsim::netsim {

// Checks `node` (a mapping) against ChannelTable(), binds it and validates the result
// (Validate). `where` names the input in error messages: a file name, or
// "scenario.yaml: radio" for a scenario's section. Throws std::invalid_argument with
// one "where:line: radio.key: problem" line per unknown key, wrong type or
// out-of-range value, or Validate's message after "where:line: ".
ChannelConfig ParseChannelConfig(const YAML::Node& node, const std::string& where);

}  // namespace swarmsim::netsim
