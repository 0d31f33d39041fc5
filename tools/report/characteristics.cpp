#include "report/characteristics.h"

#include <algorithm>
#include <cmath>

#include "report/peak.h"
#include "rtire/tir.h"

namespace rtire::report {
namespace {

// Central-difference steps: powers of two, so that a law linear in the slip (the linear law)
// gives its coefficient exactly; small enough that the MF's curvature error is below 1e-8.
constexpr double kSlipStep = 1.0 / 65536.0;       // kappa (-), alpha and gamma (rad)
constexpr double kLoadStepRel = 1.0 / 256.0;      // F_z step of KCSFV, relative to the load
constexpr double kDeflectionStepRel = 1.0 / 256.0;  // rho step of the vertical stiffness, relative
constexpr int kPeakSamples = 401;                 // dense sweep of each peak search

double CentralDifference(const std::function<double(double)>& f, double h) {
  return (f(h) - f(-h)) / (2 * h);
}

ModelExtras ZeroSlipExtras(const Model& m, const Conditions& c, double Fz_N) {
  return SteadyState(m, c, Fz_N, 0, 0, 0).extras;
}

// -dF_y/dgamma at zero slip, N/rad (no law reports it).
Value CamberStiffness(const Model& m, const Conditions& c, double Fz_N) {
  const auto fy = [&](double g) { return SteadyState(m, c, Fz_N, 0, 0, g).Fy_N; };
  return {-CentralDifference(fy, kSlipStep), Source::kDifference};
}

// dF_x/dkappa at zero slip, N.
Value SlipStiffness(const Model& m, const Conditions& c, double Fz_N) {
  const ModelExtras x = ZeroSlipExtras(m, c, Fz_N);
  if (x.Kxk_N > 0) return {x.Kxk_N, Source::kLaw};
  const auto fx = [&](double k) { return SteadyState(m, c, Fz_N, k, 0, 0).Fx_N; };
  return {CentralDifference(fx, kSlipStep), Source::kDifference};
}

// dM_z/dalpha at zero slip, N m/rad (no law reports it).
Value AligningStiffness(const Model& m, const Conditions& c, double Fz_N) {
  const auto mz = [&](double a) { return SteadyState(m, c, Fz_N, 0, a, 0).Mz_Nm; };
  return {CentralDifference(mz, kSlipStep), Source::kDifference};
}

// -(F_nom/CS) dCS/dF_z: seed 002 eq. 9's KCSFV as the local slope at this load (for the law
// CS = CS_1 exp(-KCSFV (F_z/F_nom - 1)) it is KCSFV at every load).
Value LoadSensitivity(const Model& m, const Conditions& c, double Fz_N, double Fz_nom_N) {
  const double h = Fz_N * kLoadStepRel;
  const double cs_hi = CorneringStiffness(m, c, Fz_N + h).v / (Fz_N + h);
  const double cs_lo = CorneringStiffness(m, c, Fz_N - h).v / (Fz_N - h);
  const double cs = CorneringStiffness(m, c, Fz_N).v / Fz_N;
  if (!(std::abs(cs) > 0)) return {0, Source::kDifference};
  return {-(Fz_nom_N / cs) * (cs_hi - cs_lo) / (2 * h), Source::kDifference};
}

Source PeakSource(const PeakResult& p) { return p.interior ? Source::kSearch : Source::kSweepEnd; }

// Peak M_z at alpha in [0, alpha_max], N m, and its angle in deg.
FrictionPeak PeakMz(const Model& m, const Conditions& c, double Fz_N) {
  const auto mz = [&](double a) { return SteadyState(m, c, Fz_N, 0, a, 0).Mz_Nm; };
  const PeakResult p = FindPeak(mz, 0, c.alpha_max_rad, kPeakSamples);
  return {{p.f, PeakSource(p)}, {p.x / kRadPerDeg, PeakSource(p)}};
}

// Vertical stiffness: the law's C_z extra, else dF_z/drho of the vertical law at the load.
Value VerticalStiffness(const Model& m, const Conditions& c, const ModelExtras& x, double Fz_N) {
  if (x.Cz_Npm > 0) return {x.Cz_Npm, Source::kLaw};
  SlipInput in;
  in.Fz_N = Fz_N;
  in.vx_mps = c.vx_mps;
  const double rho = DeflectionAtLoad(m, c, Fz_N), h = std::max(rho, 1e-3) * kDeflectionStepRel;
  const double dF = VerticalForce(m, rho + h, 0, in) - VerticalForce(m, std::max(rho - h, 0.0), 0, in);
  return {dF / (rho + h - std::max(rho - h, 0.0)), Source::kDifference};
}

}  // namespace

const char* SourceText(Source s) noexcept {
  switch (s) {
    case Source::kLaw: return "law";
    case Source::kDifference: return "central difference";
    case Source::kSearch: return "sweep + golden section";
    case Source::kSweepEnd: return "no peak: value at sweep end";
    case Source::kDerived: return "derived";
    case Source::kWrench: return "wrench";
    case Source::kVertical: return "vertical law";
  }
  return "";
}

const std::vector<Field>& Fields() {
  using L = LoadCharacteristics;
  static const std::vector<Field> kFields = {
      {"Calpha_Nprad", "cornering stiffness C_α", "N/rad", "%.0f", &L::Calpha_Nprad},
      {"Calpha_Npdeg", "cornering stiffness C_α", "N/deg", "%.1f", &L::Calpha_Npdeg},
      {"CS_pdeg", "cornering stiffness coefficient CS = C_α/F_z", "1/deg", "%.4f", &L::CS_pdeg},
      {"KCSFV", "load sensitivity of CS, KCSFV", "-", "%.3f", &L::KCSFV},
      {"Ckappa_N", "longitudinal slip stiffness C_κ", "N", "%.0f", &L::Ckappa_N},
      {"Cgamma_Nprad", "camber stiffness C_γ", "N/rad", "%.0f", &L::Cgamma_Nprad},
      {"CC_pdeg", "camber stiffness coefficient CC = C_γ/F_z", "1/deg", "%.5f", &L::CC_pdeg},
      {"mu_x_peak", "peak μ_x (driving)", "-", "%.3f", &L::mu_x_peak},
      {"kappa_at_mu_x", "κ at peak μ_x", "-", "%.4f", &L::kappa_at_mu_x},
      {"mu_y_peak", "peak μ_y", "-", "%.3f", &L::mu_y_peak},
      {"alpha_at_mu_y_deg", "α at peak μ_y", "deg", "%.2f", &L::alpha_at_mu_y_deg},
      {"CMalpha_Nmprad", "aligning stiffness C_Mα", "N m/rad", "%.1f", &L::CMalpha_Nmprad},
      {"trail0_m", "pneumatic trail at zero slip C_Mα/C_α", "m", "%.4f", &L::trail0_m},
      {"Mz_peak_Nm", "peak M_z", "N m", "%.1f", &L::Mz_peak_Nm},
      {"alpha_at_Mz_peak_deg", "α at peak M_z", "deg", "%.2f", &L::alpha_at_Mz_peak_deg},
      {"sigma_x_m", "longitudinal relaxation length σ_x", "m", "%.4f", &L::sigma_x_m},
      {"sigma_y_m", "lateral relaxation length σ_y", "m", "%.4f", &L::sigma_y_m},
      {"Re_m", "effective rolling radius R_e", "m", "%.4f", &L::Re_m},
      {"Rl_m", "loaded radius R_l", "m", "%.4f", &L::Rl_m},
      {"contact_length_m", "contact length 2a", "m", "%.4f", &L::contact_length_m},
      {"deflection_m", "vertical deflection ρ", "m", "%.5f", &L::deflection_m},
      {"Kz_Npm", "vertical stiffness", "N/m", "%.0f", &L::Kz_Npm},
      {"rr_lever_m", "rolling-resistance lever -M_y/F_z", "m", "%.5f", &L::rr_lever_m},
      {"f_rr", "rolling-resistance coefficient -M_y/(F_z R_l)", "-", "%.5f", &L::f_rr},
  };
  return kFields;
}

NominalLoad NominalLoadOf(const Model& m, const tir::Document* doc) {
  const ModelGeometry g = Geometry(m);
  if (g.Fz_rated_N > 0) return {g.Fz_rated_N, g.Fz_rated_key};
  if (doc != nullptr) {
    const tir::Entry* e = doc->Find("VERTICAL", "FNOMIN");
    if (e != nullptr && e->kind == tir::ValueKind::kNumber && e->number > 0)
      return {e->number * doc->units().force, "the file's FNOMIN (not a parameter of the law)"};
  }
  return {4000, "assumed: the law has no nominal load (choose with --loads)"};
}

double DefaultSpeed(const Model& m) noexcept {
  return m.kind == KindOf<mf::Params>() ? m.mf.LONGVL : 20.0;
}

ForceOutput SteadyState(const Model& m, const Conditions& c, double Fz_N, double kappa,
                        double alpha_rad, double gamma_rad) {
  SlipInput in;
  in.Fz_N = Fz_N;
  in.kappa = kappa;  // the ISO slip
  in.alpha_rad = alpha_rad;
  in.gamma_rad = gamma_rad;
  in.vx_mps = c.vx_mps;
  return Evaluate(m, MakeSteadyState(in));
}

Value CorneringStiffness(const Model& m, const Conditions& c, double Fz_N) {
  const ModelExtras x = ZeroSlipExtras(m, c, Fz_N);
  if (x.Kya_Nprad < 0) return {-x.Kya_Nprad, Source::kLaw};
  const auto fy = [&](double a) { return SteadyState(m, c, Fz_N, 0, a, 0).Fy_N; };
  return {-CentralDifference(fy, kSlipStep), Source::kDifference};
}

FrictionPeak PeakMuX(const Model& m, const Conditions& c, double Fz_N) {
  const auto mu = [&](double k) { return SteadyState(m, c, Fz_N, k, 0, 0).Fx_N / Fz_N; };
  const PeakResult p = FindPeak(mu, 0, c.kappa_max, kPeakSamples);
  return {{p.f, PeakSource(p)}, {p.x, PeakSource(p)}};
}

FrictionPeak PeakMuY(const Model& m, const Conditions& c, double Fz_N) {
  const auto mu = [&](double a) { return -SteadyState(m, c, Fz_N, 0, a, 0).Fy_N / Fz_N; };
  const PeakResult p = FindPeak(mu, 0, c.alpha_max_rad, kPeakSamples);
  return {{p.f, PeakSource(p)}, {p.x, PeakSource(p)}};
}

double DeflectionAtLoad(const Model& m, const Conditions& c, double Fz_N) {
  SlipInput in;
  in.Fz_N = Fz_N;
  in.vx_mps = c.vx_mps;
  double lo = 0, hi = Geometry(m).R0_m;
  for (int i = 0; i < 200 && VerticalForce(m, hi, 0, in) < Fz_N; ++i) hi *= 2;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (VerticalForce(m, mid, 0, in) < Fz_N ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

LoadCharacteristics Characterise(const Model& m, const Conditions& c, double Fz_N, double Fz_nom_N) {
  LoadCharacteristics r;
  r.Fz_N = Fz_N;
  const ForceOutput f0 = SteadyState(m, c, Fz_N, 0, 0, 0);
  const ModelExtras& x = f0.extras;
  r.Calpha_Nprad = CorneringStiffness(m, c, Fz_N);
  r.Calpha_Npdeg = {r.Calpha_Nprad.v * kRadPerDeg, Source::kDerived};
  r.CS_pdeg = {r.Calpha_Npdeg.v / Fz_N, Source::kDerived};
  r.KCSFV = LoadSensitivity(m, c, Fz_N, Fz_nom_N);
  r.Ckappa_N = SlipStiffness(m, c, Fz_N);
  r.Cgamma_Nprad = CamberStiffness(m, c, Fz_N);
  r.CC_pdeg = {r.Cgamma_Nprad.v * kRadPerDeg / Fz_N, Source::kDerived};
  const FrictionPeak px = PeakMuX(m, c, Fz_N), py = PeakMuY(m, c, Fz_N), pz = PeakMz(m, c, Fz_N);
  r.mu_x_peak = px.mu;
  r.kappa_at_mu_x = px.slip;
  r.mu_y_peak = py.mu;
  r.alpha_at_mu_y_deg = {py.slip.v / kRadPerDeg, py.slip.source};
  r.CMalpha_Nmprad = AligningStiffness(m, c, Fz_N);
  const double Ca = r.Calpha_Nprad.v;
  r.trail0_m = {std::abs(Ca) > 0 ? r.CMalpha_Nmprad.v / Ca : 0.0, Source::kDerived};
  r.Mz_peak_Nm = pz.mu;
  r.alpha_at_Mz_peak_deg = pz.slip;
  r.sigma_x_m = {x.sigma_x_m, Source::kLaw};
  r.sigma_y_m = {x.sigma_y_m, Source::kLaw};
  r.Re_m = {x.Re_m, Source::kLaw};
  r.Rl_m = {x.Rl_m, Source::kLaw};
  r.contact_length_m = {x.contact_length_m, Source::kLaw};
  r.deflection_m = {DeflectionAtLoad(m, c, Fz_N), Source::kVertical};
  r.Kz_Npm = VerticalStiffness(m, c, x, Fz_N);
  r.rr_lever_m = {-f0.My_Nm / Fz_N, Source::kWrench};
  r.f_rr = {x.Rl_m > 0 ? -f0.My_Nm / (Fz_N * x.Rl_m) : 0.0, Source::kWrench};
  return r;
}

}  // namespace rtire::report
