// Mean wind plus coloured-noise turbulence (first-order Dryden form).
#pragma once

namespace swarmsim::engine {

// Wind at every UAV: mean + turbulence. Turbulence per axis is
// u' = -(V/L) u + sigma*sqrt(2V/L) w  (the Dryden longitudinal spectrum's
// first-order shape), V = max(airspeed, 1 m/s), seeded per UAV.
// Lengths/intensities default to MIL-F-8785C low-altitude values at 10 m.
struct WindParams {
  double update_rate_hz = 50.0;     // turbulence update rate (held between updates)
  double mean_speed_m_s = 0.0;      // mean wind speed
  double from_direction_rad = 0.0;  // direction the wind blows FROM, clockwise from north
  double turbulence_sigma_horizontal_m_s =
      -1.0;  // per horizontal axis; <0 = 0.1*W20/0.204^0.4 = 0.19*mean
  double turbulence_sigma_vertical_m_s = -1.0;  // vertical; <0 = 0.1*mean (MIL-F-8785C sigma_w)
  double length_horizontal_m = 67.0;            // L_u = h/(0.177+0.000823h)^1.2 at h=10 m
  double length_vertical_m = 10.0;              // L_w = h at h=10 m
};

}  // namespace swarmsim::engine
