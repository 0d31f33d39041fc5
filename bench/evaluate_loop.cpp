// The C++ side of bench/python_evaluate.py: rtire::Evaluate in a plain loop over the points the
// script holds (the same arrays Tyre.evaluate gets), in a shared library the script loads with
// ctypes, so both sides run in one process, pass after pass, under the same machine load.
#include <chrono>
#include <cstddef>
#include <cstdint>

#include "rtire/builtin_tyres.h"
#include "rtire/law_load.h"
#include "rtire/model.h"
#include "rtire/tir.h"

namespace {

rtire::tir::Document doc;  // the bench's parse scratch (one caller, one thread)

}  // namespace

extern "C" {

/// Loads the built-in tyre `name` into `model` (storage of at least sizeof(rtire::Model) bytes,
/// rtire_bench_model_size()); 0 on success.
__attribute__((visibility("default"))) int rtire_bench_load(const char* name, void* model) {
  const rtire::BuiltinTyre* b = rtire::FindBuiltinTyre(name);
  rtire::LoadError err;
  if (b == nullptr || doc.Parse(b->text).status != rtire::Status::kOk) return 1;
  return rtire::LoadModel(doc, *static_cast<rtire::Model*>(model), err) == rtire::Status::kOk ? 0 : 1;
}

__attribute__((visibility("default"))) std::size_t rtire_bench_model_size() { return sizeof(rtire::Model); }

/// The law over n points given as 9 columns (F_z N, kappa, alpha rad, gamma rad, v_x m/s,
/// omega rad/s unused (free rolling), p Pa, phi_t 1/m, mu_road), writing the outputs
/// Tyre.evaluate(outputs="wrench") returns: out[k * n + i] for F_x, F_y, F_z, M_x, M_y, M_z, R_e,
/// R_l, and health[i]. Returns the loop's time, s.
__attribute__((visibility("default"))) double rtire_bench_evaluate(const void* model_storage, const double* const* col,
                                                                   std::size_t n, double* out,
                                                                   std::uint32_t* health) {
  const rtire::Model& model = *static_cast<const rtire::Model*>(model_storage);
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < n; ++i) {
    rtire::SlipInput s;
    s.Fz_N = col[0][i];
    s.kappa = col[1][i];
    s.alpha_rad = col[2][i];
    s.gamma_rad = col[3][i];
    s.vx_mps = col[4][i];
    s.omega_radps = col[5][i];
    s.p_pa = col[6][i];
    s.phit_1pm = col[7][i];
    s.mu_road = col[8][i];
    const rtire::ForceOutput o = rtire::Evaluate(model, rtire::MakeSteadyState(s), rtire::Outputs::kWrench);
    out[0 * n + i] = o.Fx_N;
    out[1 * n + i] = o.Fy_N;
    out[2 * n + i] = o.Fz_N;
    out[3 * n + i] = o.Mx_Nm;
    out[4 * n + i] = o.My_Nm;
    out[5 * n + i] = o.Mz_Nm;
    out[6 * n + i] = o.extras.Re_m;
    out[7 * n + i] = o.extras.Rl_m;
    health[i] = o.health.bits;
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // extern "C"
