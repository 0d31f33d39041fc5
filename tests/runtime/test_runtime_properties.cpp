// ZeroSlipProperties (models.h): the runtime's R_e, relaxation lengths, slip stiffnesses and
// saturation slips without a law call must equal, bit for bit, what the law reports in its
// extras at zero slip (what the runtime used to get from a full zero-slip evaluation).
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "rtire/model.h"
#include "support/shared_data.h"
#include "support/tyres.h"

namespace rtire::test {
namespace {

bool SameBits(Real a, Real b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Compares every property against the zero-slip extras over a grid of operating points; returns
// the number of points compared.
int CompareOverGrid(const Model& m, const std::string& what) {
  const Real Fz_ref = Geometry(m).Kz_Npm * Real(0.02);  // ~ a rated load for every law's file
  int n = 0;
  for (const Real Fz : {Real(0), Real(1), Real(0.3) * Fz_ref, Fz_ref, Real(2.5) * Fz_ref, Real(2e6)}) {
    for (const Real gamma : {Real(0), Real(0.05), Real(-0.12)}) {
      for (const Real vx : {Real(20), Real(-12), Real(0.3), Real(0)}) {
        for (const Real omega : {Real(0), Real(60), Real(-35)}) {
          for (const Real p : {Real(0), Real(2.6e5)}) {
            for (const Real mu : {Real(1), Real(0.6)}) {
              SlipInput s;
              s.Fz_N = Fz;
              s.gamma_rad = gamma;
              s.vx_mps = vx;
              s.omega_radps = omega;
              s.omega_given = true;
              s.p_pa = p;
              s.mu_road = mu;
              const ModelExtras x = Evaluate(m, MakeSteadyState(s)).extras;
              const RuntimeProperties r = ZeroSlipProperties(m, Fz, gamma, vx, omega, p, mu);
              const std::string at = what + " at Fz " + std::to_string(Fz) + " gamma " +
                                     std::to_string(gamma) + " vx " + std::to_string(vx) +
                                     " omega " + std::to_string(omega) + " p " + std::to_string(p) +
                                     " mu " + std::to_string(mu);
              EXPECT_TRUE(SameBits(r.Re_m, x.Re_m)) << at << ": Re " << r.Re_m << " vs " << x.Re_m;
              EXPECT_TRUE(SameBits(r.sigma_x_m, x.sigma_x_m)) << at << ": sigma_x " << r.sigma_x_m << " vs " << x.sigma_x_m;
              EXPECT_TRUE(SameBits(r.sigma_y_m, x.sigma_y_m)) << at << ": sigma_y " << r.sigma_y_m << " vs " << x.sigma_y_m;
              EXPECT_TRUE(SameBits(r.Kxk_N, x.Kxk_N)) << at << ": Kxk " << r.Kxk_N << " vs " << x.Kxk_N;
              EXPECT_TRUE(SameBits(r.Kya_Nprad, x.Kya_Nprad)) << at << ": Kya " << r.Kya_Nprad << " vs " << x.Kya_Nprad;
              EXPECT_TRUE(SameBits(r.kappa_sat, x.kappa_sat)) << at << ": kappa_sat " << r.kappa_sat << " vs " << x.kappa_sat;
              EXPECT_TRUE(SameBits(r.alpha_sat_rad, x.alpha_sat_rad)) << at << ": alpha_sat " << r.alpha_sat_rad << " vs " << x.alpha_sat_rad;
              ++n;
            }
          }
        }
      }
    }
  }
  return n;
}

TEST(ZeroSlipProperties, EqualTheZeroSlipExtrasOfEveryShippedTyre) {
  // GIVEN every property file in data/tyres (all seven laws)
  const std::vector<std::string> files = ShippedTyreFiles();
  ASSERT_GE(files.size(), 8u);
  for (const std::string& f : files) {
    const auto t = LoadTyreFile(f);
    ASSERT_EQ(t->status, Status::kOk) << f;
    Model m = t->model;
    // WHEN the properties are computed over loads, camber, speeds, spin, pressure and friction
    // THEN each equals the law's zero-slip extras bit for bit
    EXPECT_EQ(CompareOverGrid(m, f), 864);
    if (m.kind == KindOf<mf::Params>()) {  // the runtime's options, and the other switches
      m.mf.options.low_speed_model = false;
      CompareOverGrid(m, f + " (runtime options)");
      m.mf.options.turn_slip = true;
      CompareOverGrid(m, f + " (turn slip)");
      m.mf.options.alpha_star = true;
      CompareOverGrid(m, f + " (alpha*)");
      m.mf.options.limits_and_low_speed = false;
      CompareOverGrid(m, f + " (no limits)");
    }
  }
}

TEST(ZeroSlipProperties, EqualTheZeroSlipExtrasOfTheReferenceMagicFormulaFiles) {
  RTIRE_REQUIRE_SHARED_DATA();
  // GIVEN the MF 5.2 / 6.1 / 6.2 files of the shared data (Chrono, MFeval)
  int loaded = 0;
  for (const char* dir : {"tir/chrono", "tir/mfeval"}) {
    for (const std::string& f : TirFiles(SharedData(dir))) {
      const auto t = LoadTyreFile(f);
      if (t->status != Status::kOk || t->model.kind != KindOf<mf::Params>()) continue;
      ++loaded;
      Model m = t->model;
      m.mf.options.low_speed_model = false;
      // WHEN / THEN as for the shipped tyres, with the runtime's options and with turn slip
      CompareOverGrid(m, f);
      m.mf.options.turn_slip = true;
      CompareOverGrid(m, f + " (turn slip)");
    }
  }
  EXPECT_GE(loaded, 5);
}

// A deterministic input over the wide envelope (splitmix64 -> [lo, hi)).
struct Stream {
  std::uint64_t s;
  Real Uniform(Real lo, Real hi) {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    z ^= z >> 31;
    return lo + (hi - lo) * static_cast<Real>(static_cast<double>(z >> 11) * 0x1p-53);
  }
};

TEST(Outputs, WrenchOnlyGivesTheSameWrenchHealthAndRadiiAsAll) {
  // GIVEN every shipped tyre and wide random inputs (airborne, deep slip, camber clip, reverse)
  const std::vector<std::string> files = ShippedTyreFiles();
  ASSERT_GE(files.size(), 8u);
  for (const std::string& f : files) {
    const auto t = LoadTyreFile(f);
    ASSERT_EQ(t->status, Status::kOk) << f;
    const Model& m = t->model;
    const Real Fz_ref = Geometry(m).Kz_Npm * Real(0.02);
    Stream rng{0x5eed};
    for (int i = 0; i < 2000; ++i) {
      SlipInput s;
      s.Fz_N = i % 10 == 0 ? Real(0) : rng.Uniform(0, 3 * Fz_ref);
      s.kappa = rng.Uniform(Real(-1.5), Real(1.5));
      s.alpha_rad = rng.Uniform(Real(-0.6), Real(0.6));
      s.gamma_rad = rng.Uniform(Real(-1.2), Real(1.2));
      s.phit_1pm = rng.Uniform(Real(-0.2), Real(0.2));
      s.vx_mps = rng.Uniform(Real(-40), Real(40));
      s.mu_road = rng.Uniform(Real(0.2), Real(1.2));
      s = MakeSteadyState(s);
      // WHEN evaluated with every output and with the wrench only
      const ForceOutput all = Evaluate(m, s, Outputs::kAll);
      const ForceOutput wrench = Evaluate(m, s, Outputs::kWrench);
      // THEN the wrench, health and radii are the same bits
      const std::string at = f + " input " + std::to_string(i);
      for (const auto field : {&ForceOutput::Fx_N, &ForceOutput::Fy_N, &ForceOutput::Fz_N,
                               &ForceOutput::Mx_Nm, &ForceOutput::My_Nm, &ForceOutput::Mz_Nm})
        ASSERT_TRUE(SameBits(all.*field, wrench.*field)) << at;
      ASSERT_EQ(all.health.bits, wrench.health.bits) << at;
      ASSERT_TRUE(SameBits(all.extras.Re_m, wrench.extras.Re_m)) << at;
      ASSERT_TRUE(SameBits(all.extras.Rl_m, wrench.extras.Rl_m)) << at;
      // AND Harty, the Magic Formula, linear and Fiala skip the rest (the point of the option)
      if (m.kind == KindOf<harty::Params>() || m.kind == KindOf<mf::Params>() ||
          m.kind == KindOf<linear::Params>() || m.kind == KindOf<fiala::Params>()) {
        ASSERT_EQ(wrench.extras.sigma_x_m, 0) << at;
        ASSERT_EQ(wrench.extras.Kya_Nprad, 0) << at;
        ASSERT_EQ(wrench.extras.contact_length_m, 0) << at;
        ASSERT_EQ(wrench.extras.mu_x, 0) << at;
      }
    }
  }
}

TEST(ZeroSlipProperties, NoneModelGivesZeros) {
  // GIVEN no model WHEN asked THEN every property is zero (and nothing is evaluated)
  const RuntimeProperties r = ZeroSlipProperties(Model{}, Real(4000), 0, Real(20), Real(60), 0, 1);
  EXPECT_EQ(r.Re_m, 0);
  EXPECT_EQ(r.Kxk_N, 0);
  EXPECT_EQ(r.sigma_y_m, 0);
}

}  // namespace
}  // namespace rtire::test
