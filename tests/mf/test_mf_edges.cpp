// Magic Formula behaviour beyond the reference rows: each deliberate difference from MFeval
// (docs/magic-formula.md, "Differences from MFeval") tested on its own, plus finite output for any
// finite input, non-finite input flagged, no allocation, load-time rejections, TYRESIDE mirroring
// and a few values computed by hand from the spec's equations.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mf_rows.h"
#include "support/alloc_guard.h"
#include "rtire/law_load.h"

namespace rtire::test {
namespace {

const mf::Options kAllModes[] = {
    {true, false, false}, {true, false, true}, {true, true, false}, {true, true, true},
    {false, false, false}, {false, false, true}, {false, true, false}, {false, true, true},
};

bool AllFinite(const ForceOutput& o) {
  const ModelExtras& e = o.extras;
  const double v[] = {o.Fx_N, o.Fy_N, o.Fz_N, o.Mx_Nm, o.My_Nm, o.Mz_Nm, e.Re_m, e.Rl_m, e.rho_m,
                      e.contact_length_m, e.contact_width_m, e.trail_m, e.Mzr_Nm, e.mu_x, e.mu_y,
                      e.Cx_Npm, e.Cy_Npm, e.Cz_Npm, e.Kxk_N, e.Kya_Nprad, e.sigma_x_m, e.sigma_y_m,
                      e.kappa_sat, e.alpha_sat_rad};
  for (const double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

std::unique_ptr<LoadedTyre> Load(const std::string& folder) {
  auto t = LoadTyreFile(MfTirPath(folder));
  EXPECT_EQ(t->status, Status::kOk) << folder;
  return t;
}

// Deterministic pseudo-random numbers (no <random> distribution differences across libraries).
struct Lcg {
  std::uint64_t s = 0x9E3779B97F4A7C15ull;
  double Next() {  // [0, 1)
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(s >> 11) * (1.0 / 9007199254740992.0);
  }
  double In(double lo, double hi) { return lo + (hi - lo) * Next(); }
  template <std::size_t N>
  double Pick(const double (&v)[N]) { return v[static_cast<std::size_t>(Next() * N) % N]; }
};

// ---- Difference 1: turn slip at phit = 0 (MFeval: zeta7 = acos(0/0), Mz = NaN) ----
TEST(MfDifferences, TurnSlipMzIsTheFiniteLimitAtZeroPhit) {
  RTIRE_REQUIRE_SHARED_DATA();
  for (const char* folder : {"mf61", "mf62"}) {
    auto tyre = Load(folder);
    const mf::Prepared& p = tyre->model.mf;
    CsvTable t;
    ASSERT_TRUE(ReadCsv(SharedData(std::string("mf/") + folder + "/turn_slip.csv"), t));
    int nan_rows = 0;
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
      if (!std::isnan(t.Num(i, "Mz"))) continue;
      ++nan_rows;
      // GIVEN a row where MFeval's Mz is NaN (turn-slip mode, phit = 0)
      MfRow row = ReadMfRow(t, i);
      ASSERT_EQ(row.in.phit_1pm, 0.0);
      ASSERT_TRUE(row.opt.turn_slip);
      // WHEN rtire evaluates it and its neighbours at phit = +-1e-9 1/m
      const ForceOutput at0 = mf::Evaluate(p, row.in, row.opt);
      for (const double d : {1e-9, -1e-9}) {
        MfRow near = row;
        near.in.phit_1pm = d;
        const ForceOutput o = mf::Evaluate(p, near.in, near.opt);
        // THEN Mz is finite and continuous in phit (the limit, not 0/0)
        ASSERT_TRUE(std::isfinite(at0.Mz_Nm));
        EXPECT_NEAR(at0.Mz_Nm, o.Mz_Nm, 1e-6 * std::max(1.0, std::abs(o.Mz_Nm))) << folder << " line " << i + 2;
        EXPECT_NEAR(at0.extras.Mzr_Nm, o.extras.Mzr_Nm, 1e-6 * std::max(1.0, std::abs(o.extras.Mzr_Nm)));
      }
      // and every other output still equals MFeval's
      EXPECT_NEAR(at0.Fy_N, t.Num(i, "Fy"), 1e-9 * std::max(1.0, std::abs(t.Num(i, "Fy"))));
    }
    EXPECT_EQ(nan_rows, 38) << folder << ": README lists 38 NaN rows per file";
  }
}

// ---- Difference 2: turn slip at Vx = 0 (MFeval: BHyp = x/0 and Inf*0 -> NaN) ----
TEST(MfDifferences, TurnSlipAtStandstillIsFinite) {
  RTIRE_REQUIRE_SHARED_DATA();
  auto tyre = Load("mf61");
  for (const mf::Options& opt : {mf::Options{true, false, true}, mf::Options{true, true, true}}) {
    SlipInput in;
    in.Fz_N = 6000;
    in.kappa = 0.1;
    in.alpha_rad = 0.05;
    in.phit_1pm = 0.2;
    in.vx_mps = 0;
    const ForceOutput o = mf::Evaluate(tyre->model.mf, MakeSteadyState(in), opt);
    EXPECT_TRUE(AllFinite(o));
    // At standstill the low-speed model removes slip: no Fx, Fy, My, Mz (as in MFeval's 111 rows).
    EXPECT_EQ(o.Fx_N, 0.0);
    EXPECT_EQ(o.Fy_N, 0.0);
    EXPECT_EQ(o.My_Nm, 0.0);
    EXPECT_TRUE(o.health.Has(Health::kLowSpeed));
  }
}

// ---- Difference 3: Re iterated to convergence per point ----
// MFeval's `while abs(Re_old - Re) > 1e-9` runs on the whole vector of a call and stops when the
// first row converges, so its Re (and omega, Rl) depend on the other rows of the call (<= 3.3e-7 m
// in the tables). rtire's Re is the fixed point of each point.
TEST(MfDifferences, EffectiveRadiusIsConvergedPerPoint) {
  RTIRE_REQUIRE_SHARED_DATA();
  auto tyre = Load("mf61");
  const mf::Prepared& p = tyre->model.mf;
  for (const double kappa : {-1.0, -0.3, 0.0, 0.2, 1.0}) {
    for (const double vx : {0.5, 5.0, 16.6, 40.0}) {
      SlipInput in;
      in.Fz_N = 5000;
      in.kappa = kappa;
      in.vx_mps = vx;
      const ForceOutput o = mf::Evaluate(p, MakeSteadyState(in), mf::Options{false, false, false});
      const double Re = o.extras.Re_m;
      const double omega = vx * (1 + kappa) / Re;  // spec §6
      const double Cz = p.VERTICAL_STIFFNESS;
      const double Re_fp = mf::FreeRadius(p, omega) -
                           (p.FNOMIN / Cz) * (p.DREFF * std::atan(p.BREFF * in.Fz_N / p.FNOMIN) +
                                              p.FREFF * in.Fz_N / p.FNOMIN);
      EXPECT_NEAR(Re, Re_fp, 1e-9) << "kappa " << kappa << " vx " << vx;
    }
  }
}

// ---- Difference 4: the MF 6.2 loaded radius stays on the physical branch Rl <= R_omega ----
TEST(MfDifferences, LoadedRadiusSolvesTheVerticalLawOnThePhysicalBranch) {
  RTIRE_REQUIRE_SHARED_DATA();
  for (const char* folder : {"mf62", "mf52"}) {
    auto tyre = Load(folder);
    const mf::Prepared& p = tyre->model.mf;
    for (const char* file : {"load.csv", "camber.csv", "pure_lat.csv"}) {
      CsvTable t;
      ASSERT_TRUE(ReadCsv(SharedData(std::string("mf/") + folder + "/" + file), t));
      int beyond = 0, at_free = 0;
      double worst = 0;
      for (std::size_t i = 0; i < t.rows.size(); ++i) {
        const MfRow row = ReadMfRow(t, i);
        const ForceOutput o = mf::Evaluate(p, row.in, row.opt);
        const double omega = t.Num(i, "omega");
        const double R_omega = mf::FreeRadius(p, omega);
        const bool limits = row.opt.limits_and_low_speed;
        const double Fz = limits ? std::min(row.in.Fz_N, static_cast<double>(p.FZMAX)) : row.in.Fz_N;
        const double gamma = limits ? std::clamp(row.in.gamma_rad, static_cast<double>(p.CAMMIN),
                                                 static_cast<double>(p.CAMMAX))
                                    : row.in.gamma_rad;
        const double dpi = (t.Num(i, "P_used") - p.NOMPRES) / p.NOMPRES;
        const double Rl = o.extras.Rl_m;
        if (t.Num(i, "Rl") > R_omega + 2e-6) ++beyond;  // MFeval's fminsearch beyond R_omega
        // THEN rtire's Rl never exceeds the free radius ...
        EXPECT_LE(Rl, R_omega + 1e-12) << folder << "/" << file << " line " << i + 2;
        const double Fz_at_Rl = mf::LoadFromRadius(p, Rl, gamma, omega, dpi, o.Fx_N, o.Fy_N);
        if (Rl >= R_omega - 1e-12) {
          // ... and where it equals it, the camber deflection alone already carries more than Fz
          ++at_free;
          EXPECT_GE(Fz_at_Rl, Fz - 1e-9 * p.FNOMIN) << folder << "/" << file << " line " << i + 2;
        } else {
          // ... else the fixed 5-step Newton solve has inverted the vertical law
          worst = std::max(worst, std::abs(Fz_at_Rl - Fz));
          EXPECT_NEAR(Fz_at_Rl, Fz, 1e-9 * p.FNOMIN) << folder << "/" << file << " line " << i + 2;
        }
      }
      std::printf("%s/%s: MFeval Rl beyond R_omega on %d rows; rtire Rl = R_omega on %d rows; "
                  "max |Fz(Rl) - Fz| = %.3g N\n", folder, file, beyond, at_free, worst);
    }
  }
}

// The Newton solve stops after a step below 1e-6 m: quadratic convergence leaves an error of
// about |F''/2F'| (1e-6 m)^2, |F''/2F'| ~ 1/rho. Checked against a bisection to rounding over
// loads from 5 N to 3 Fz0, camber, Fx, Fy and spin (the table limit is 2e-6 m).
TEST(MfDifferences, LoadedRadiusNewtonStopIsWithin1e8mOfTheExactRoot) {
  RTIRE_REQUIRE_SHARED_DATA();
  for (const char* folder : {"mf62", "mf52"}) {
    auto tyre = Load(folder);
    const mf::Prepared& p = tyre->model.mf;
    double worst = 0;
    int solved = 0;
    for (const double load : {0.00125, 0.01, 0.1, 0.5, 1.0, 1.5, 2.0})
      for (const double gamma : {-0.1, 0.0, 0.05, 0.1})
        for (const double fx : {-0.8, 0.0, 0.5})
          for (const double fy : {-0.8, 0.0, 0.8})
            for (const double omega : {0.0, 50.0, 120.0}) {
              const double Fz = load * p.FNOMIN, Fx = fx * Fz, Fy = fy * Fz;
              const double R_omega = mf::FreeRadius(p, omega);
              double rho = 0;
              // WHEN the loaded radius is solved
              const double Rl = mf::LoadedRadius(p, Fz, Fx, Fy, gamma, omega, 0, R_omega, rho);
              // THEN it is the bisection root of Fz62(Rl) = Fz (where one exists below R_omega)
              if (mf::LoadFromRadius(p, R_omega, gamma, omega, 0, Fx, Fy) >= Fz) continue;
              double lo = R_omega - p.UNLOADED_RADIUS * 0.2, hi = R_omega;
              // (no root on the bracket: a load beyond what this Fx, Fy leave of the law)
              if (!(mf::LoadFromRadius(p, lo, gamma, omega, 0, Fx, Fy) > Fz)) continue;
              for (int i = 0; i < 200 && hi - lo > 0; ++i) {
                const double mid = 0.5 * (lo + hi);
                if (mid <= lo || mid >= hi) break;
                (mf::LoadFromRadius(p, mid, gamma, omega, 0, Fx, Fy) > Fz ? lo : hi) = mid;
              }
              worst = std::max(worst, std::abs(Rl - 0.5 * (lo + hi)));
              EXPECT_NEAR(Rl, 0.5 * (lo + hi), 1e-8) << folder << " Fz " << Fz << " gamma " << gamma
                                                     << " Fx " << Fx << " Fy " << Fy << " omega " << omega;
              ++solved;
            }
    std::printf("%s: %d solves, max |Rl - root| = %.3g m\n", folder, solved, worst);
    EXPECT_GT(solved, 300);
  }
}

// ---- Finite output for any finite input; the safety net never fires ----
TEST(MfRobustness, FiniteForAnyFiniteInput) {
  RTIRE_REQUIRE_SHARED_DATA();
  std::vector<std::unique_ptr<LoadedTyre>> tyres;
  for (const char* f : {"mf52", "mf61", "mf62"}) tyres.push_back(Load(f));
  tyres.push_back(LoadTyreFile(SharedData("tir/chrono/HMMWV_Pac02Tire.tir")));
  tyres.push_back(LoadTyreFile(SharedData("tir/mfeval/FSAE_Defaults.tir")));
  const double kHalfPi = 1.5707963267948966;
  const double fz_pick[] = {0.0, 1e-9, 1.0, 100.0, 3000.0, 6752.0, 12000.0, 30000.0, 1e6};
  const double kappa_pick[] = {-1.0, 1.0, 0.0, -2.0, 2.0, -1e-12, 50.0};
  const double alpha_pick[] = {kHalfPi, -kHalfPi, kHalfPi - 1e-9, -(kHalfPi - 1e-9), 0.0, 1.2, -1.4};
  const double vx_pick[] = {0.0, 1e-9, -1e-9, 0.5, -0.5, 1.0, -1.0, 16.6, -30.0, 100.0};
  const double phit_pick[] = {0.0, 1e-14, -1e-14, 0.3, -2.0, 5.0};
  Lcg rng;
  int n = 0;
  for (const auto& t : tyres) {
    ASSERT_EQ(t->status, Status::kOk);
    const mf::Prepared& p = t->model.mf;
    for (int k = 0; k < 3000; ++k) {
      SlipInput in;
      in.Fz_N = rng.Next() < 0.5 ? rng.Pick(fz_pick) : rng.In(0, 3 * p.FZMAX);
      in.kappa = rng.Next() < 0.5 ? rng.Pick(kappa_pick) : rng.In(-1.5, 1.5);
      in.alpha_rad = rng.Next() < 0.5 ? rng.Pick(alpha_pick) : rng.In(-kHalfPi, kHalfPi);
      in.gamma_rad = rng.In(-0.6, 0.6);
      in.phit_1pm = rng.Next() < 0.5 ? rng.Pick(phit_pick) : rng.In(-1, 1);
      in.vx_mps = rng.Next() < 0.5 ? rng.Pick(vx_pick) : rng.In(-40, 40);
      in.p_pa = rng.Next() < 0.2 ? 0.0 : rng.In(0, 2 * p.PRESMAX);
      in.omega_given = rng.Next() < 0.3;
      in.omega_radps = in.omega_given ? rng.In(-200, 200) : 0.0;
      in.mu_road = rng.Next() < 0.1 ? 0.0 : rng.In(0.1, 1.5);
      mf::Options opt = kAllModes[static_cast<std::size_t>(k) % 8];
      opt.combined_slip = k % 3 != 0;  // every third point uncombined (USE_MODE 3), all 8 modes
      const ForceOutput o = mf::Evaluate(p, MakeSteadyState(in), opt);
      ++n;
      ASSERT_TRUE(AllFinite(o)) << "Fz " << in.Fz_N << " kappa " << in.kappa << " alpha " << in.alpha_rad
                                << " vx " << in.vx_mps << " mode " << mf::UseModeOf(opt)
                                << " combined " << opt.combined_slip;
      ASSERT_FALSE(o.health.Has(Health::kUnstable))
          << "safety net fired: Fz " << in.Fz_N << " kappa " << in.kappa << " alpha " << in.alpha_rad
          << " gamma " << in.gamma_rad << " phit " << in.phit_1pm << " vx " << in.vx_mps << " p " << in.p_pa
          << " omega " << in.omega_radps << " given " << in.omega_given << " mu " << in.mu_road
          << " mode " << mf::UseModeOf(opt) << " file " << static_cast<int>(&t - &tyres[0]);
    }
  }
  EXPECT_EQ(n, 15000);
}

TEST(MfRobustness, NonFiniteInputIsFlaggedAndReplaced) {
  RTIRE_REQUIRE_SHARED_DATA();
  auto tyre = Load("mf62");
  SlipInput in;
  in.Fz_N = std::nan("");
  in.kappa = std::numeric_limits<double>::infinity();
  in.alpha_rad = -std::numeric_limits<double>::infinity();
  in.vx_mps = std::nan("");
  const ForceOutput o = mf::Evaluate(tyre->model.mf, MakeSteadyState(in));
  EXPECT_TRUE(AllFinite(o));
  EXPECT_TRUE(o.health.Has(Health::kNonFiniteInput));
  EXPECT_EQ(o.Fx_N, 0.0);
  EXPECT_EQ(o.Fy_N, 0.0);
}

TEST(MfRobustness, LimitsAreClampedAndFlagged) {
  RTIRE_REQUIRE_SHARED_DATA();
  auto tyre = Load("mf61");
  const mf::Prepared& p = tyre->model.mf;
  SlipInput in;
  in.Fz_N = 5000;
  in.alpha_rad = 1.2;  // ALPMAX 0.96
  in.vx_mps = 20;
  const ForceOutput clamped = mf::Evaluate(p, MakeSteadyState(in), mf::Options{true, false, false});
  EXPECT_TRUE(clamped.health.Has(Health::kInputClamped));
  in.alpha_rad = p.ALPMAX;
  const ForceOutput at_max = mf::Evaluate(p, MakeSteadyState(in), mf::Options{true, false, false});
  EXPECT_FALSE(at_max.health.Has(Health::kInputClamped));
  EXPECT_EQ(clamped.Fy_N, at_max.Fy_N);
  in.alpha_rad = 1.2;
  const ForceOutput unlimited = mf::Evaluate(p, MakeSteadyState(in), mf::Options{false, false, false});
  EXPECT_FALSE(unlimited.health.Has(Health::kInputClamped));
  EXPECT_NE(unlimited.Fy_N, at_max.Fy_N);
}

TEST(MfRobustness, DoesNotAllocate) {
  RTIRE_REQUIRE_SHARED_DATA();
  auto t61 = Load("mf61");
  auto t62 = Load("mf62");
  auto t52 = Load("mf52");
  const Model* models[] = {&t61->model, &t62->model, &t52->model};
  double sink = 0;
  const AllocGuard guard;
  for (int i = 0; i < 3000; ++i) {
    SlipInput in;
    in.Fz_N = 1000 + i;
    in.kappa = -0.5 + 0.0003 * i;
    in.alpha_rad = -0.3 + 0.0002 * i;
    in.gamma_rad = 0.02;
    in.phit_1pm = 0.01;
    in.vx_mps = (i % 7) - 1.0;
    mf::Options opt = kAllModes[i % 8];
    opt.combined_slip = i % 5 != 0;  // uncombined too
    const ForceOutput o = mf::Evaluate(models[i % 3]->mf, MakeSteadyState(in), opt);
    sink += o.Fx_N + o.extras.Rl_m + Evaluate(*models[i % 3], MakeSteadyState(in)).Mz_Nm;
    sink += VerticalForce(*models[i % 3], 0.01, 0.1, in);
  }
  EXPECT_EQ(guard.allocations(), 0);
  EXPECT_TRUE(std::isfinite(sink));
}

// ---- Load-time decisions ----
std::string ReplaceLine(std::string text, const std::string& key, const std::string& line) {
  const std::size_t k = text.find("\n" + key);
  EXPECT_NE(k, std::string::npos) << key;
  const std::size_t end = text.find('\n', k + 1);
  return text.substr(0, k + 1) + line + text.substr(end);
}

TEST(MfLoad, UnsupportedUseModeIsAnErrorNotAZeroForce) {
  RTIRE_REQUIRE_SHARED_DATA();
  const std::string base = ReadText(MfTirPath("mf61"));
  for (const char* mode : {"0", "1", "2", "11", "122", "7"}) {
    auto t = LoadTyreText(ReplaceLine(base, "USE_MODE", std::string("USE_MODE = ") + mode));
    EXPECT_EQ(t->status, Status::kUnsupported) << "USE_MODE " << mode;
    EXPECT_EQ(t->load.key, "USE_MODE");
    EXPECT_GT(t->load.line, 0);
  }
  auto ok = LoadTyreText(ReplaceLine(base, "USE_MODE", "USE_MODE = 14"));
  EXPECT_EQ(ok->status, Status::kOk);
  EXPECT_FALSE(ok->model.mf.options.turn_slip);
  auto ts = LoadTyreText(ReplaceLine(base, "USE_MODE", "USE_MODE = 5"));
  ASSERT_EQ(ts->status, Status::kOk);
  EXPECT_TRUE(ts->model.mf.options.turn_slip);
  EXPECT_TRUE(ts->model.mf.options.combined_slip);
  // USE_MODE 3 (and 13, 123: the higher digits are the runtime's) is the uncombined mode
  for (const char* mode : {"3", "13", "123"}) {
    auto un = LoadTyreText(ReplaceLine(base, "USE_MODE", std::string("USE_MODE = ") + mode));
    ASSERT_EQ(un->status, Status::kOk) << mode;
    EXPECT_FALSE(un->model.mf.options.combined_slip) << mode;
    EXPECT_FALSE(un->model.mf.options.turn_slip) << mode;
  }
}

TEST(MfLoad, FittypSelectsTheVersionOrIsRejected) {
  RTIRE_REQUIRE_SHARED_DATA();
  const std::string base = ReadText(MfTirPath("mf61"));
  auto bad = LoadTyreText(ReplaceLine(base, "FITTYP", "FITTYP = 7"));
  EXPECT_EQ(bad->status, Status::kUnsupported);
  EXPECT_EQ(bad->load.key, "FITTYP");
  EXPECT_GT(bad->load.line, 0);
  for (const auto& [fittyp, version] : {std::pair<const char*, mf::Version>{"5", mf::Version::kMf52},
                                        {"6", mf::Version::kMf52}, {"52", mf::Version::kMf52},
                                        {"61", mf::Version::kMf61}, {"62", mf::Version::kMf62}}) {
    auto t = LoadTyreText(ReplaceLine(base, "FITTYP", std::string("FITTYP = ") + fittyp));
    ASSERT_EQ(t->status, Status::kOk) << fittyp;
    EXPECT_EQ(t->model.mf.version, version) << fittyp;
  }
  // No FITTYP: PROPERTY_FILE_FORMAT decides (ADAMS PAC2002 files).
  std::string no_fittyp = ReplaceLine(base, "FITTYP", "$ no fittyp");
  auto none = LoadTyreText(no_fittyp);
  EXPECT_EQ(none->status, Status::kUnsupported);  // 'USER' names no MF version
  auto pac = LoadTyreText(ReplaceLine(no_fittyp, "PROPERTY_FILE_FORMAT", "PROPERTY_FILE_FORMAT = 'PAC2002'"));
  ASSERT_EQ(pac->status, Status::kOk);
  EXPECT_EQ(pac->model.mf.version, mf::Version::kMf52);
}

TEST(MfLoad, DimensionalKeysFollowTheUnitsBlock) {
  RTIRE_REQUIRE_SHARED_DATA();
  std::string text = ReadText(MfTirPath("mf61"));
  text = ReplaceLine(text, "LENGTH", "LENGTH = 'mm'");
  text = ReplaceLine(text, "UNLOADED_RADIUS", "UNLOADED_RADIUS = 393.6");
  auto mm = LoadTyreText(text);
  auto si = LoadTyreFile(MfTirPath("mf61"));
  ASSERT_EQ(mm->status, Status::kOk);
  // R0 converted to m; a force/length key is scaled by 1/0.001; dimensionless keys untouched.
  EXPECT_NEAR(mm->model.mf.UNLOADED_RADIUS, 0.3936, 1e-12);
  EXPECT_NEAR(mm->model.mf.VERTICAL_STIFFNESS, si->model.mf.VERTICAL_STIFFNESS * 1000.0,
              1e-6 * si->model.mf.VERTICAL_STIFFNESS * 1000.0);
  EXPECT_EQ(mm->model.mf.PKY1, si->model.mf.PKY1);
}

// ---- TYRESIDE mirroring at load ----
TEST(MfMirroring, OtherSideMountIsTheMirrorImage) {
  RTIRE_REQUIRE_SHARED_DATA();
  for (const char* folder : {"mf61", "mf52"}) {
    const std::string path = MfTirPath(folder);
    const std::string text = ReadText(path);
    tir::Document d1, d2;
    ASSERT_EQ(d1.Parse(text).status, Status::kOk);
    ASSERT_EQ(d2.Parse(text).status, Status::kOk);
    mf::Params as_file, other;
    LoadError err;
    ASSERT_EQ(mf::Load(d1, as_file, err), Status::kOk);
    mf::LoadOptions opt;
    opt.mount_side = as_file.file_side == mf::Side::kRight ? mf::Side::kLeft : mf::Side::kRight;
    if (as_file.file_side == mf::Side::kAsFile) {
      // MF 5.2 sample has no TYRESIDE: LEFT assumed
      opt.mount_side = mf::Side::kRight;
    }
    ASSERT_EQ(mf::Load(d2, other, err, opt), Status::kOk);
    EXPECT_TRUE(other.mirrored) << folder;
    const mf::Prepared other_p = mf::Prepare(other), as_file_p = mf::Prepare(as_file);
    Lcg rng;
    for (int k = 0; k < 400; ++k) {
      SlipInput in;
      in.Fz_N = rng.In(500, 1.5 * as_file.FNOMIN);
      in.kappa = rng.In(-0.4, 0.4);
      in.alpha_rad = rng.In(-0.3, 0.3);
      in.gamma_rad = rng.In(-0.1, 0.1);
      in.vx_mps = rng.In(2, 30);
      SlipInput mirror = in;
      mirror.alpha_rad = -in.alpha_rad;
      mirror.gamma_rad = -in.gamma_rad;
      for (const mf::Options& o : {mf::Options{true, false, false}, mf::Options{false, true, false}}) {
        const ForceOutput a = mf::Evaluate(other_p, MakeSteadyState(in), o);
        const ForceOutput b = mf::Evaluate(as_file_p, MakeSteadyState(mirror), o);
        const double tol = 1e-10;
        EXPECT_NEAR(a.Fx_N, b.Fx_N, tol * std::max(1.0, std::abs(b.Fx_N)));
        EXPECT_NEAR(a.Fy_N, -b.Fy_N, tol * std::max(1.0, std::abs(b.Fy_N)));
        EXPECT_NEAR(a.Mx_Nm, -b.Mx_Nm, tol * std::max(1.0, std::abs(b.Mx_Nm)));
        EXPECT_NEAR(a.My_Nm, b.My_Nm, tol * std::max(1.0, std::abs(b.My_Nm)));
        EXPECT_NEAR(a.Mz_Nm, -b.Mz_Nm, tol * std::max(1.0, std::abs(b.Mz_Nm))) << folder << " k " << k;
      }
    }
  }
}

// ---- Values computed by hand from the spec (§3, §6) ----
TEST(MfHandValues, StiffnessesAtNominalLoad) {
  RTIRE_REQUIRE_SHARED_DATA();
  auto tyre = Load("mf61");
  const mf::Prepared& p = tyre->model.mf;
  SlipInput in;
  in.Fz_N = p.FNOMIN;  // dfz = 0 (LFZO = 1)
  in.vx_mps = 16.6;
  in.p_pa = p.NOMPRES;  // dpi = 0
  const ForceOutput o = mf::Evaluate(p, MakeSteadyState(in), mf::Options{false, false, false});
  // Kxk = Fz (PKX1 + 0) exp(0) LKX; Kya = PKY1 Fz0 sin(PKY4 atan(1/PKY2)) LKY (gamma = 0)
  EXPECT_NEAR(o.extras.Kxk_N, p.FNOMIN * p.PKX1 * p.LKX, 1e-9 * p.FNOMIN * p.PKX1);
  EXPECT_NEAR(o.extras.Kya_Nprad, p.PKY1 * p.FNOMIN * std::sin(p.PKY4 * std::atan(1.0 / p.PKY2)) * p.LKY,
              1e-9 * std::abs(p.PKY1 * p.FNOMIN));
  // sigma = |K/C| with C = LONGITUDINAL/LATERAL_STIFFNESS at dfz = dpi = 0
  EXPECT_NEAR(o.extras.sigma_x_m, std::abs(o.extras.Kxk_N / p.LONGITUDINAL_STIFFNESS), 1e-12);
  // MF 6.1 Rl: rho from Q_FZ2 x^2 + Q_FZ1 x = Fz/((1 + Q_V2 R0|w|/V0 - (Q_FCX Fx/Fz0)^2 - (Q_FCY Fy/Fz0)^2) Fz0)
  const double omega = 16.6 / o.extras.Re_m;
  const double fx = p.Q_FCX * o.Fx_N / p.FNOMIN, fy = p.Q_FCY * o.Fy_N / p.FNOMIN;
  const double f = p.FNOMIN / ((1 + p.Q_V2 * p.UNLOADED_RADIUS / p.LONGVL * std::abs(omega) - fx * fx - fy * fy) * p.FNOMIN);
  const double x = (-p.Q_FZ1 + std::sqrt(p.Q_FZ1 * p.Q_FZ1 + 4 * p.Q_FZ2 * f)) / (2 * p.Q_FZ2);
  EXPECT_NEAR(o.extras.rho_m, x * p.UNLOADED_RADIUS, 1e-9);
  EXPECT_NEAR(o.extras.Rl_m, mf::FreeRadius(p, omega) - x * p.UNLOADED_RADIUS, 1e-9);
}

TEST(MfHandValues, VerticalForceInvertsTheLoadedRadius) {
  RTIRE_REQUIRE_SHARED_DATA();
  for (const char* folder : {"mf61", "mf62"}) {
    auto tyre = Load(folder);
    const mf::Prepared& p = tyre->model.mf;
    SlipInput in;
    in.gamma_rad = 0.03;
    in.p_pa = p.NOMPRES;
    double last = 0;
    for (double pen = 0.001; pen < 0.05; pen += 0.001) {
      const double fz = mf::VerticalForce(p, pen, 0.0, in);
      EXPECT_GT(fz, last) << folder << " pen " << pen;  // rises with deflection
      last = fz;
      const double R_omega = mf::FreeRadius(p, 0.0);
      EXPECT_NEAR(fz, mf::LoadFromRadius(p, R_omega - pen, in.gamma_rad, 0.0, 0.0, 0.0, 0.0), 1e-9 * fz);
      // damping adds VERTICAL_DAMPING * rate
      EXPECT_NEAR(mf::VerticalForce(p, pen, 0.2, in) - fz, p.VERTICAL_DAMPING * 0.2, 1e-9 * fz);
    }
    EXPECT_EQ(mf::VerticalForce(p, -0.01, 0.0, in), 0.0);
  }
}

// ---- Uncombined forces and moments (USE_MODE 3) ----
SlipInput UncombinedPoint(Real Fz, Real kappa, Real alpha, Real gamma) {
  SlipInput in;
  in.Fz_N = Fz;
  in.kappa = kappa;
  in.alpha_rad = alpha;
  in.gamma_rad = gamma;
  in.vx_mps = 20;  // above VXLOW: no low-speed scaling
  return MakeSteadyState(in);
}

TEST(MfUncombined, ForcesArePureSlipAndMzIsMfevalsMz0) {
  // GIVEN rtire's MF 6.1 tyre, combined (default) and uncombined (USE_MODE 3) options
  auto tyre = LoadTyreFile(std::string(RTIRE_SOURCE_DIR) + "/data/tyres/mf61_car.tir");
  ASSERT_EQ(tyre->status, Status::kOk);
  const mf::Prepared& p = tyre->model.mf;
  mf::Options comb, unc;
  unc.combined_slip = false;
  for (const Real kappa : {Real(-0.2), Real(0.08)}) {
    for (const Real alpha : {Real(-0.1), Real(0.05), Real(0.2)}) {
      for (const Real gamma : {Real(0), Real(0.04)}) {
        // WHEN evaluated uncombined at (kappa, alpha), and combined with one slip set to 0
        const ForceOutput u = mf::Evaluate(p, UncombinedPoint(4000, kappa, alpha, gamma), unc);
        const ForceOutput cx = mf::Evaluate(p, UncombinedPoint(4000, kappa, 0, gamma), comb);
        const ForceOutput cy = mf::Evaluate(p, UncombinedPoint(4000, 0, alpha, gamma), comb);
        const ForceOutput u0 = mf::Evaluate(p, UncombinedPoint(4000, kappa, alpha, 0), unc);
        // THEN Fx = Fx0(kappa) and Fy = Fy0(alpha): the combined forces at the other slip = 0,
        // where G = 1 and SVyk = 0 exactly (4.E50-4.E67)
        EXPECT_DOUBLE_EQ(u.Fx_N, cx.Fx_N) << kappa << " " << alpha << " " << gamma;
        EXPECT_DOUBLE_EQ(u.Fy_N, cy.Fy_N) << kappa << " " << alpha << " " << gamma;
        // AND Mz = Mz0 of MFeval's calculateMz0 (4.E31-4.E36): -t0 Fy0(gamma = 0) + Mzr0, with
        // t0 the trail of the pure slip angle (the combined one at kappa = 0, there without the
        // LFZO factor, 1 here) and Mzr0 the combined residual torque at kappa = 0 times cos alpha'
        const Real vsy = std::tan(alpha) * Real(20);
        const Real cos_alpha_p = Real(20) / (std::sqrt(Real(400) + vsy * vsy) + Real(1e-6));
        const Real t0 = cy.extras.trail_m / p.LFZO;
        const Real Mzr0 = cy.extras.Mzr_Nm * cos_alpha_p;
        EXPECT_NEAR(u.extras.trail_m, t0, 1e-12 * std::abs(t0) + 1e-15);
        EXPECT_NEAR(u.extras.Mzr_Nm, Mzr0, 1e-12 * std::abs(Mzr0) + 1e-12);
        const Real Mz0 = -t0 * u0.Fy_N + Mzr0;
        EXPECT_NEAR(u.Mz_Nm, Mz0, 1e-9 * std::max(Real(1), std::abs(Mz0))) << kappa << " " << alpha << " " << gamma;
        // AND Mx, My follow the uncombined forces (the combined call at the same slips differs)
        const ForceOutput c = mf::Evaluate(p, UncombinedPoint(4000, kappa, alpha, gamma), comb);
        EXPECT_GT(std::abs(u.Fx_N), std::abs(c.Fx_N));  // Gxa < 1 in combined slip
        EXPECT_TRUE(std::isfinite(u.Mx_Nm) && std::isfinite(u.My_Nm));
      }
    }
  }
}

TEST(MfUncombined, TurnSlipUsesTheFy0WithoutTurnSlipInMz0) {
  // GIVEN uncombined slip with turn slip (set programmatically; no USE_MODE digit combines them)
  auto tyre = LoadTyreFile(std::string(RTIRE_SOURCE_DIR) + "/data/tyres/mf61_car.tir");
  ASSERT_EQ(tyre->status, Status::kOk);
  mf::Options unc;
  unc.combined_slip = false;
  unc.turn_slip = true;
  mf::Options unc_no_turn = unc;
  unc_no_turn.turn_slip = false;
  SlipInput in = UncombinedPoint(4000, 0.05, 0.08, 0.03);
  in.phit_1pm = 0.3;
  // WHEN evaluated, and again at gamma = 0 without turn slip
  const ForceOutput u = mf::Evaluate(tyre->model.mf, in, unc);
  const ForceOutput ref = mf::Evaluate(tyre->model.mf, UncombinedPoint(4000, 0.05, 0.08, 0), unc_no_turn);
  // THEN Mz = -t0 Fy0(gamma = 0, no turn slip) + Mzr0, finite
  const Real Mz0 = -u.extras.trail_m * ref.Fy_N + u.extras.Mzr_Nm;
  EXPECT_NEAR(u.Mz_Nm, Mz0, 1e-9 * std::max(Real(1), std::abs(Mz0)));
  EXPECT_TRUE(std::isfinite(u.Mz_Nm));
  EXPECT_FALSE(u.health.Has(Health::kUnstable));
}

}  // namespace
}  // namespace rtire::test
