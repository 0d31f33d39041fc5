// rtire: the tyre runtime (runtime.md). Between a host's wheel motion and a steady-state force
// law: contact kinematics (§3) -> vertical load (§4) -> transient slip with contact-deflection
// states (§5) -> the force law (any `Model`). Fixed step, deterministic, allocation-free.
//
// Lifecycle: Configure(model, config, dt) before the loop (validates; may fail with a Status),
// then Step(...) once per tick in the loop: noexcept, no allocation, no system call, no
// data-dependent loop, never a non-finite output. All mutable state is one trivially copyable
// TireState: snapshot = state(), restore = Restore(s). Time = tick * dt, never a running sum.
//
// Frames and signs: kinematics.h (E world, C carrier, W contact). Outputs at the contact point
// are in W (ISO-W: F_x forward, F_y left, F_z >= 0 load); the wrench at the wheel centre is in E.
// User documentation: docs/runtime.md.
#pragma once

#include <cstdint>
#include <type_traits>

#include "rtire/kinematics.h"
#include "rtire/law.h"
#include "rtire/model.h"
#include "rtire/ring.h"
#include "rtire/road.h"
#include "rtire/roads/contact.h"
#include "rtire/status.h"
#include "rtire/transient.h"
#include "rtire/types.h"

namespace rtire {

/// Bounds beyond which a wheel-level input is absurd: the sample is rejected (Health::kRejected,
/// StepStatus::kRejectedHeld), the output repeats the last accepted step, the state is untouched.
/// Every bound must be finite and > 0 (Configure checks).
struct WheelInputLimits {
  Real pos_max_m = Real(1e6);          ///< |wheel-centre position| bound, m
  Real vel_max_mps = Real(1e3);        ///< |wheel-centre / road velocity| bound, m/s
  Real angvel_max_radps = Real(1e3);   ///< |carrier angular velocity| bound, rad/s
  Real omega_max_radps = Real(1e4);    ///< |spin rate| bound, rad/s
  /// max ||y_C|^2 - 1| of the spin axis y_C = R_EC.col(1) (-): the one column the step reads
  Real spin_axis_tol = Real(1e-6);
  Real p_max_pa = Real(1e8);           ///< pressure bound, Pa
  Real mu_max = Real(10);              ///< road friction scale bound (-)
};

/// The tyre's contact with an uneven road (TireConfig::contact), used by a step on a road with
/// the tyre's own contact (Tire::AttachRoad, docs/roads.md "The contact in TireConfig").
struct TireContact {
  roads::ContactMethod method = roads::ContactMethod::kPoint;  ///< point or envelope
  /// The envelope's [CONTACT_PATCH] factors (ReadContactPatch reads a property file's; MFeval's
  /// placeholders by default), made into cams with the law's radius, width, rated load and
  /// vertical stiffness (roads::CamsForTyre).
  roads::EllipsFactors factors{};
  /// The nominal load of the contact half-length for a law without a rated load (Fiala, brush,
  /// foundation; ReadContactPatch gives a file's FNOMIN), N; <= 0: 4000 N.
  Real fz_nominal_N = 0;
  bool cams_given = false;  ///< true: `cams` as given (the override), the factors unused
  roads::CamGeometry cams{};  ///< with cams_given: the envelope's cams (lengths m)
};

/// The envelope's cams of a tyre: contact.cams when given, else roads::CamsForTyre from the
/// factors and the law's geometry (R0; the width, 0.2 m if the law has none; the rated load, else
/// contact.fz_nominal_N, else 4000 N; the vertical stiffness). kInvalidArgument (out untouched)
/// for cams outside roads::ValidateCams, kInvalidParameter for a law without R0 or stiffness > 0.
Status ContactCams(const Model& model, const TireContact& contact, roads::CamGeometry& out) noexcept;

/// Configuration fixed at Configure (besides the model and dt).
struct TireConfig {
  ContactShape shape = ContactShape::kDisc;  ///< disc (car) or toroidal (motorcycle) contact
  Real crown_radius_m = 0;      ///< toroidal crown radius, m; <= 0: the model's, else width/2
  bool transient = true;        ///< false: steady state (no deflection lag; kinematic slips only)
  bool continuous_touchdown = true;  ///< limit the damping part of F_z to ±(spring part) (§4)
  Real v_low_mps = 0;           ///< low-speed threshold V_low, m/s; <= 0: the model's VXLOW, else 1
  Real lowspeed_zeta = Real(1);    ///< low-speed damping as a fraction of critical damping of the
                                   ///< deflection spring C_kappa/sigma against the carried mass F_z/g
  Real lowspeed_damping_Nspm = 0;  ///< > 0: fixed low-speed damping k_low, N s/m (overrides zeta)
  Real v_eps_mps = Real(1e-3);  ///< denominator floor of the kinematic slips, m/s (> 0)
  Real gravity_mps2 = Real(9.80665);  ///< g for the carried mass F_z/g of the default damping, m/s^2
  /// The diagnostic groups each step computes beside its StepOutput (a bitwise OR of
  /// Diagnostics bits), into the tyre's diagnostics() or a caller's StepDiagnostics. 0 (default):
  /// none, the step computes what a host integrates and nothing else. Corner asks for
  /// kDiagSpinLinearisation on its tyre.
  std::uint32_t diagnostics = 0;
  RoadPlane road{};             ///< built-in road, used when WheelInput::road_given is false
  /// Absurd bounds of slip-level inputs, each at most the law's (the InputLimits defaults): the
  /// step checks the law's input once, so the laws' bounds are the widest the runtime accepts.
  InputLimits slip_limits{};
  /// Absurd bounds of wheel-level inputs; the spin rate, pressure and friction bounds at most
  /// slip_limits' (and the built-in road's mu_scale at most mu_max).
  WheelInputLimits wheel_limits{};
  /// The contact method on a road (Tire::AttachRoad); the built-in road and a host's sample
  /// (WheelInput::road) are planes and do not use it.
  TireContact contact{};
  /// The rigid-ring belt (ring.h, docs/comfort.md) in place of the contact deflections: as the
  /// model asks (MF USE_MODE tens digit 3), off, or on for any law. Wheel level only (Step);
  /// StepSlip and EvaluateAt keep the relaxation.
  RingMode ring = RingMode::kAsModel;
  /// The ring's parameters for a law whose file has none (every law but the Magic Formula,
  /// whose [STRUCTURAL] and [INERTIA] keys are used).
  RingStructure ring_structure{};
};

/// Level (a): wheel motion. The host gives the carrier pose and motion, the spin rate and either
/// a road sample or nothing (the configured RoadPlane is sampled under the wheel centre).
struct WheelInput {
  CarrierMotion carrier{};   ///< wheel-centre position/velocity, R_EC (only y_C read), angular velocity (E)
  Real omega_radps = 0;      ///< spin rate about +y_C, rad/s (> 0 forward rolling)
  Real p_pa = 0;             ///< inflation pressure, Pa (<= 0: the model's nominal)
  bool road_given = false;   ///< true: use `road`; false: sample TireConfig::road
  RoadSample road{};         ///< host road sample (point, unit normal, surface velocity, friction)
};

/// Level (b): slip level, for vehicle models that already have slips. ISO-W signs as SlipInput.
struct SlipLevelInput {
  bool use_penetration = false;  ///< false: Fz_N is the load; true: load from pen_m/pen_rate_mps
  Real Fz_N = 0;             ///< vertical load, N (>= 0) when !use_penetration
  Real pen_m = 0;            ///< penetration, m (> 0 in contact) when use_penetration
  Real pen_rate_mps = 0;     ///< penetration rate, m/s (> 0 compressing)
  Real kappa = 0;            ///< kinematic longitudinal slip -V_sx/|V_x| (-)
  Real alpha_rad = 0;        ///< kinematic slip angle, rad (tan alpha = V_sy/|V_x|)
  Real gamma_rad = 0;        ///< inclination, rad (> 0 top leaning to -y_W)
  Real phit_1pm = 0;         ///< turn slip, 1/m
  Real vx_mps = 0;           ///< contact-point longitudinal speed, m/s (sign: running direction)
  Real omega_radps = 0;      ///< spin rate, rad/s (> 0 forward)
  Real p_pa = 0;             ///< inflation pressure, Pa (<= 0: nominal)
  Real mu_road = 1;          ///< road friction scale (-)
  /// true: the slip velocities below drive the deflections (needed at standstill, where kappa
  /// and alpha carry no velocity); false: V_sx = -kappa |V_x|, V_sy = tan(alpha) |V_x|.
  bool slip_velocity_given = false;
  Real vsx_mps = 0;          ///< longitudinal slip velocity V_x - R_e omega, m/s
  Real vsy_mps = 0;          ///< lateral slip velocity V_y, m/s
};

/// The wrench at the contact point P, in W (ISO-W), and the load.
struct ContactWrench {
  Real Fx_N = 0;   ///< longitudinal force, N (> 0 forward)
  Real Fy_N = 0;   ///< lateral force, N (> 0 left)
  Real Fz_N = 0;   ///< vertical load, N (>= 0)
  Real Mx_Nm = 0;  ///< overturning moment about x_W, N m
  Real My_Nm = 0;  ///< rolling-resistance moment about y_W, N m (< 0 opposes forward rolling)
  Real Mz_Nm = 0;  ///< aligning moment about z_W, N m
};

/// What a host integrates from one step. On a rejected (non-finite / absurd) input the wrenches
/// repeat the last accepted step, the radii are zero, and the health says why (HeldStepOutput).
struct StepOutput {
  ContactWrench contact{};   ///< forces/moments at P in W, and F_z
  Wrench centre{};           ///< the same wrench at the wheel centre, E (wheel level; zero at slip level)
  Real Re_m = 0;             ///< effective rolling radius used in V_sx, m (the model's)
  Real Rl_m = 0;             ///< loaded radius, m: |P - centre| at wheel level, the law's at slip level
  Health health{};           ///< runtime bits merged with the law's bits
  StepStatus status = StepStatus::kUnconfigured;  ///< what the step returned
};
static_assert(sizeof(StepOutput) <= 128, "the step's result fits two cache lines");

/// The diagnostic groups (TireConfig::diagnostics, bitwise OR). A step writes the fields of the
/// groups asked for and leaves the others as they were.
enum Diagnostics : std::uint32_t {
  kDiagContact = 1u << 0,    ///< P_E_m, R_EW, rho, rho_dot, gamma, V_x, V_y, V_sx, V_sy
  kDiagSlips = 1u << 1,      ///< the law's slips, low-speed weight and damping
  kDiagLawExtras = 1u << 2,  ///< every ModelExtras field (the law computes them: 10-25 % of its call)
  /// dF_x/domega for a host that integrates the spin semi-implicitly (a second law call)
  kDiagSpinLinearisation = 1u << 3,
  kDiagAll = kDiagContact | kDiagSlips | kDiagLawExtras | kDiagSpinLinearisation,
};

/// What a step computes beside its StepOutput, group by group (Diagnostics), for a host or a tool
/// that reads it (the rig, a logger, a spin integrator). On a rejected or out-of-contact step the
/// groups asked for are zero (the contact group keeps the geometry when there is one).
struct StepDiagnostics {
  // kDiagContact (wheel level; at slip level the penetration, gamma, V_x and V_sy given)
  Vec3 P_E_m = Vec3::Zero();       ///< contact point, E, m (wheel level)
  Mat33 R_EW = Mat33::Identity();  ///< contact frame, columns x_W y_W z_W in E (wheel level)
  Real rho_m = 0;            ///< penetration, m (> 0 in contact)
  Real rho_dot_mps = 0;      ///< penetration rate, m/s (> 0 compressing)
  Real gamma_rad = 0;        ///< inclination, rad
  Real vx_mps = 0;           ///< contact-point V_x, m/s
  Real vy_mps = 0;           ///< contact-point V_y, m/s
  Real vsx_mps = 0;          ///< slip velocity V_x - R_e omega, m/s
  Real vsy_mps = 0;          ///< slip velocity V_y, m/s
  // kDiagSlips: the law's slip inputs as it was given them: within its InputLimits, clamped to
  // them when beyond (Health::kInputClamped).
  Real kappa = 0;            ///< kinematic slip given to the law (low-speed faded), ISO -V_sx/|V_x| (-)
  Real alpha_rad = 0;        ///< kinematic slip angle as given to the law (low-speed faded), rad
  Real phit_1pm = 0;         ///< turn slip as given to the law, 1/m
  Real kappa_t = 0;          ///< transient slip u/sigma_x (+ low-speed damping) given to the law, ISO sign (-)
  Real alpha_t_rad = 0;      ///< atan of the law's tan(alpha_t) = v/sigma_y (+ damping) (law.h LawInput), rad
  Real low_speed_weight = 0;  ///< w in [0, 1]: 1 at standstill, 0 above V_low
  Real k_low_Nspm = 0;       ///< low-speed damping coefficient in use, N s/m
  // kDiagLawExtras
  ModelExtras extras{};      ///< the law's extras at this step (model.h)
  // kDiagSpinLinearisation
  /// Linearisation for wheel-spin integrators: dF_x/d(omega) at this step, N s/rad (>= 0): the
  /// larger of the local slope (finite difference of the law along the slips' dependence on
  /// omega) and the secant |F_x|/|kappa| dkappa/domega, so that a linearised implicit spin step
  /// never jumps across the friction peak. Wheel level only (zero at slip level).
  Real dFx_domega_Nsprad = 0;
  /// The rigid ring's linearisation (zero on the relaxation runtime): d(centre moment about +y_C)/
  /// d(omega) of the step, N m s/rad (< 0: the tyre resists a faster spin), the ring step's exact
  /// derivative with the law's wrench held (docs/comfort.md "Corner on the ring"). Corner
  /// integrates the spin implicitly with it.
  Real dTy_domega_Nmsprad = 0;
};

/// Forces held from the last accepted step (returned on a rejected sample).
struct HeldWrench {
  Real Fx_N = 0, Fy_N = 0, Fz_N = 0;     ///< contact forces, W, N
  Real Mx_Nm = 0, My_Nm = 0, Mz_Nm = 0;  ///< contact moments, W, N m
  Real F_E_N[3] = {0, 0, 0};             ///< wheel-centre force, E, N
  Real M_E_Nm[3] = {0, 0, 0};            ///< wheel-centre moment, E, N m
};

/// All mutable runtime state. Trivially copyable: snapshot = copy, restore = copy.
struct TireState {
  std::int64_t tick = 0;         ///< accepted steps since Reset (time = tick * dt)
  Deflection defl{};             ///< contact deflections u, v, m
  HeldWrench held{};             ///< last accepted output's wrench
  std::uint32_t in_contact = 0;  ///< 1 if the last accepted step had load
  std::uint32_t reserved = 0;    ///< padding made explicit (always 0)
  RingState ring{};              ///< the rigid ring's states (all 0 when the ring is off)
};
static_assert(std::is_trivially_copyable_v<TireState>, "snapshot/replay copy the state");

/// The output of a rejected step: the wrench held in `st` (contact and centre), every other field
/// zero, health = `why` plus kRejected (and kAirborne when the held load is zero). What Step and
/// StepSlip write on StepStatus::kRejectedHeld; Corner uses it for its own rejections.
void HeldStepOutput(const TireState& st, Health why, StepOutput& out) noexcept;

/// A road under one tyre, with its contact method (docs/roads.md "Contact in the runtime"): the
/// road (plane, OpenCRG grid or host road) and its contact setup (roads::ConfigureContact: the
/// point contact, or the envelope's cams, about 15 kB), both the caller's and outliving the steps,
/// and the tyre's grid search hint (the caller keeps one RoadContact per tyre; the hint changes no
/// result, only where a grid lookup starts).
/// setup nullptr: the tyre's own contact in `own`, which Tire::AttachRoad prepares from
/// TireConfig::contact (own_ready). The envelope's working memory is `scratch`, here rather
/// than on the step's stack. About 21 kB with `own`: static or the host's storage.
struct RoadContact {
  const roads::Road* road = nullptr;
  const roads::ContactSetup* setup = nullptr;
  roads::GridHint hint{};
  roads::EnvelopeScratch scratch{};  ///< no history: written before read by each query
  roads::ContactSetup own{};          ///< the tyre's own contact (AttachRoad)
  bool own_ready = false;             ///< AttachRoad prepared `own`
};

/// The tyre runtime for one wheel over any force law.
class Tire {
 public:
  /// Validates and stores the model, configuration and step; resets the state. Errors:
  /// kInvalidArgument (dt <= 0, a config value out of domain or non-finite, a slip_limits or
  /// wheel_limits bound not finite and > 0, spin_axis_tol not below 1, a slip_limits bound above
  /// the law's InputLimits default, a wheel_limits spin, pressure or friction bound above
  /// slip_limits', the built-in road's mu_scale above wheel_limits.mu_max), kUnsupported (model kind none),
  /// kInvalidParameter (model geometry unusable: R0 <= 0, crown radius > R0; with the rigid ring
  /// a ring parameter out of domain or a sidewall not stiffer than its total, ring.h PrepareRing),
  /// kInvalidArgument also for a ring mode at or above the Nyquist frequency of dt or an unknown
  /// TireConfig::ring. On failure the tire stays unconfigured (Step returns StepStatus::kUnconfigured).
  ///
  /// The tyre keeps one copy of `model`, as given (model()). The step evaluates it with the
  /// law's own low-speed model off: the runtime's deflection states and low-speed damping replace
  /// it (only the Magic Formula has one: MFeval's scaling takes all force away at standstill, so a
  /// braked wheel could not hold on a slope; docs/runtime.md "Low speed").
  Status Configure(const Model& model, const TireConfig& config, Dt dt) noexcept;

