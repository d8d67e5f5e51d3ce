// Helpers shared by the engine tests: build a swarm, run it, find events.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "swarmsim/core/time.h"
#include "swarmsim/engine/swarm.h"

namespace swarmsim::engine::testing {

inline constexpr std::int64_t kExchangeNs = 10'000'000;  // 10 ms exchange step

// Config with ideal sensors and no wind: controller performance in isolation.
inline EngineConfig IdealConfig() {
  EngineConfig c;
  c.sensors.gnss_sigma_horizontal_m = 0.0;
  c.sensors.gnss_sigma_vertical_m = 0.0;
  c.sensors.baro_sigma_m = 0.0;
  c.sensors.velocity_sigma_m_s = 0.0;
  return c;
}

inline UavSpec Spec(const Vec3& p, std::string owner = "test") {
  UavSpec s;
  s.position_m = p;
  s.owner = std::move(owner);
  return s;
}

inline Command Cmd(CommandType type, std::uint64_t id = 1) {
  Command c;
  c.type = type;
  c.id = id;
  return c;
}

inline Command Goto(const Vec3& target, double speed, std::uint64_t id = 1) {
  Command c = Cmd(CommandType::kGoto, id);
  c.target_m = target;
  c.speed_m_s = speed;
  return c;
}

// A DEM of `ncols` x `nrows` samples `cell_size_m` apart from the south-west sample
// (xll_m, yll_m), each sample at height_m(x, y) [m].
inline DemGrid SampledDem(int ncols, int nrows, double xll_m, double yll_m, double cell_size_m,
                          const std::function<double(double x_m, double y_m)>& height_m) {
  DemGrid dem{.ncols = ncols,
              .nrows = nrows,
              .xll_m = xll_m,
              .yll_m = yll_m,
              .cell_size_m = cell_size_m,
              .heights_m = {}};
  for (int r = 0; r < nrows; ++r)
    for (int c = 0; c < ncols; ++c)
      dem.heights_m.push_back(height_m(xll_m + c * cell_size_m,
                                       yll_m + (nrows - 1 - r) * cell_size_m));  // row 0: north
  return dem;
}

// Runs the swarm for `seconds` in exchange steps, calling `each` after every step.
inline void Fly(Swarm& s, double seconds, const std::function<void()>& each = {}) {
  const std::int64_t end = s.TimeNs() + static_cast<std::int64_t>(std::llround(seconds * 1e9));
  std::int64_t t = s.TimeNs();
  while (t < end) {
    t = std::min(end, t + kExchangeNs);
    s.Step(t);
    if (each) each();
  }
}

// Runs the swarm for `seconds` (as Fly) and appends every event it reports to `into`.
inline void FlyCollect(Swarm& s, double seconds, std::vector<Event>& into) {
  Fly(s, seconds, [&] {
    for (auto& e : s.DrainEvents()) into.push_back(e);
  });
}

// Runs the swarm for `seconds` (as Fly) and returns every event it reported, in order.
inline std::vector<Event> FlyCollect(Swarm& s, double seconds) {
  std::vector<Event> ev;
  FlyCollect(s, seconds, ev);
  return ev;
}

inline double Dist(const Vec3& a, const Vec3& b) { return (a - b).norm(); }

inline const Event* Find(const std::vector<Event>& ev, EventType type, int uav = -1) {
  for (const auto& e : ev)
    if (e.type == type && (uav < 0 || e.uav == uav)) return &e;
  return nullptr;
}

inline int Count(const std::vector<Event>& ev, EventType type) {
  return static_cast<int>(
      std::count_if(ev.begin(), ev.end(), [&](const Event& e) { return e.type == type; }));
}

}  // namespace swarmsim::engine::testing
