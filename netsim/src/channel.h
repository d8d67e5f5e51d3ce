// The channel-model interface the Network kernel drives (ns-3's Channel with
// the devices behind it): `ideal` and `range` (LatencyChannel), `ardusim_80211a`
// (ArdusimChannel) and `dcf_80211` (DcfChannel: DCF MACs over OFDM PHYs over a
// propagation-loss chain). The Network validates its inputs, turns them into
// events and hands a model its frames, radio switches and own events, in time
// order; the model schedules its events on the Kernel's queue and delivers
// through Kernel::Deliver.
#pragma once

#include <cmath>
#include <cstddef>
#include <memory>

#include "kernel.h"
#include "swarmsim/netsim/buildings.h"
#include "swarmsim/netsim/config.h"

namespace swarmsim::netsim {

// One channel model (the interface) over the Kernel it was made with.
class Channel {
 public:
  virtual ~Channel() = default;

  // Frame `frame` (one reference, now the model's) enters the MAC of `node` at t_ns.
  virtual void Enqueue(TimeNs t_ns, int node, std::uint32_t frame) = 0;
  // Switches the radio of `node` on or off at t_ns.
  virtual void SetRadio(TimeNs t_ns, int node, bool on) = 0;
  // Runs one of the model's own events (any kind but the Network's inputs).
  virtual void Handle(TimeNs t_ns, const Event& event) = 0;
  // Called after the Kernel's positions changed (position_epoch increased).
  virtual void PositionsChanged() {}

  // Largest payload a frame may carry [bytes].
  virtual std::size_t MaxPayloadBytes() const = 0;
  // Distance beyond which a frame cannot matter [m] (+inf: no limit).
  virtual double CullingRangeM() const = 0;
  // Deterministic received power sender -> receiver at the current positions
  // [dBm]; NaN for a model without a power budget.
  virtual double MeanRxPowerDbm(int /*sender*/, int /*receiver*/) const { return NAN; }
  // Time `node` has been sensing the medium busy without interruption up to
  // now_ns [ns], not yet added to its busy_ns (0 when idle or without CCA).
  virtual TimeNs OpenBusyNs(int /*node*/, TimeNs /*now_ns*/) const { return 0; }
};

// The model `config.model` over `kernel` (which must outlive it); `buildings`
// obstruct dcf_80211 only. `config` must be valid (Validate).
std::unique_ptr<Channel> MakeChannel(const ChannelConfig& config, Kernel& kernel,
                                     Buildings buildings);

}  // namespace swarmsim::netsim
