// Batteries of the whole swarm as one SUNDIALS CVODE system (Adams, fixed-point
// iteration): per UAV the states are SoC, V1 (RC-pair voltage) and energy (Wh).
//   I     = load current (given, or solved from power: P = (OCV - V1 - R0 I) I)
//   SoC'  = -I / (3600 * Q_Ah)
//   V1'   = -V1 / (R1 C1) + I / C1
//   E'    = (OCV - V1 - R0 I) * I / 3600
//   V_term = OCV(SoC) - V1 - R0 I
// One system for all UAVs keeps the per-tick cost to one CVode call.
#pragma once

#include <memory>
#include <vector>

#include "swarmsim/engine/battery_params.h"

namespace swarmsim::engine {

class BatteryBank {
 public:
  // `n` packs with parameters `params`, all starting at params.initial_soc and t = 0 s.
  BatteryBank(const BatteryParams& params, int n);
  ~BatteryBank();
  BatteryBank(const BatteryBank&) = delete;
  BatteryBank& operator=(const BatteryBank&) = delete;

  // Load of pack i as electrical power drawn, W (>= 0); held until changed.
  void SetLoadPowerW(int i, double power_w);
  // Load of pack i as a constant current, A; held until changed.
  void SetLoadCurrentA(int i, double current_a);
  // Integrates every pack to time t_s (> current time).
  void Advance(double t_s);
  // Overwrites the SoC of pack i (fault: drain to empty) and restarts the integrator.
  void SetSoc(int i, double soc);

  double Soc(int i) const;               // state of charge, 0..1 (may go below 0)
  double V1(int i) const;                // RC-pair voltage, V
  double EnergyWh(int i) const;          // energy delivered so far, Wh
  double Current(int i) const;           // load current at the current state, A
  double TerminalVoltage(int i) const;   // OCV - V1 - R0*I, V
  double Ocv(double soc) const;          // pack open-circuit voltage at soc, V (clamped table)
  double TimeS() const { return t_s_; }  // integrator time, s
  const BatteryParams& params() const { return params_; }

  struct Load {               // public for the CVODE right-hand side
    double value = 0.0;       // W or A
    bool is_current = false;  // true: value is a current
  };
  // Load of pack i.
  const Load& load(int i) const { return loads_[i]; }
  // Current drawn by `load` with RC voltage v1 at soc.
  double LoadCurrent(const Load& load, double soc, double v1) const;

 private:
  struct Cvode;
  BatteryParams params_;
  int n_;
  double t_s_ = 0.0;
  std::vector<Load> loads_;
  std::unique_ptr<Cvode> cvode_;
};

}  // namespace swarmsim::engine
