// Airframe presets and the default LiPo OCV curve.
#include <cmath>

#include "swarmsim/core/angles.h"
#include "swarmsim/engine/battery_params.h"
#include "swarmsim/engine/vehicle_params.h"

namespace swarmsim::engine {

VehicleParams IrisQuadXParams() {
  VehicleParams p;  // defaults are the Iris values
  // iris.sdf rotor poses (FLU) and spins: 0 front-right CCW, 1 rear-left CCW,
  // 2 front-left CW, 3 rear-right CW (the ArduCopter quad-X motor order 1..4).
  p.rotors = {{Vec3(0.13, -0.22, 0.0), 1},
              {Vec3(-0.13, 0.20, 0.0), 1},
              {Vec3(0.13, 0.22, 0.0), -1},
              {Vec3(-0.13, -0.20, 0.0), -1}};
  return p;
}

VehicleParams HexaXParams() {
  VehicleParams p;
  p.name = "hexa_x";
  p.mass_kg = 2.5;
  p.inertia_kg_m2 = Vec3(0.06, 0.06, 0.11);
  p.body_drag_area_m2 = 0.03;
  p.collision_radius_m = 0.35;
  p.avionics_power_w = 6.0;
  const double arm_m = 0.30;
  // Rotors at 30 + 60k degrees from forward, alternating spin (CCW first).
  for (int k = 0; k < 6; ++k) {
    const double a = kPi / 6.0 + k * kPi / 3.0;
    p.rotors.push_back(
        {Vec3(arm_m * std::cos(a), arm_m * std::sin(a), 0.0), (k % 2 == 0) ? 1 : -1});
  }
  return p;
}

std::vector<double> DefaultLipoOcvTable() {
  // Per-cell LiPo open-circuit voltage vs SoC, 0..100 % in 5 % steps (commonly
  // published resting-voltage chart).
  return {3.27, 3.61, 3.69, 3.71, 3.73, 3.75, 3.77, 3.79, 3.80, 3.82, 3.84,
          3.85, 3.87, 3.91, 3.95, 3.98, 4.02, 4.08, 4.11, 4.15, 4.20};
}

}  // namespace swarmsim::engine
