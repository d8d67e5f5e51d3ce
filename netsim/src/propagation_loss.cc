#include "propagation_loss.h"

#include <algorithm>

#include "swarmsim/core/random.h"
#include "swarmsim/netsim/propagation.h"
#include "swarmsim/netsim/streams.h"

namespace swarmsim::netsim {

PropagationLoss* PropagationLoss::SetNext(std::unique_ptr<PropagationLoss> next) {
  next_ = std::move(next);
  return next_.get();
}

double PropagationLoss::RxPowerDbm(double in_dbm, const LinkSample& link,
                                   const PropagationLoss* until) const {
  double dbm = in_dbm;
  for (const PropagationLoss* m = this; m != until && m != nullptr; m = m->next_.get())
    dbm = m->DoRxPowerDbm(dbm, link);
  return dbm;
}

double PathLoss::DoRxPowerDbm(double in_dbm, const LinkSample& link) const {
  return in_dbm - PathLossAtDistanceDb(params_, link.distance_m,
                                       link.tx_position_m->z() + params_.antenna_height_m,
                                       link.rx_position_m->z() + params_.antenna_height_m);
}

double BuildingLoss::DoRxPowerDbm(double in_dbm, const LinkSample& link) const {
  if (in_dbm < link.cutoff_dbm) return in_dbm;
  return in_dbm - buildings_.LossDb(*link.tx_position_m, *link.rx_position_m, params_,
                                    in_dbm - link.cutoff_dbm, link.visits);
}

double ShadowingLoss::DoRxPowerDbm(double in_dbm, const LinkSample& link) const {
  const auto lo = static_cast<std::uint64_t>(std::min(link.tx, link.rx));
  const auto hi = static_cast<std::uint64_t>(std::max(link.tx, link.rx));
  const auto block = static_cast<std::uint64_t>(link.t_ns / coherence_ns_);
  RandomStream draw(seed_, StreamComponent::kNetsim, NetsimPurpose::kShadowing, (lo << 32) | hi,
                    block);
  return in_dbm + sigma_db_ * draw.Normal();
}

double NakagamiFading::DoRxPowerDbm(double in_dbm, const LinkSample& link) const {
  const PropagationParams& p = params_;
  const double m = link.distance_m < p.nakagami_d1_m   ? p.nakagami_m0
                   : link.distance_m < p.nakagami_d2_m ? p.nakagami_m1
                                                       : p.nakagami_m2;
  RandomStream draw(seed_, StreamComponent::kNetsim, NetsimPurpose::kFading,
                    static_cast<std::uint64_t>(link.rx), link.frame_uid);
  return in_dbm + 10.0 * std::log10(draw.Gamma(m) / m);
}

std::unique_ptr<PropagationLoss> MakeLossChain(const ChannelConfig& config,
                                               const Buildings& buildings, std::uint64_t seed) {
  const PropagationParams& p = config.propagation;
  auto chain = std::make_unique<PathLoss>(p);
  PropagationLoss* last = chain.get();
  if (!buildings.Empty())
    last = last->SetNext(std::make_unique<BuildingLoss>(buildings, config.buildings));
  if (p.shadowing_sigma_db > 0) {
    last = last->SetNext(std::make_unique<ShadowingLoss>(
        seed, p.shadowing_sigma_db, p.shadowing_coherence_ns, config.culling.shadowing_sigmas));
  }
  if (p.nakagami)
    last->SetNext(std::make_unique<NakagamiFading>(seed, p, config.culling.fading_margin_db));
  return chain;
}

}  // namespace swarmsim::netsim
