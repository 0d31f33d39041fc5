// The C++ API's numbers for the Python module's tests (tests/python/test_module.py): the law
// (rtire::Evaluate) and the runtime (rtire::Tire::StepSlip) on rows read from stdin, every number
// written as a C99 hex float so the test compares bits. No pybind11, no C ABI: the path the
// module's results must equal.
//
//   python_reference evaluate BUILTIN wrench|all   rows: Fz kappa alpha gamma vx omega omega_given p phit mu
//   python_reference step BUILTIN DT_NS EXTRAS     rows: use_pen Fz pen pen_rate kappa alpha gamma phit vx omega
//                                                         p mu slip_velocity_given vsx vsy
//   python_reference wheel BUILTIN DT_NS            rows: the wheel-level input (StepWheel below)
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "rtire/builtin_tyres.h"
#include "rtire/law_load.h"
#include "rtire/model.h"
#include "rtire/tir.h"
#include "rtire/tire.h"
#include "../support/step_record.h"  // the target has no tests/ include path

namespace {

void Hex(double v) { std::printf(" %a", v); }

bool ReadRow(std::vector<double>& row, std::size_t n) {
  row.resize(n);
  for (double& v : row) {
    char tok[64];
    if (std::scanf("%63s", tok) != 1) return false;
    v = std::strtod(tok, nullptr);  // hex floats, nan, inf: the test writes them
  }
  return true;
}

void WriteExtras(const rtire::ModelExtras& x) {
  const double v[] = {x.Re_m, x.Rl_m, x.rho_m, x.contact_length_m, x.contact_width_m, x.trail_m,
                      x.Mzr_Nm, x.mu_x, x.mu_y, x.Cx_Npm, x.Cy_Npm, x.Cz_Npm, x.Kxk_N, x.Kya_Nprad,
                      x.sigma_x_m, x.sigma_y_m, x.kappa_sat, x.alpha_sat_rad};
  for (double d : v) Hex(d);
}

// Output per row: Fx Fy Fz Mx My Mz health, then the 18 extras.
int Evaluate(const rtire::Model& model, bool all) {
  std::vector<double> r;
  while (ReadRow(r, 10)) {
    rtire::SlipInput s;
    s.Fz_N = r[0];
    s.kappa = r[1];
    s.alpha_rad = r[2];
    s.gamma_rad = r[3];
    s.vx_mps = r[4];
    s.omega_radps = r[5];
    s.omega_given = r[6] != 0.0;
    s.p_pa = r[7];
    s.phit_1pm = r[8];
    s.mu_road = r[9];
    const rtire::ForceOutput f =
        rtire::Evaluate(model, rtire::MakeSteadyState(s), all ? rtire::Outputs::kAll : rtire::Outputs::kWrench);
    for (double d : {f.Fx_N, f.Fy_N, f.Fz_N, f.Mx_Nm, f.My_Nm, f.Mz_Nm}) Hex(d);
    std::printf(" %u", f.health.bits);
    WriteExtras(f.extras);
    std::printf("\n");
  }
  return 0;
}

// status health Fx Fy Fz Mx My Mz, the 16 step fields of tests/python's STEP_FIELDS, the 18 extras.
// Without the law's extras the C tyre's extras are R_e and R_l of the step (rtire.h).
void WriteStep(rtire::StepStatus st, const rtire::test_support::StepRecord& o, bool extras) {
  std::printf("%d %u", static_cast<int>(st), o.health.bits);
  const rtire::ContactWrench& c = o.contact;
  for (double d : {c.Fx_N, c.Fy_N, c.Fz_N, c.Mx_Nm, c.My_Nm, c.Mz_Nm, o.rho_m, o.rho_dot_mps, o.Re_m, o.gamma_rad,
                   o.vx_mps, o.vy_mps, o.vsx_mps, o.vsy_mps, o.kappa, o.alpha_rad, o.phit_1pm, o.kappa_t,
                   o.alpha_t_rad, o.low_speed_weight, o.k_low_Nspm, o.dFx_domega_Nsprad})
    Hex(d);
  rtire::ModelExtras step_radii;
  step_radii.Re_m = o.Re_m;
  step_radii.Rl_m = o.Rl_m;
  WriteExtras(extras ? o.extras : step_radii);
}

// Output per row: WriteStep's.
int Step(const rtire::Model& model, long long dt_ns, bool extras) {
  rtire::TireConfig cfg;  // the C tyre's groups: every rtire_output field
  cfg.diagnostics = rtire::kDiagContact | rtire::kDiagSlips | (extras ? rtire::kDiagLawExtras : 0u);
  auto tire = std::make_unique<rtire::Tire>();
  if (tire->Configure(model, cfg, rtire::Dt{dt_ns}) != rtire::Status::kOk) return 2;
  std::vector<double> r;
  while (ReadRow(r, 15)) {
    rtire::SlipLevelInput in;
    in.use_penetration = r[0] != 0.0;
    in.Fz_N = r[1];
    in.pen_m = r[2];
    in.pen_rate_mps = r[3];
    in.kappa = r[4];
    in.alpha_rad = r[5];
    in.gamma_rad = r[6];
    in.phit_1pm = r[7];
    in.vx_mps = r[8];
    in.omega_radps = r[9];
    in.p_pa = r[10];
    in.mu_road = r[11];
    in.slip_velocity_given = r[12] != 0.0;
    in.vsx_mps = r[13];
    in.vsy_mps = r[14];
    rtire::test_support::StepRecord o;
    const rtire::StepStatus st = tire->StepSlip(in, o, o);
    WriteStep(st, o, extras);
    std::printf("\n");
  }
  return 0;
}

rtire::Vec3 V3(const std::vector<double>& r, std::size_t i) { return rtire::Vec3(r[i], r[i + 1], r[i + 2]); }

// Wheel level. Rows: centre_pos(3) centre_vel(3) R_EC(9, row-major) angvel(3) omega p road_given
// road_point(3) road_normal(3) road_velocity(3) road_mu. Output per row: WriteStep's, then Rl, F_E(3),
// M_E(3), P_E(3), R_EW(9, column-major).
int StepWheel(const rtire::Model& model, long long dt_ns) {
  auto tire = std::make_unique<rtire::Tire>();
  rtire::TireConfig cfg;
  cfg.diagnostics = rtire::kDiagContact | rtire::kDiagSlips;  // the C tyre's groups
  if (tire->Configure(model, cfg, rtire::Dt{dt_ns}) != rtire::Status::kOk) return 2;
  std::vector<double> r;
  while (ReadRow(r, 31)) {
    rtire::WheelInput in;
    in.carrier.centre_pos_E_m = V3(r, 0);
    in.carrier.centre_vel_E_mps = V3(r, 3);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) in.carrier.R_EC(i, j) = r[static_cast<std::size_t>(6 + 3 * i + j)];
    in.carrier.carrier_angvel_E_radps = V3(r, 15);
    in.omega_radps = r[18];
    in.p_pa = r[19];
    in.road_given = r[20] != 0.0;
    in.road.point_E_m = V3(r, 21);
    in.road.normal_E = V3(r, 24);
    in.road.velocity_E_mps = V3(r, 27);
    in.road.mu_scale = r[30];
    rtire::test_support::StepRecord o;
    const rtire::StepStatus st = tire->Step(in, o, o);
    WriteStep(st, o, false);
    Hex(o.Rl_m);
    for (int i = 0; i < 3; ++i) Hex(o.centre.F_E_N[i]);
    for (int i = 0; i < 3; ++i) Hex(o.centre.M_E_Nm[i]);
    for (int i = 0; i < 3; ++i) Hex(o.P_E_m[i]);
    for (int k = 0; k < 9; ++k) Hex(o.R_EW.data()[k]);
    std::printf("\n");
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: python_reference evaluate BUILTIN wrench|all | step BUILTIN DT_NS EXTRAS | wheel BUILTIN DT_NS\n");
    return 2;
  }
  const rtire::BuiltinTyre* b = rtire::FindBuiltinTyre(argv[2]);
  if (b == nullptr) return 2;
  static rtire::tir::Document doc;
  rtire::Model model;
  rtire::LoadError err;
  if (doc.Parse(b->text).status != rtire::Status::kOk || rtire::LoadModel(doc, model, err) != rtire::Status::kOk)
    return 2;
  if (std::strcmp(argv[1], "evaluate") == 0) return Evaluate(model, std::strcmp(argv[3], "all") == 0);
  if (std::strcmp(argv[1], "wheel") == 0) return StepWheel(model, std::atoll(argv[3]));
  if (std::strcmp(argv[1], "step") == 0 && argc == 5)
    return Step(model, std::atoll(argv[3]), std::strcmp(argv[4], "1") == 0);
  return 2;
}
