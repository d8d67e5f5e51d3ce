// SUNDIALS CVODE integration of the swarm's equivalent-circuit batteries.
#include "battery_bank.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace swarmsim::engine {
namespace {
constexpr int kStates = 3;  // SoC, V1, energy (Wh)

void Check(int flag, const char* what) {
  if (flag < 0)
    throw std::runtime_error(std::string("battery: CVODE ") + what + " failed, flag " +
                             std::to_string(flag));
}
}  // namespace

// RAII owner of the SUNDIALS objects.
struct BatteryBank::Cvode {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  SUNNonlinearSolver nls = nullptr;
  void* mem = nullptr;
  ~Cvode() {
    if (mem) CVodeFree(&mem);
    if (nls) SUNNonlinSolFree(nls);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }
};

namespace {
int Rhs(sunrealtype /*t*/, N_Vector y, N_Vector ydot, void* user) {
  const auto* bank = static_cast<const BatteryBank*>(user);
  const auto& p = bank->params();
  const double* yv = N_VGetArrayPointer(y);
  double* dv = N_VGetArrayPointer(ydot);
  const auto n = N_VGetLength(y) / kStates;
  const double inv_q = 1.0 / (3600.0 * p.capacity_ah);
  const double inv_tau = 1.0 / (p.r1_ohm * p.c1_farad);
  for (sunindextype i = 0; i < n; ++i) {
    const double soc = yv[kStates * i], v1 = yv[kStates * i + 1];
    const double current = bank->LoadCurrent(bank->load(static_cast<int>(i)), soc, v1);
    const double v_term = bank->Ocv(soc) - v1 - p.r0_ohm * current;
    dv[kStates * i] = -current * inv_q;
    dv[kStates * i + 1] = -v1 * inv_tau + current / p.c1_farad;
    dv[kStates * i + 2] = v_term * current / 3600.0;
  }
  return 0;
}
}  // namespace

BatteryBank::BatteryBank(const BatteryParams& params, int n)
    : params_(params),
      n_(n),
      loads_(static_cast<std::size_t>(n)),
      cvode_(std::make_unique<Cvode>()) {
  if (params_.ocv_table_v_per_cell.empty()) params_.ocv_table_v_per_cell = DefaultLipoOcvTable();
  if (n_ <= 0) throw std::invalid_argument("battery: need at least one pack");
  Check(SUNContext_Create(nullptr, &cvode_->ctx), "SUNContext_Create");
  cvode_->y = N_VNew_Serial(static_cast<sunindextype>(kStates) * n_, cvode_->ctx);
  double* yv = N_VGetArrayPointer(cvode_->y);
  for (int i = 0; i < n_; ++i) {
    yv[kStates * i] = params_.initial_soc;
    yv[kStates * i + 1] = 0.0;
    yv[kStates * i + 2] = 0.0;
  }
  cvode_->mem = CVodeCreate(CV_ADAMS, cvode_->ctx);
  if (!cvode_->mem) throw std::runtime_error("battery: CVodeCreate failed");
  Check(CVodeInit(cvode_->mem, Rhs, 0.0, cvode_->y), "CVodeInit");
  Check(CVodeSStolerances(cvode_->mem, params_.relative_tolerance, params_.absolute_tolerance),
        "CVodeSStolerances");
  cvode_->nls = SUNNonlinSol_FixedPoint(cvode_->y, 0, cvode_->ctx);
  Check(CVodeSetNonlinearSolver(cvode_->mem, cvode_->nls), "CVodeSetNonlinearSolver");
  Check(CVodeSetUserData(cvode_->mem, this), "CVodeSetUserData");
  Check(CVodeSetMaxNumSteps(cvode_->mem, 100000), "CVodeSetMaxNumSteps");
}

BatteryBank::~BatteryBank() = default;

void BatteryBank::SetLoadPowerW(int i, double power_w) {
  loads_[i] = {std::max(0.0, power_w), false};
}
void BatteryBank::SetLoadCurrentA(int i, double current_a) { loads_[i] = {current_a, true}; }

double BatteryBank::Ocv(double soc) const {
  const auto& t = params_.ocv_table_v_per_cell;
  const double x = std::clamp(soc, 0.0, 1.0) * static_cast<double>(t.size() - 1);
  const auto k = std::min(static_cast<std::size_t>(x), t.size() - 2);
  const double f = x - static_cast<double>(k);
  return params_.series_cells * (t[k] + f * (t[k + 1] - t[k]));
}

double BatteryBank::LoadCurrent(const Load& load, double soc, double v1) const {
  if (load.is_current) return load.value;
  const double vp = Ocv(soc) - v1;
  if (load.value <= 0.0 || vp <= 0.0) return 0.0;
  const double disc = vp * vp - 4.0 * params_.r0_ohm * load.value;
  // Beyond the maximum-power point the pack delivers vp^2/(4 R0) at I = vp/(2 R0).
  if (disc <= 0.0) return vp / (2.0 * params_.r0_ohm);
  return 2.0 * load.value / (vp + std::sqrt(disc));  // = (vp - sqrt(disc)) / (2 R0), stable
}

void BatteryBank::Advance(double t_s) {
  if (!(t_s > t_s_)) return;
  Check(CVodeSetStopTime(cvode_->mem, t_s), "CVodeSetStopTime");
  double t_ret = t_s_;
  Check(CVode(cvode_->mem, t_s, cvode_->y, &t_ret, CV_NORMAL), "CVode");
  t_s_ = t_s;
}

void BatteryBank::SetSoc(int i, double soc) {
  N_VGetArrayPointer(cvode_->y)[kStates * i] = soc;
  Check(CVodeReInit(cvode_->mem, t_s_, cvode_->y), "CVodeReInit");
}

double BatteryBank::Soc(int i) const { return N_VGetArrayPointer(cvode_->y)[kStates * i]; }
double BatteryBank::V1(int i) const { return N_VGetArrayPointer(cvode_->y)[kStates * i + 1]; }
double BatteryBank::EnergyWh(int i) const { return N_VGetArrayPointer(cvode_->y)[kStates * i + 2]; }
double BatteryBank::Current(int i) const { return LoadCurrent(loads_[i], Soc(i), V1(i)); }
double BatteryBank::TerminalVoltage(int i) const {
  return Ocv(Soc(i)) - V1(i) - params_.r0_ohm * Current(i);
}

}  // namespace swarmsim::engine
