// Equivalent-circuit battery: OCV(SoC) - R0*I - V1, V1' = -V1/(R1*C1) + I/C1.
#pragma once

#include <vector>

namespace swarmsim::engine {

// A Thevenin (one RC pair) battery model. Default: 3S 5.1 Ah LiPo (Iris pack).
struct BatteryParams {
  double capacity_ah = 5.1;                  // rated capacity (Iris 3S 5100 mAh)
  int series_cells = 3;                      // cells in series; OCV table is per cell
  std::vector<double> ocv_table_v_per_cell;  // OCV at SoC 0, 1/(n-1), ..., 1; empty = LiPo default
  double r0_ohm = 0.03;                      // series resistance of the pack (estimate)
  double r1_ohm = 0.015;                     // RC-pair resistance (estimate)
  double c1_farad = 2000.0;                  // RC-pair capacitance (tau = 30 s, estimate)
  double initial_soc = 1.0;                  // state of charge at t = 0, 0..1
  double cutoff_voltage_v = 9.0;  // terminal voltage below which motors stop (3.0 V/cell)
  double update_rate_hz = 10.0;   // battery integration rate; load = mean power over the interval
  double relative_tolerance = 1e-6;  // CVODE rtol
  double absolute_tolerance = 1e-8;  // CVODE atol
};

// The default per-cell LiPo OCV curve (21 points, SoC 0..1 in 5 % steps).
std::vector<double> DefaultLipoOcvTable();

}  // namespace swarmsim::engine