  /// Wheel-level step: kinematics, load, transient slip, law. RT-safe, O(1). Writes `out` on
  /// every status: this step's outputs (kAccepted), the held wrench (kRejectedHeld), or zeros
  /// with no health bit (kUnconfigured); and the diagnostic groups of TireConfig::diagnostics
  /// into `diag` (unconfigured: nothing).
  StepStatus Step(const WheelInput& in, StepOutput& out, StepDiagnostics& diag) noexcept;
  /// The same, the diagnostics into the tyre's own (read them with diagnostics()).
  StepStatus Step(const WheelInput& in, StepOutput& out) noexcept;
  /// The same, into the tyre's own output (read it with output()).
  StepStatus Step(const WheelInput& in) noexcept;
  /// Wheel-level step on a road: the road sample under the wheel centre by the contact method of
  /// `road.setup` (roads::SampleContact: the tangent plane under the centre, or the envelope's
  /// plane), in place of in.road, then Step(in, out). A road with no height there, a spin axis
  /// along the vertical, or a RoadContact without road or setup: kRejectedHeld (Health::kRejected
  /// with kDegenerateGeometry), the state untouched, as for a bad host road sample. Not part of
  /// the C ABI's step: the envelope's search needs about 7 kB of stack (docs/roads.md).
  StepStatus Step(const WheelInput& in, RoadContact& road, StepOutput& out) noexcept;
  /// The same, into the tyre's own output (read it with output()).
  StepStatus Step(const WheelInput& in, RoadContact& road) noexcept;
  /// Puts the tyre on `road` with its own contact method: out.road = &road, out.setup = nullptr,
  /// out.own prepared from TireConfig::contact (the envelope's cams by ContactCams, which
  /// Configure checked), the hint reset. kUnsupported when the tyre is not configured; the road
  /// must outlive the steps. Not for the loop: preparing the envelope's tables takes about 10^6
  /// instructions.
  Status AttachRoad(const roads::Road& road, RoadContact& out) const noexcept;

