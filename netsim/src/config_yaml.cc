#include "swarmsim/netsim/config_yaml.h"

#include <yaml-cpp/yaml.h>

#include <stdexcept>

#include "swarmsim/netsim/channel_params.h"

namespace swarmsim::netsim {

ChannelConfig ParseChannelConfig(const YAML::Node& node, const std::string& where) {
  ChannelConfig c;
  try {
    c = ChannelTable().Parse(node, {where, "radio"});
  } catch (const params::ValidationError& e) {
    throw std::invalid_argument(e.what());
  }
  try {
    Validate(c);
  } catch (const std::invalid_argument& e) {
    const int line = node.Mark().line;
    throw std::invalid_argument(where + (line >= 0 ? ":" + std::to_string(line + 1) : "") + ": " +
                                e.what());
  }
  return c;
}

}  // namespace swarmsim::netsim
