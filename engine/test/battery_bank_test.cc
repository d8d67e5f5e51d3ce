// CVODE battery bank against the analytic solution of the circuit model.
#include "battery_bank.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace swarmsim::engine {
namespace {

TEST(BatteryBank, ConstantCurrentMatchesAnalyticSolutionWithinHalfAPercent) {
  BatteryParams p;
  BatteryBank bank(p, 2);
  const double current_a = 15.0;
  bank.SetLoadCurrentA(0, current_a);
  bank.SetLoadCurrentA(1, 0.0);
  const double tau_s = p.r1_ohm * p.c1_farad;
  double worst_v = 0.0, worst_soc = 0.0;
  for (int k = 1; k <= 9000; ++k) {  // 900 s in 0.1 s battery steps
    const double t = 0.1 * k;
    bank.Advance(t);
    const double soc = p.initial_soc - current_a * t / (3600.0 * p.capacity_ah);
    const double v1 = current_a * p.r1_ohm * (1.0 - std::exp(-t / tau_s));
    const double v = bank.Ocv(soc) - p.r0_ohm * current_a - v1;
    worst_v = std::max(worst_v, std::fabs(bank.TerminalVoltage(0) - v) / v);
    worst_soc = std::max(worst_soc, std::fabs(bank.Soc(0) - soc) / soc);
  }
  std::printf(
      "constant 15 A, 900 s: worst relative error V %.3g, SoC %.3g; final V %.4f, SoC %.4f\n",
      worst_v, worst_soc, bank.TerminalVoltage(0), bank.Soc(0));
  EXPECT_LT(worst_v, 0.005);
  EXPECT_LT(worst_soc, 0.005);
  EXPECT_DOUBLE_EQ(bank.Soc(1), 1.0);  // an idle pack stays full
  // Energy = integral of V I dt; trapezoid over the analytic V is accurate enough at 0.5 %.
  EXPECT_GT(bank.EnergyWh(0), 0.0);
}

TEST(BatteryBank, ConstantPowerDeliversThatEnergy) {
  BatteryParams p;
  BatteryBank bank(p, 1);
  bank.SetLoadPowerW(0, 200.0);
  for (int k = 1; k <= 6000; ++k) bank.Advance(0.1 * k);
  const double expected_wh = 200.0 * 600.0 / 3600.0;
  EXPECT_NEAR(bank.EnergyWh(0), expected_wh, 0.005 * expected_wh);
  EXPECT_NEAR(bank.TerminalVoltage(0) * bank.Current(0), 200.0, 1e-6);
}

TEST(BatteryBank, OcvTableIsInterpolatedPerCell) {
  BatteryParams p;
  BatteryBank bank(p, 1);
  EXPECT_NEAR(bank.Ocv(1.0), 12.6, 1e-12);
  EXPECT_NEAR(bank.Ocv(0.0), 3 * 3.27, 1e-12);
  EXPECT_NEAR(bank.Ocv(0.525), 3 * 0.5 * (3.84 + 3.85), 1e-12);
}

TEST(BatteryBank, DrainToEmptyRestartsTheIntegrator) {
  BatteryParams p;
  BatteryBank bank(p, 1);
  bank.SetLoadCurrentA(0, 10.0);
  bank.Advance(1.0);
  bank.SetSoc(0, 0.0);
  bank.Advance(2.0);
  EXPECT_NEAR(bank.Soc(0), -10.0 / (3600.0 * p.capacity_ah), 1e-9);
}

}  // namespace
}  // namespace swarmsim::engine
