// Throughput of one runtime step with the Harty car tyre (hot start, then one call per
// iteration). Per-call tails are not measured here. Run: taskset -c 0 ./bench_runtime
#include <cmath>
#include <string>

#include <benchmark/benchmark.h>

#include "rtire/corner.h"
#include "rtire/law_load.h"
#include "rtire/model.h"
#include "rtire/tire.h"
#include "rtire/tir.h"

namespace {

// The project's car tyre, as text (same values as data/tyres/harty_car.tir).
constexpr const char* kCarTir = R"([UNITS]
LENGTH = 'mm'
FORCE = 'newton'
ANGLE = 'radians'
MASS = 'kg'
TIME = 'sec'
[MODEL]
PROPERTY_FILE_FORMAT = 'USER'
FUNCTION_NAME = 'HTire501_2013::TYR501'
[DIMENSION]
UNLOADED_RADIUS = 313.0
WIDTH = 205.0
[PARAMETER]
VERTICAL_STIFFNESS = 210.0
VERTICAL_DAMPING = 0.5
ROLLING_RESISTANCE = 0.004
CMX = 3.0
CGAMMA = 0.6
UMIN = 0.85
UMAX = 1.05
RELAXATION_LENGTH = 400.0
ALPHA_CRITICAL = 7.0
CURVATURE_FACTOR_ANGLE = 2.2
SCALE_FACTOR_LATERAL = 1.0
RATED_LOAD = 4000.0
SCALE_FACTOR_DIM = 5.0E-5
SLIP_RATIO_CRITICAL = 12.0
CURVATURE_FACTOR_RATIO = 4.0
PNEUM_TRAILING_SCALING = 1.0
PNEUMATIC_LEAD_CAMBER = 10.0
LIMIT_CAMBER_ONSET_FRIC = 0.5
)";

rtire::Model CarModel() {
  static rtire::tir::Document doc;  // large: static, outside the timed loop
  rtire::Model m;
  rtire::LoadError err;
  if (doc.Parse(kCarTir).status != rtire::Status::kOk || rtire::LoadModel(doc, m, err) != rtire::Status::kOk)
    std::abort();
  return m;
}

rtire::WheelInput Rolling(int i) {
  rtire::WheelInput w;
  const double t = i * 1e-3;
  const double alpha = 0.08 * std::sin(6.28 * t);
  w.carrier.centre_pos_E_m = rtire::Vec3(20 * t, 0, 0.294);
  w.carrier.centre_vel_E_mps = rtire::Vec3(20 * std::cos(alpha), 20 * std::sin(alpha), 0);
  w.omega_radps = 20 * (1 + 0.05 * std::sin(3.0 * t)) / 0.294;
  return w;
}

void BM_TireStep(benchmark::State& st) {
  rtire::Tire tire;
  if (tire.Configure(CarModel(), rtire::TireConfig{}, rtire::Dt{}) != rtire::Status::kOk) std::abort();
  rtire::WheelInput in[1000];
  for (int i = 0; i < 1000; ++i) in[i] = Rolling(i);
  rtire::StepOutput out;
  for (int i = 0; i < 5000; ++i)  // hot start
    if (tire.Step(in[i % 1000], out) != rtire::StepStatus::kAccepted) std::abort();
  int i = 0;
  for (auto _ : st) {
    const rtire::StepStatus status = tire.Step(in[i], out);
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(out.contact.Fy_N);
    i = (i + 1) % 1000;
  }
}
BENCHMARK(BM_TireStep);

void BM_TireStepSlip(benchmark::State& st) {
  rtire::Tire tire;
  if (tire.Configure(CarModel(), rtire::TireConfig{}, rtire::Dt{}) != rtire::Status::kOk) std::abort();
  rtire::SlipLevelInput in;
  in.Fz_N = 4000;
  in.vx_mps = 20;
  in.omega_radps = 70;
  rtire::StepOutput out;
  int i = 0;
  for (auto _ : st) {
    in.alpha_rad = 0.05 * std::sin(0.001 * i);
    in.kappa = 0.03;
    const rtire::StepStatus status = tire.StepSlip(in, out);
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(out.contact.Fy_N);
    ++i;
  }
}
BENCHMARK(BM_TireStepSlip);

void BM_CornerStep(benchmark::State& st) {
  rtire::Corner c;
  if (c.Configure(CarModel(), rtire::TireConfig{}, rtire::CornerParams{}, rtire::Dt{}) != rtire::Status::kOk)
    std::abort();
  c.Reset(68);
  rtire::CornerInput in;
  in.wheel = Rolling(0);
  in.drive_torque_Nm = 100;
  for (auto _ : st) {
    const rtire::StepStatus status = c.Step(in);
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(c.output().omega_radps);
  }
}
BENCHMARK(BM_CornerStep);

}  // namespace
