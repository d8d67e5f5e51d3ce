// The channel's parameters declared once: ChannelTable() lists every key of a
// `radio:` map (the scenario's section and the standalone traffic description)
// with the ChannelConfig member it sets, its range and its documentation; the
// schema, docs/scenario.md and the binding derive from it. Light: core only (the
// scenario catalogue links it without the simulator).
#pragma once

#include "swarmsim/core/params.h"
#include "swarmsim/netsim/config.h"

namespace swarmsim::netsim {

/// The declaration of `radio:`, bound to ChannelConfig (defaults: config.h).
const params::Table<ChannelConfig>& ChannelTable();

}  // namespace swarmsim::netsim
