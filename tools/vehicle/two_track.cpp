#include "vehicle/two_track.h"

#include <cmath>

#include "rtire/rmath.h"
#include "rtire/roads/contact.h"
#include "vehicle/tyre_step.h"

namespace rtire::vehicle {
namespace {

double Load(const Model& m, double pen_m) {
  SlipInput in{};
  return static_cast<double>(VerticalForce(m, pen_m, 0, in));
}

// The height at (x, y) of the plane through the sample's point with its normal, m.
double PlaneHeight(const RoadSample& s, double x_m, double y_m) {
  const Vec3& n = s.normal_E;
  return static_cast<double>(s.point_E_m.z()) +
         (static_cast<double>(n.x()) * (static_cast<double>(s.point_E_m.x()) - x_m) +
          static_cast<double>(n.y()) * (static_cast<double>(s.point_E_m.y()) - y_m)) /
             static_cast<double>(n.z());
}

}  // namespace

Status TwoTrack::Configure(const VehicleParams& p, const CornerTyres& tyres, const TwoTrackConfig& c,
                           Dt dt) noexcept {
  if (!(p.mass_kg > 0) || !(p.wheelbase_m > p.cg_to_front_m) || !(p.cg_to_front_m > 0) || !std::isfinite(c.speed_mps) ||
      !(std::fabs(c.grade_rad) < 1))
    return Status::kInvalidArgument;
  p_ = p;
  c_ = c;
  dt_s_ = static_cast<double>(dt.ns) * 1e-9;
  const double a = p.cg_to_front_m, b = p.cg_to_rear_m();
  const double xs[kWheels] = {a, a, -b, -b};
  const double ys[kWheels] = {0.5 * p.track_front_m, -0.5 * p.track_front_m, 0.5 * p.track_rear_m, -0.5 * p.track_rear_m};
  TireConfig tc;
  tc.transient = c.transient;
  tc.road = FlatRoad();
  tc.contact = c.contact;
  tc.ring = c.ring;
  tc.diagnostics = kDiagSlips;  // the wheel samples record the slips
  CornerParams cp;
  cp.spin_inertia_kgm2 = p.wheel_inertia_kgm2;
  cp.gravity_mps2 = c.gravity_mps2;
  for (int i = 0; i < kWheels; ++i) {
    pos_x_m_[i] = xs[i];
    pos_y_m_[i] = ys[i];
    model_[i] = tyres.wheel[i];
    (void)MountOnSide(model_[i], WheelSide(i));  // already mounted by MountCorners; idempotent
    if (const Status st = corner_[i].Configure(model_[i], tc, cp, dt); st != Status::kOk) return st;
  }
  Reset();
  return Status::kOk;
}

void TwoTrack::TargetLoads(double (&Fz_N)[kWheels]) const noexcept {
  const double L = p_.wheelbase_m, a = p_.cg_to_front_m, b = p_.cg_to_rear_m(), h = p_.cg_height_m;
  const double weight_N = p_.mass_kg * c_.gravity_mps2 * rmath::Cos(c_.grade_rad);
  const double q = c_.aero ? 0.5 * p_.air_density_kgpm3 * p_.aero_area_m2 * s_.vx_mps * s_.vx_mps : 0.0;
  const double long_N = h * s_.Fx_tyres_N / L;  // to the rear when the tyres push forward
  const double axle_N[2] = {weight_N * b / L + q * p_.cl_front - long_N, weight_N * a / L + q * p_.cl_rear + long_N};
  const double share[2] = {p_.roll_share_front, 1 - p_.roll_share_front};
  const double track[2] = {p_.track_front_m, p_.track_rear_m};
  for (int k = 0; k < 2; ++k) {
    const double lat_N = share[k] * h * s_.Fy_tyres_N / track[k];  // to the right when the tyres push left
    Fz_N[2 * k] = std::fmax(0.5 * axle_N[k] - lat_N, 0.0);
    Fz_N[2 * k + 1] = std::fmax(0.5 * axle_N[k] + lat_N, 0.0);
  }
}

double TwoTrack::PenetrationFor(int wheel, double Fz_N) const noexcept {
  if (!(Fz_N > 0)) return 0;
  const Model& m = model_[wheel];
  const double Kz = static_cast<double>(Geometry(m).Kz_Npm);
  double pen = Fz_N / Kz;
  for (int it = 0; it < 4; ++it) {  // fixed count: Newton on the monotone vertical law
    const double h = 1e-7;
    const double f = Load(m, pen) - Fz_N;
    const double df = (Load(m, pen + h) - Load(m, pen - h)) / (2 * h);
    if (df > 0) pen = std::fmax(pen - f / df, 0.0);
  }
  return pen;
}

void TwoTrack::Reset() noexcept {
  s_ = TwoTrackState{};
  s_.vx_mps = c_.speed_mps;
  double Fz[kWheels];
  TargetLoads(Fz);
  for (int i = 0; i < kWheels; ++i) {
    const Model& m = model_[i];
    const double R0 = static_cast<double>(Geometry(m).R0_m);
    const RuntimeProperties rp = ZeroSlipProperties(m, Fz[i], 0, c_.speed_mps, c_.speed_mps / R0, 0, 1);
    Re_m_[i] = rp.Re_m > 0 ? rp.Re_m : R0;
    corner_[i].Reset(c_.speed_mps / Re_m_[i]);
    s_.corner[i] = corner_[i].state();
  }
  out_ = VehicleOutput{};
}

Status TwoTrack::AttachRoad(const roads::Road& road, TwoTrackRoad& storage) noexcept {
  for (int i = 0; i < kWheels; ++i) {
    if (const Status st = corner_[i].tire().AttachRoad(road, storage.wheel[i]); st != Status::kOk) return st;
    road_sample_[i] = RoadSample{};
    road_z_m_[i] = 0;
  }
  road_ = &storage;
  road_misses_ = 0;
  return Status::kOk;
}

void TwoTrack::Place(double x_m, double y_m, double yaw_rad) noexcept {
  s_.x_m = x_m;
  s_.y_m = y_m;
  s_.yaw_rad = yaw_rad;
}

void TwoTrack::Restore(const TwoTrackState& s) noexcept {
  s_ = s;
  for (int i = 0; i < kWheels; ++i) corner_[i].Restore(s.corner[i]);
}

const VehicleOutput& TwoTrack::Step(const TwoTrackInput& in) noexcept {
  const double delta = std::isfinite(in.steer_rad) ? in.steer_rad : 0.0;
  const double T_drive = std::isfinite(in.drive_torque_Nm) ? in.drive_torque_Nm : 0.0;
  const double Tb[2] = {std::isfinite(in.brake_front_Nm) ? std::fmax(in.brake_front_Nm, 0.0) : 0.0,
                        std::isfinite(in.brake_rear_Nm) ? std::fmax(in.brake_rear_Nm, 0.0) : 0.0};
  const double m = p_.mass_kg, vx = s_.vx_mps, vy = s_.vy_mps, r = s_.yaw_rate_radps;

  // Steer per front wheel.
  double steer[kWheels] = {delta, delta, 0, 0};
  if (c_.ackermann && delta != 0) {
    const double L = p_.wheelbase_m, t = rmath::Tan(delta), half = 0.5 * p_.track_front_m;
    steer[kFL] = rmath::Atan(L * t / (L - half * t));
    steer[kFR] = rmath::Atan(L * t / (L + half * t));
  }
  const bool driven[kWheels] = {p_.driven != Driven::kRear, p_.driven != Driven::kRear, p_.driven != Driven::kFront,
                                p_.driven != Driven::kFront};
  const int n_driven = p_.driven == Driven::kAll ? 4 : 2;

  double Fz_target[kWheels];
  TargetLoads(Fz_target);
  double sin_psi, cos_psi;
  rmath::SinCos(s_.yaw_rad, sin_psi, cos_psi);

  double Fx_body = 0, Fy_body = 0, Mz = 0;
  out_.health = Health{};
  for (int i = 0; i < kWheels; ++i) {
    const double xi = pos_x_m_[i], yi = pos_y_m_[i];
    double sd, cd;
    rmath::SinCos(s_.yaw_rad + steer[i], sd, cd);
    // Wheel-centre velocity: body velocity plus r x position, in the earth frame.
    const double vbx = vx - r * yi, vby = vy + r * xi;
    CornerInput ci;
    CarrierMotion& cm = ci.wheel.carrier;
    const double pen = PenetrationFor(i, Fz_target[i]);
    const double cx = s_.x_m + cos_psi * xi - sin_psi * yi, cy = s_.y_m + sin_psi * xi + cos_psi * yi;
    cm.R_EC << cd, -sd, 0, sd, cd, 0, 0, 0, 1;
    double ground_m = 0;
    if (road_ != nullptr) {
      // The tyre's own contact plane under the centre; the centre at its load's height above it.
      RoadContact& rc = road_->wheel[i];
      RoadSample sample;
      const Vec3 at(cx, cy, 0);
      if (roads::SampleContact(rc.own, *rc.road, at, cm.R_EC.col(1), rc.hint, rc.scratch, sample) == Status::kOk &&
          sample.normal_E.z() > 0) {
        road_sample_[i] = sample;
      } else {
        ++road_misses_;  // the previous sample kept
      }
      ground_m = PlaneHeight(road_sample_[i], cx, cy);
      road_z_m_[i] = ground_m;
      ci.wheel.road_given = true;
      ci.wheel.road = road_sample_[i];
    }
    cm.centre_pos_E_m = Vec3(cx, cy, ground_m + static_cast<double>(Geometry(model_[i]).R0_m) - pen);
    cm.centre_vel_E_mps = Vec3(cos_psi * vbx - sin_psi * vby, sin_psi * vbx + cos_psi * vby, 0);
    cm.carrier_angvel_E_radps = Vec3(0, 0, r);
    ci.drive_torque_Nm = driven[i] ? T_drive / n_driven : 0.0;
    ci.brake_torque_Nm = Tb[i < 2 ? 0 : 1];
    const CornerOutput& o = StepCorner(corner_[i], ci);
    // Force at the wheel centre back into the body frame.
    const double FxE = o.tire.centre.F_E_N.x(), FyE = o.tire.centre.F_E_N.y();
    const double fx = cos_psi * FxE + sin_psi * FyE, fy = -sin_psi * FxE + cos_psi * FyE;
    Fx_body += fx;
    Fy_body += fy;
    Mz += xi * fy - yi * fx + o.tire.centre.M_E_Nm.z();
    const StepDiagnostics& d = corner_[i].tire().diagnostics();
    out_.wheel[i] = WheelSample{o.tire.contact.Fz_N, o.tire.contact.Fx_N, o.tire.contact.Fy_N, d.kappa,
                                d.alpha_rad, o.omega_radps};
    out_.health.Merge(o.health);
  }

  const double q = c_.aero ? 0.5 * p_.air_density_kgpm3 * p_.aero_area_m2 * vx * vx : 0.0;
  const double drag_N = q * p_.cd * (vx > 0 ? 1.0 : vx < 0 ? -1.0 : 0.0);
  const double grav_N = m * c_.gravity_mps2 * rmath::Sin(c_.grade_rad);
  // Gravity along the slope (rising along earth +x) in the body frame.
  const double gx = -grav_N * cos_psi, gy = grav_N * sin_psi;
  const double ax = (Fx_body - drag_N + gx) / m, ay = (Fy_body + gy) / m;
  s_.vx_mps = vx + dt_s_ * (ax + vy * r);
  s_.vy_mps = vy + dt_s_ * (ay - vx * r);
  s_.yaw_rate_radps = r + dt_s_ * Mz / p_.izz_kgm2;
  s_.yaw_rad += dt_s_ * s_.yaw_rate_radps;
  rmath::SinCos(s_.yaw_rad, sin_psi, cos_psi);
  s_.x_m += dt_s_ * (s_.vx_mps * cos_psi - s_.vy_mps * sin_psi);
  s_.y_m += dt_s_ * (s_.vx_mps * sin_psi + s_.vy_mps * cos_psi);
  s_.Fx_tyres_N = Fx_body;
  s_.Fy_tyres_N = Fy_body;
  ++s_.tick;
  for (int i = 0; i < kWheels; ++i) s_.corner[i] = corner_[i].state();
  out_.ax_mps2 = ax;
  out_.ay_mps2 = ay;
  out_.steer_rad = delta;
  return out_;
}

}  // namespace rtire::vehicle