  /// Slip-level step: load (given or from penetration), transient slip, law. RT-safe, O(1).
  /// Writes `out` and `diag` as Step does.
  StepStatus StepSlip(const SlipLevelInput& in, StepOutput& out, StepDiagnostics& diag) noexcept;
  /// The same, the diagnostics into the tyre's own (read them with diagnostics()).
  StepStatus StepSlip(const SlipLevelInput& in, StepOutput& out) noexcept;
  /// The same, into the tyre's own output (read it with output()).
  StepStatus StepSlip(const SlipLevelInput& in) noexcept;

  /// Host-integrated form, for a host that integrates the deflections itself (an STI host:
  /// port/sti, docs/sti.md): the wheel-level outputs at the host's deflection state `defl` and
  /// its time derivative `rate` (transient.h HostDeflectionRates), from the same kinematics, load,
  /// low-speed fade and damping and law call as Step. Changes nothing: neither the state (tick,
  /// deflections, held wrench) nor output(). Out of contact (airborne, degenerate) the wrench is
  /// zero and `rate` returns `defl` to zero at max(|V_x|, V_low)/sigma (Step resets it at once).
  /// A rejected input, or a non-finite `defl`, gives kRejectedHeld with the wrench held in the
  /// state (zero unless Step was used) and `rate` zero. RT-safe, O(1), no allocation.
  /// The diagnostic groups of TireConfig::diagnostics go to `diag` (kDiagSpinLinearisation
  /// excepted: the host form never computes dF_x/domega).
  StepStatus EvaluateAt(const WheelInput& in, const Deflection& defl, StepOutput& out,
                        Deflection& rate, StepDiagnostics& diag) noexcept;
  /// The same without diagnostics.
  StepStatus EvaluateAt(const WheelInput& in, const Deflection& defl, StepOutput& out,
                        Deflection& rate) noexcept;

