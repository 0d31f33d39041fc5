// Per-call cost of each simple/physical force law (Google Benchmark), after a hot start, on a
// slip sweep that visits every regime (adhesion, partial and full sliding, camber, turn slip).
// Add to bench/CMakeLists.txt:
//   add_executable(bench_laws bench_laws.cpp)
//   target_link_libraries(bench_laws PRIVATE rtire::core benchmark::benchmark_main)
// Run pinned: taskset -c 0 ./bench_laws
#include <array>
#include <cmath>
#include <cstddef>

#include <benchmark/benchmark.h>

#include "rtire/models.h"

namespace {

using rtire::Real;

// Built here (no files): the values of data/tyres/*_car.tir.
rtire::Model Linear() {
  rtire::Model m;
  m.kind = rtire::ModelKind::kLinear;
  m.linear = rtire::linear::Params{};
  auto& p = m.linear;
  p.R0_m = Real(0.3135); p.width_m = Real(0.205); p.Kz_Npm = Real(2e5); p.Cz_Nspm = Real(500);
  p.Fz_nom_N = Real(4000); p.Ckappa_N = Real(8e4); p.Calpha_Nprad = Real(4.8e4);
  p.Cgamma_Nprad = Real(4000); p.CMalpha_Nmprad = Real(1440); p.crr_m = Real(0.003);
  p.load_law = rtire::linear::LoadLaw::kLoadProportional;
  return m;
}

rtire::Model Hsri() {
  rtire::Model m;
  m.kind = rtire::ModelKind::kHsri;
  m.hsri = rtire::hsri::Params{};
  auto& p = m.hsri;
  p.R0_m = Real(0.3135); p.width_m = Real(0.205); p.c1_Npm = Real(2e5); p.Cz_Nspm = Real(500);
  p.mu = Real(1); p.Ckappa_N = Real(8e4); p.calpha1_prad = Real(15); p.calpha2_prad = Real(3);
  p.FzN_N = Real(4000); p.Cgamma_Nprad = Real(4000); p.Fz0_N = Real(4000);
  p.cy_Npm = Real(1e5); p.C_kor = Real(1); p.crr_m = Real(0.003);
  return m;
}

rtire::Model Fiala() {
  rtire::Model m;
  m.kind = rtire::ModelKind::kFiala;
  m.fiala = rtire::fiala::Params{};
  auto& p = m.fiala;
  p.R0_m = Real(0.3135); p.width_m = Real(0.205); p.Kz_Npm = Real(2e5); p.Cz_Nspm = Real(500);
  p.crr_m = Real(0.003); p.Cslip_N = Real(8e4); p.Calpha_Nprad = Real(4.8e4);
  p.mu_min = Real(0.9); p.mu_max = Real(1);
  return m;
}

rtire::Model Foundation() {
  rtire::Model m;
  m.kind = rtire::ModelKind::kFoundation;
  m.foundation = rtire::foundation::Params{};
  auto& p = m.foundation;
  p.R0_m = Real(0.3135); p.width_m = Real(0.205); p.Kz_Npm = Real(2e5); p.Cz_Nspm = Real(500);
  p.cx_Npm2 = Real(3.3e6); p.cy_Npm2 = Real(2e6); p.mu = Real(1); p.CC_prad = Real(0.25);
  p.crr_m = Real(0.003);
  return m;
}

rtire::Model Brush(rtire::brush::Solver solver, int elements, int rows) {
  rtire::Model m;
  m.kind = rtire::ModelKind::kBrush;
  m.brush = rtire::brush::Params{};
  auto& p = m.brush;
  p.R0_m = Real(0.3135); p.width_m = Real(0.205); p.Kz_Npm = Real(2e5); p.Cz_Nspm = Real(500);
  p.cpx_Npm2 = Real(2e6); p.cpy_Npm2 = Real(2e6); p.mu = Real(1); p.b_m = Real(0.08);
  p.eps_gamma = Real(0.5); p.crr_m = Real(0.003);
  p.solver = solver;
  p.elements = elements;
  p.rows = rows;
  return m;
}

// 64 operating points over every regime, prepared once.
std::array<rtire::SlipInput, 64> Inputs(bool spin) {
  std::array<rtire::SlipInput, 64> in{};
  for (std::size_t i = 0; i < in.size(); ++i) {
    const Real t = static_cast<Real>(i) / Real(63);
    rtire::SlipInput s;
    s.Fz_N = Real(1000) + Real(7000) * t;
    s.kappa = Real(-0.6) + Real(1.2) * std::fmod(t * Real(7), Real(1));
    s.alpha_rad = Real(-0.5) + std::fmod(t * Real(5), Real(1));
    s.gamma_rad = spin ? Real(0.1) * (t - Real(0.5)) : Real(0);
    s.phit_1pm = spin ? Real(2) * (Real(0.5) - t) : Real(0);
    s.vx_mps = Real(20);
    in[i] = rtire::MakeSteadyState(s);
  }
  return in;
}

void Run(benchmark::State& st, const rtire::Model& m, bool spin) {
  const auto in = Inputs(spin);
  std::size_t i = 0;
  for (int w = 0; w < 5000; ++w) benchmark::DoNotOptimize(rtire::Evaluate(m, in[(i++) & 63u]));
  for (auto _ : st) {
    const rtire::ForceOutput o = rtire::Evaluate(m, in[(i++) & 63u]);
    benchmark::DoNotOptimize(o);
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations()));
}

void BM_Linear(benchmark::State& st) { Run(st, Linear(), true); }
void BM_Hsri(benchmark::State& st) { Run(st, Hsri(), true); }
void BM_Fiala(benchmark::State& st) { Run(st, Fiala(), true); }
void BM_Foundation(benchmark::State& st) { Run(st, Foundation(), true); }
void BM_BrushAnalyticCombined(benchmark::State& st) {
  Run(st, Brush(rtire::brush::Solver::kAnalytic, 200, 1), false);
}
void BM_BrushAnalyticSpinSideSlip(benchmark::State& st) {
  rtire::Model m = Brush(rtire::brush::Solver::kAnalytic, 200, 1);
  auto in = Inputs(true);
  for (auto& s : in) s.kappa = s.kappa_t = 0;  // the single-row spin formulas
  std::size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(rtire::Evaluate(m, in[(i++) & 63u]));
    benchmark::ClobberMemory();
  }
}
void BM_BrushNumerical(benchmark::State& st) {
  Run(st, Brush(rtire::brush::Solver::kNumerical, static_cast<int>(st.range(0)),
                static_cast<int>(st.range(1))),
      true);
}

BENCHMARK(BM_Linear);
BENCHMARK(BM_Hsri);
BENCHMARK(BM_Fiala);
BENCHMARK(BM_Foundation);
BENCHMARK(BM_BrushAnalyticCombined);
BENCHMARK(BM_BrushAnalyticSpinSideSlip);
BENCHMARK(BM_BrushNumerical)->Args({50, 1})->Args({100, 2})->Args({200, 1})->Args({400, 4});

}  // namespace
