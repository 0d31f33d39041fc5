#include "fuzz_common.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <vector>

#include "rtire/builtin_tyres.h"
#include "rtire/law_load.h"
#include "rtire/tir.h"

namespace rtire::fuzz {
namespace {

bool AllFinite(std::initializer_list<double> v) {
  for (const double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

bool FiniteVec(const Vec3& v) { return AllFinite({v.x(), v.y(), v.z()}); }

bool SameState(const TireState& a, const TireState& b) {
  return std::memcmp(&a, &b, sizeof(TireState)) == 0;
}

bool WheelInputFinite(const WheelInput& in) {
  const CarrierMotion& c = in.carrier;
  // Only what the step reads: x_C and z_C of R_EC are not (tire.h WheelInput).
  bool ok = FiniteVec(c.centre_pos_E_m) && FiniteVec(c.centre_vel_E_mps) && FiniteVec(Vec3(c.R_EC.col(1))) &&
            FiniteVec(c.carrier_angvel_E_radps) && AllFinite({in.omega_radps, in.p_pa});
  if (in.road_given)
    ok = ok && FiniteVec(in.road.point_E_m) && FiniteVec(in.road.normal_E) &&
         FiniteVec(in.road.velocity_E_mps) && std::isfinite(in.road.mu_scale);
  return ok;
}

bool SlipInputFinite(const SlipLevelInput& in) {
  return AllFinite({in.Fz_N, in.pen_m, in.pen_rate_mps, in.kappa, in.alpha_rad, in.gamma_rad,
                    in.phit_1pm, in.vx_mps, in.omega_radps, in.p_pa, in.mu_road, in.vsx_mps,
                    in.vsy_mps});
}

StepSeen CheckStep(const Tire& t, const TireState& before, bool input_finite, StepStatus status,
                   const StepRecord& out) {
  Check(Finite(out), "a step output is not finite");
  const TireState& after = t.state();
  StepSeen seen;
  seen.accepted = status == StepStatus::kAccepted;
  switch (status) {
    case StepStatus::kAccepted:
      Check(t.configured(), "an unconfigured tyre accepted a step");
      Check(after.tick == before.tick + 1, "an accepted step did not advance the tick by one");
      Check(!out.health.Has(Health::kRejected), "an accepted step is flagged kRejected");
      break;
    case StepStatus::kRejectedHeld:
      Check(SameState(before, after), "a rejected step changed the state");
      Check(out.health.Has(Health::kRejected), "a rejected step is not flagged kRejected");
      break;
    case StepStatus::kUnconfigured:
      Check(!t.configured(), "a configured tyre answered kUnconfigured");
      Check(SameState(before, after), "a step of an unconfigured tyre changed the state");
      break;
    default:
      Fail("a step returned an unknown StepStatus");
  }
  if (!input_finite && t.configured()) {
    Check(status == StepStatus::kRejectedHeld, "a step with a non-finite input was not rejected");
    Check(out.health.Has(Health::kNonFiniteInput), "a non-finite input was not flagged");
  }
  return seen;
}

struct Builtins {
  std::vector<Model> models;
  Builtins() {
    const auto doc = std::make_unique<tir::Document>();
    for (std::size_t i = 0; i < kBuiltinTyreCount; ++i) {
      Model m;
      LoadError err;
      if (doc->Parse(kBuiltinTyres[i].text).status != Status::kOk ||
          LoadModel(*doc, m, err) != Status::kOk)
        Fail("a built-in tyre does not load");
      models.push_back(m);
    }
  }
};

const Builtins& TheBuiltins() {
  static const Builtins b;
  return b;
}

}  // namespace

void Fail(const char* what) {
  std::fprintf(stderr, "fuzz contract violation: %s\n", what);
  std::abort();
}

bool Finite(const ModelExtras& e) {
  return AllFinite({e.Re_m, e.Rl_m, e.rho_m, e.contact_length_m, e.contact_width_m, e.trail_m, e.Mzr_Nm,
                    e.mu_x, e.mu_y, e.Cx_Npm, e.Cy_Npm, e.Cz_Npm, e.Kxk_N, e.Kya_Nprad, e.sigma_x_m,
                    e.sigma_y_m, e.kappa_sat, e.alpha_sat_rad});
}

bool Finite(const ForceOutput& f) {
  return AllFinite({f.Fx_N, f.Fy_N, f.Fz_N, f.Mx_Nm, f.My_Nm, f.Mz_Nm}) && Finite(f.extras);
}

bool Finite(const StepRecord& o) {
  bool r_ok = true;
  for (int i = 0; i < 9; ++i) r_ok = r_ok && std::isfinite(o.R_EW(i / 3, i % 3));
  const ContactWrench& c = o.contact;
  return AllFinite({c.Fx_N, c.Fy_N, c.Fz_N, c.Mx_Nm, c.My_Nm, c.Mz_Nm}) && Finite(o.extras) &&
         FiniteVec(o.centre.F_E_N) && FiniteVec(o.centre.M_E_Nm) &&
         FiniteVec(o.P_E_m) && r_ok &&
         AllFinite({o.rho_m, o.rho_dot_mps, o.Rl_m, o.Re_m, o.gamma_rad, o.vx_mps, o.vy_mps,
                    o.vsx_mps, o.vsy_mps, o.kappa, o.alpha_rad, o.phit_1pm, o.kappa_t,
                    o.alpha_t_rad, o.low_speed_weight, o.k_low_Nspm, o.dFx_domega_Nsprad});
}

std::size_t BuiltinCount() { return TheBuiltins().models.size(); }
const Model& Builtin(std::size_t i) { return TheBuiltins().models[i]; }

StepSeen StepChecked(Tire& t, const WheelInput& in, StepRecord& out) {
  const TireState before = t.state();
  const StepStatus status = t.Step(in, out, out);
  return CheckStep(t, before, WheelInputFinite(in), status, out);
}

StepSeen StepSlipChecked(Tire& t, const SlipLevelInput& in, StepRecord& out) {
  const TireState before = t.state();
  const StepStatus status = t.StepSlip(in, out, out);
  return CheckStep(t, before, SlipInputFinite(in), status, out);
}

WheelInput Rolling(const ModelGeometry& g, double v_mps, double pen_m, double t_s,
                   double alpha_rad, double kappa) {
  WheelInput w;
  w.carrier.centre_pos_E_m = Vec3(v_mps * t_s, 0, g.R0_m - pen_m);
  w.carrier.centre_vel_E_mps = Vec3(v_mps * std::cos(alpha_rad), v_mps * std::sin(alpha_rad), 0);
  const double r_m = g.R0_m - pen_m;
  w.omega_radps = r_m > 0 ? v_mps * std::cos(alpha_rad) * (1 + kappa) / r_m : 0;
  return w;
}

}  // namespace rtire::fuzz