  /// Zero deflections, tick 0, no held wrench.
  void Reset() noexcept;
  const TireState& state() const noexcept { return state_; }
  void Restore(const TireState& s) noexcept { state_ = s; }

  /// Time of the state: tick * dt, s.
  Real time_s() const noexcept;
  Dt dt() const noexcept { return dt_; }
  bool configured() const noexcept { return configured_; }
  /// The model given to Configure, unchanged.
  const Model& model() const noexcept { return model_; }
  const TireConfig& config() const noexcept { return config_; }
  /// Effective V_low, m/s, and contact geometry after Configure's defaults.
  Real v_low_mps() const noexcept { return v_low_mps_; }
  const ContactGeometry& geometry() const noexcept { return geo_; }
  /// The output of the last Step/StepSlip without an output argument.
  const StepOutput& output() const noexcept { return out_; }
  /// The diagnostics of the last step that wrote the tyre's own (the groups asked for).
  const StepDiagnostics& diagnostics() const noexcept { return diag_; }
  /// The rigid ring as Configure prepared it (active false: the relaxation runtime).
  const RingPrepared& ring() const noexcept { return ring_; }

 private:
  struct ContactState;  // the step's load, speeds and slips (tire.cpp)
  // Transient slip, the law, the outputs and the commit: the part both levels share.
  // kHost (EvaluateAt): the host's deflection `host` instead of the ZOH update, its derivative
  // into `rate`, nothing committed. Step and StepSlip instantiate kHost = false.
  template <bool kHost>
  StepStatus Advance(const ContactState& c, const RuntimeProperties& x, const ContactKinematics* k,
                     const Vec3& centre_E_m, StepOutput& out, StepDiagnostics* diag,
                     const Deflection* host, Deflection* rate) noexcept;
  // Step (kHost = false) and EvaluateAt (kHost = true): the wheel level up to Advance.
  template <bool kHost>
  StepStatus Wheel(const WheelInput& in, StepOutput& out, StepDiagnostics* diag, const Deflection* host,
                   Deflection* rate) noexcept;
  StepStatus Slip(const SlipLevelInput& in, StepOutput& out, StepDiagnostics* diag) noexcept;
  // The ring's step after the rim's kinematics (ring_.active).
  StepStatus RingAdvance(const WheelInput& in, const ContactKinematics& k, Real mu_road, StepOutput& out,
                         StepDiagnostics* diag) noexcept;

  Model model_{};  ///< as given to Configure
  TireConfig config_{};
  Dt dt_{};
  Real dt_s_ = 0;
  Real v_low_mps_ = 1;
  ContactGeometry geo_{};
  PreparedRoad road_{};  ///< config_.road with its trigonometry done at Configure
  /// tan(alpha_sat) for the wind-up limit, recomputed only when alpha_sat changes: a pure
  /// function of its key, not state.
  struct TanMemo {
    Real alpha_rad = -1;
    Real tan = 0;
  } tan_sat_{};
  bool configured_ = false;
  TireState state_{};
  StepOutput out_{};
  StepDiagnostics diag_{};
  Real vertical_damping_Nspm_ = 0;  ///< the law's vertical damping (ModelGeometry::Cz_Nspm), N s/m
  RingPrepared ring_{};
};

}  // namespace rtire
