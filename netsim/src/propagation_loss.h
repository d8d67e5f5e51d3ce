// The propagation-loss chain of dcf_80211, as ns-3's PropagationLossModel with
// SetNext: each model takes the power coming out of the one before it and hands
// its own on. The chain is
//
//   path loss -> buildings -> shadowing -> fading
//
// (buildings only with buildings, shadowing only with a sigma > 0, fading only
// with Nakagami on). Path loss and buildings depend on the positions only, so
// the channel caches their output per link until a position changes; shadowing
// and fading draw from their own counter-based random streams (see each class),
// so a draw depends on its key only, never on how many other draws happened.
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>

#include "swarmsim/netsim/buildings.h"
#include "swarmsim/netsim/config.h"

namespace swarmsim::netsim {

// One link at one moment: what a loss model may look at.
struct LinkSample {
  int tx = 0;                           // sender (a jammer: >= the node count)
  int rx = 0;                           // receiver
  const Vec3* tx_position_m = nullptr;  // ENU [m], not null
  const Vec3* rx_position_m = nullptr;  // ENU [m], not null
  double distance_m = 0;                // 3-D distance [m]
  TimeNs t_ns = 0;                      // start of the frame at the sender
  std::uint64_t frame_uid = 0;          // the frame (0 for a position-only query)
  // A power below this may be returned as any value below it (a model may stop
  // early once it knows) [dBm]; -inf for exact results.
  double cutoff_dbm = -INFINITY;
  // The building search's working storage on this thread; null: the set's own
  // (one thread only).
  Buildings::Visits* visits = nullptr;
};

// One model of the chain.
class PropagationLoss {
 public:
  virtual ~PropagationLoss() = default;

  // Appends `next` after this model; returns it (for chaining SetNext calls).
  PropagationLoss* SetNext(std::unique_ptr<PropagationLoss> next);
  // The model after this one, or null.
  const PropagationLoss* next() const { return next_.get(); }

  // The power `in_dbm` after this model and the ones after it, down to (not
  // including) `until` (null: to the end) [dBm].
  double RxPowerDbm(double in_dbm, const LinkSample& link,
                    const PropagationLoss* until = nullptr) const;

  // True when the model draws per frame (its output may not be cached by position).
  virtual bool Random() const = 0;
  // The largest gain the model is assumed to add, for receiver culling [dB] (>= 0).
  virtual double CullingMarginDb() const { return 0.0; }

 protected:
  // This model alone: the power after it for power `in_dbm` coming in [dBm].
  virtual double DoRxPowerDbm(double in_dbm, const LinkSample& link) const = 0;

 private:
  std::unique_ptr<PropagationLoss> next_;
};

// Deterministic path loss (propagation.h, `radio.propagation.model`).
class PathLoss final : public PropagationLoss {
 public:
  explicit PathLoss(const PropagationParams& params) : params_(params) {}
  bool Random() const override { return false; }

 protected:
  double DoRxPowerDbm(double in_dbm, const LinkSample& link) const override;

 private:
  PropagationParams params_;
};

// Walls and building interiors below the roofs on the straight ray (buildings.h).
class BuildingLoss final : public PropagationLoss {
 public:
  // `buildings` must outlive the model.
  BuildingLoss(const Buildings& buildings, const BuildingParams& params)
      : buildings_(buildings), params_(params) {}
  bool Random() const override { return false; }

 protected:
  // Below the cutoff already: passed on unchanged; else the building search
  // stops as soon as its loss pushes the power below the cutoff.
  double DoRxPowerDbm(double in_dbm, const LinkSample& link) const override;

 private:
  const Buildings& buildings_;
  BuildingParams params_;
};

// Log-normal shadowing: sigma * N(0, 1) dB, one draw per unordered node pair
// and time block of `coherence_ns`, so that a link's shadowing is slow and the
// same in both directions. Stream (seed, netsim, shadowing, entity = lo << 32 |
// hi of the pair, counter = block).
class ShadowingLoss final : public PropagationLoss {
 public:
  // sigma_db > 0, coherence_ns > 0; culling assumes at most culling_sigmas * sigma.
  ShadowingLoss(std::uint64_t seed, double sigma_db, TimeNs coherence_ns, double culling_sigmas)
      : seed_(seed),
        sigma_db_(sigma_db),
        coherence_ns_(coherence_ns),
        culling_sigmas_(culling_sigmas) {}
  bool Random() const override { return true; }
  double CullingMarginDb() const override { return culling_sigmas_ * sigma_db_; }

 protected:
  double DoRxPowerDbm(double in_dbm, const LinkSample& link) const override;

 private:
  std::uint64_t seed_;
  double sigma_db_;
  TimeNs coherence_ns_;
  double culling_sigmas_;
};

// Nakagami-m fast fading (ns-3 NakagamiPropagationLossModel): power gain
// Gamma(m, 1/m), m by distance (m0 below d1, m1 below d2, m2 beyond), one draw
// per frame and receiver. Stream (seed, netsim, fading, entity = frame uid,
// counter = receiver).
class NakagamiFading final : public PropagationLoss {
 public:
  // Culling assumes a gain of at most culling_margin_db.
  NakagamiFading(std::uint64_t seed, const PropagationParams& params, double culling_margin_db)
      : seed_(seed), params_(params), culling_margin_db_(culling_margin_db) {}
  bool Random() const override { return true; }
  double CullingMarginDb() const override { return culling_margin_db_; }

 protected:
  double DoRxPowerDbm(double in_dbm, const LinkSample& link) const override;

 private:
  std::uint64_t seed_;
  PropagationParams params_;
  double culling_margin_db_;
};

// The chain of `config` (path loss, then buildings if `buildings` is not empty,
// shadowing, fading); `buildings` must outlive it.
std::unique_ptr<PropagationLoss> MakeLossChain(const ChannelConfig& config,
                                               const Buildings& buildings, std::uint64_t seed);

}  // namespace swarmsim::netsim
