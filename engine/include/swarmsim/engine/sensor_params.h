// GNSS, barometer and velocity-estimate error models (first-order Gauss-Markov).
#pragma once

namespace swarmsim::engine {

// Position and velocity estimate errors. Each position axis is an independent
// first-order Gauss-Markov process (time constant tau) smoothed by a second
// first-order stage (smoothing_time_constant_s, the EKF's low-pass), scaled so
// its stationary std is exactly sigma; velocity errors are first-order GM.
struct SensorParams {
  double update_rate_hz = 10.0;  // error samples per second; linearly interpolated between samples
  double gnss_sigma_horizontal_m = 1.5;  // per horizontal axis (swarmsim default)
  double gnss_sigma_vertical_m = 3.0;    // GNSS altitude error (swarmsim default)
  double gnss_time_constant_s =
      30.0;  // correlation time of GNSS error (estimate, typical 10..100 s)
  double smoothing_time_constant_s =
      5.0;                             // EKF-like smoothing of GNSS/baro errors (bounds their rate)
  double baro_sigma_m = 0.5;           // barometric altitude error
  double baro_time_constant_s = 20.0;  // correlation time of baro error
  double velocity_sigma_m_s = 0.05;    // velocity estimate error per axis
  double velocity_time_constant_s = 1.0;  // correlation time of velocity error
};

}  // namespace swarmsim::engine
