#include "channel.h"

#include "ardusim_channel.h"
#include "dcf_channel.h"
#include "latency_channel.h"

namespace swarmsim::netsim {

std::unique_ptr<Channel> MakeChannel(const ChannelConfig& config, Kernel& kernel,
                                     Buildings buildings) {
  switch (config.model) {
    case ChannelModel::kIdeal:
      return std::make_unique<LatencyChannel>(kernel, config.ideal.latency_ns, INFINITY);
    case ChannelModel::kRange:
      return std::make_unique<LatencyChannel>(kernel, config.range.latency_ns,
                                              config.range.range_m);
    case ChannelModel::kArdusim80211a:
      return std::make_unique<ArdusimChannel>(kernel, config.ardusim);
    case ChannelModel::kDcf80211:
      return std::make_unique<DcfChannel>(config, kernel, std::move(buildings));
  }
  return nullptr;
}

}  // namespace swarmsim::netsim
