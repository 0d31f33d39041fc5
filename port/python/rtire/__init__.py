"""rtire for Python: tyre models for real-time loops, numpy-native (docs/python.md).

Units are SI, axes ISO 8855 / TYDEX-W at the contact point: x forward in the wheel plane, y left,
z up along the road normal. F_z >= 0 is the load; alpha > 0 gives F_y < 0; the longitudinal slip
is the ISO kappa = -V_sx/|V_x| (> 0 driving) for every law. Every loop (the law over arrays, a
trajectory of steps, a manoeuvre) runs in C++ with the GIL released; the numbers are the C++
API's, bit for bit.

    import rtire
    tyre = rtire.Tyre.builtin("mf61_car")
    f = tyre.evaluate(fz=4000.0, kappa=0.0, alpha=np.radians(np.linspace(-12, 12, 241)))
    f["Fy_N"]                     # lateral force, N (> 0 left)
"""
import numpy as _np

from . import _rtire
from ._rtire import (EXTRA_NAMES, HEALTH_BITS, MANOEUVRE_NAMES, TIRE_INPUT_NAMES, TIRE_WHEEL_INPUTS, LoadError, Tyre,
                     builtin_names)

__version__ = _rtire.__version__
__all__ = ["Tyre", "Tire", "LoadError", "DriveResult", "RigResult", "drive", "rig", "builtin_names",
           "health_names", "HEALTH_BITS", "EXTRA_NAMES", "MANOEUVRE_NAMES", "TIRE_INPUT_NAMES", "TIRE_WHEEL_INPUTS",
           "__version__"]


def _f64(x):
    """x as float64 without a copy where it already is (a view into a record array, whose
    elements are not aligned doubles, is copied)."""
    a = _np.asarray(x, dtype=_np.float64)
    return a if a.flags.aligned else a.copy()


def _evaluate(self, fz, kappa, alpha, gamma=0.0, vx=10.0, omega=None, p=None, phit=0.0, mu=1.0,
              outputs="wrench", out=None):
    """The tyre's steady-state force law at every point of the broadcast inputs.

    Inputs (numpy broadcasting, converted to float64; ISO-W, SI):
      fz     vertical load F_z, N (>= 0 compression)
      kappa  longitudinal slip, ISO -V_sx/|V_x| (-): > 0 driving, -1 locked running forward
      alpha  slip angle, rad: tan(alpha) = V_sy/|V_x|; alpha > 0 gives F_y < 0
      gamma  inclination, rad: > 0 when the wheel top leans to -y (right)
      vx     contact-point longitudinal speed, m/s; its sign is the running direction (default 10)
      omega  wheel spin rate about +y_C, rad/s (> 0 rolling forward); None: free rolling
      p      inflation pressure, Pa; None (or <= 0): the file's nominal pressure
      phit   turn slip, 1/m
      mu     road friction scale (-), 1 = the file's friction
    outputs: "wrench" (forces, moments, radii, health) or "all" (also every law extra, EXTRA_NAMES).

    Returns a dict of arrays of the broadcast shape: Fx_N (N, > 0 forward), Fy_N (N, > 0 left),
    Fz_N (N, >= 0), Mx_Nm (overturning, N m), My_Nm (rolling resistance, N m, < 0 opposes forward
    rolling), Mz_Nm (aligning, N m), Re_m (effective rolling radius, m), Rl_m (loaded radius, m),
    health (uint32 Health bits, HEALTH_BITS), and with outputs="all" the extras. A NaN or Inf
    input gives finite outputs with the nonfinite_input bit; an absurd one is clamped with
    input_clamped: exactly the C++ rtire::Evaluate(model, MakeSteadyState(in), outputs).

    out: a previous result (a dict of the same outputs and shape) whose arrays are written in
    place and returned, instead of new arrays: for repeated calls; they must not overlap the inputs.
    """
    if outputs not in ("wrench", "all"):
        raise ValueError("rtire.Tyre.evaluate: outputs must be 'wrench' or 'all'")
    omega_given = omega is not None
    args = _np.broadcast_arrays(_f64(fz), _f64(kappa), _f64(alpha), _f64(gamma), _f64(vx),
                                _f64(0.0 if omega is None else omega), _f64(0.0 if p is None else p),
                                _f64(phit), _f64(mu))
    if out is not None:
        for a in out.values():
            if any(_np.may_share_memory(a, x) for x in args):
                raise ValueError("rtire.Tyre.evaluate: out overlaps an input")
    return self._evaluate(*args[:6], omega_given, *args[6:], outputs == "all", out)


Tyre.evaluate = _evaluate


def health_names(bits):
    """The names of the Health bits raised in `bits` (an int), e.g. ['saturated']; [] when none."""
    return [name for name, bit in HEALTH_BITS.items() if int(bits) & bit]


class Tire:
    """The tyre runtime (docs/runtime.md): transient slip with contact-deflection states, low
    speed and standstill, then the law; at slip level (step, run) or wheel level (step_wheel,
    run_wheel: contact kinematics and the wrench at the wheel centre). Fixed step; deterministic.

    Tire(tyre, config=None, dt_s=1e-3): `tyre` an rtire.Tyre; `config` a dict of the C ABI's
    rtire_config fields (docs/embedding.md): shape ('disc' | 'toroidal'), ring ('as_model' |
    'off' | 'on': the rigid ring at wheel level, docs/comfort.md; 'on' needs a file with
    [STRUCTURAL] keys, else rtire.LoadError), transient,
    continuous_touchdown, linearise_spin, law_extras (bools), crown_radius_m (m), v_low_mps (m/s),
    lowspeed_zeta (-), lowspeed_damping_Nspm (N s/m), v_eps_mps (m/s), gravity_mps2 (m/s^2),
    road_height_m, road_grade_rad, road_heading_rad, road_mu_scale. dt_s is the fixed step, s
    (held as whole nanoseconds). Errors: ValueError (config, dt), rtire.LoadError (the file).

    Inputs of step / run, by name (TIRE_INPUT_NAMES; ISO-W, SI; absent ones are 0, mu_road 1):
      Fz_N (load, N, >= 0), or pen_m (penetration, m, > 0 in contact: then the load comes from
      the vertical law) with pen_rate_mps (m/s, > 0 compressing); kappa (ISO, -); alpha_rad;
      gamma_rad; phit_1pm; vx_mps (contact-point speed, sign = running direction); omega_radps;
      p_pa (<= 0 nominal); mu_road; vsx_mps, vsy_mps (slip velocities, m/s: given, they drive the
      deflections, as needed at standstill).
    Outputs: Fx_N, Fy_N, Fz_N, Mx_Nm, My_Nm, Mz_Nm at the contact point (ISO-W), rho_m,
    rho_dot_mps, Re_m, gamma_rad, vx_mps, vy_mps, vsx_mps, vsy_mps, kappa, alpha_rad, phit_1pm,
    kappa_t, alpha_t_rad (the slips given to the law), low_speed_weight, k_low_Nspm,
    dFx_domega_Nsprad, health (uint32), status (0 accepted, 1 rejected and held: a NaN, Inf or
    absurd input leaves the state untouched and repeats the last wrench), and with
    config law_extras the law's extras as law_<name>.
    """

    def __init__(self, tyre, config=None, dt_s=1e-3):
        self._tire = _rtire.Tire(tyre, dict(config or {}), float(dt_s))

    def step(self, **inputs):
        """One step; inputs by name (see the class). Returns a dict of Python numbers."""
        return self._tire.step(**inputs)

    def run(self, inputs):
        """Steps once per row of `inputs` (a dict of scalars and 1-D arrays of one length n, by
        name as step) in one C++ loop; returns a dict of arrays of length n. The state advances as
        n calls of step would, bit for bit."""
        arrays = {k: _np.atleast_1d(_f64(v)) for k, v in inputs.items()}
        lengths = {a.shape[0] for a in arrays.values() if a.ndim == 1 and a.shape[0] != 1}
        if any(a.ndim != 1 for a in arrays.values()) or len(lengths) > 1:
            raise ValueError("rtire.Tire.run: inputs must be scalars or 1-D arrays of one length")
        n = lengths.pop() if lengths else 1
        return self._tire._run(arrays, n)

    def run_wheel(self, inputs):
        """Wheel-level steps (docs/runtime.md: contact kinematics on the built-in or a given road,
        vertical load, transient slip, the law), one per row, in one C++ loop. Inputs by name
        (TIRE_WHEEL_INPUTS; E the world frame, z up; SI), each held when given once:
          centre_pos_E_m, centre_vel_E_mps  wheel-centre position (m) and velocity (m/s): (n, 3) or (3,)
          R_EC            carrier orientation, (n, 3, 3) or (3, 3): columns x_C, y_C, z_C in E
                          (y_C the spin axis, a unit vector; only it is read); default the identity
          carrier_angvel_E_radps  carrier angular velocity without the spin, rad/s: (n, 3) or (3,)
          omega_radps     spin rate about +y_C, rad/s (> 0 rolling forward); p_pa (<= 0 nominal)
          road_point_E_m, road_normal_E, road_velocity_E_mps, road_mu_scale: a road sample (any of
                          them given: the sample, default a flat road at z = 0 with normal +z_E);
                          absent: the configuration's built-in road.
        Outputs: those of run, plus Rl_m (loaded radius, m), F_E_N and M_E_Nm (the wrench at the
        wheel centre, E: what a multibody host applies to the wheel), P_E_m (contact point, E),
        R_EW (contact frame, (n, 3, 3), columns x_W, y_W, z_W in E)."""
        shaped = {}
        for k, v in inputs.items():
            width = TIRE_WHEEL_INPUTS.get(k)
            if width is None:
                raise ValueError("rtire.Tire: unknown wheel input '%s' (have %s)" % (k, ", ".join(TIRE_WHEEL_INPUTS)))
            a = _f64(v)
            tail = {1: (), 3: (3,), 9: (3, 3)}[width]
            if a.shape[a.ndim - len(tail):] != tail or a.ndim - len(tail) > 1:
                raise ValueError("rtire.Tire: wheel input '%s' must have shape %s or (n,) + %s" % (k, tail, tail))
            shaped[k] = a.reshape(-1, width)
        lengths = {a.shape[0] for a in shaped.values() if a.shape[0] != 1}
        if len(lengths) > 1:
            raise ValueError("rtire.Tire.run_wheel: inputs of different lengths %s" % sorted(lengths))
        n = lengths.pop() if lengths else 1
        arrays = {k: _np.ascontiguousarray(_np.broadcast_to(a, (n, a.shape[1]))) for k, a in shaped.items()}
        out = self._tire._run_wheel(arrays, n)
        out["R_EW"] = _np.ascontiguousarray(out["R_EW"].reshape(n, 3, 3).transpose(0, 2, 1))  # column-major in C
        return out

    def step_wheel(self, **inputs):
        """One wheel-level step (inputs and outputs as run_wheel, one row)."""
        return {k: (v[0].item() if v.ndim == 1 else v[0]) for k, v in self.run_wheel(inputs).items()}

    def save(self):
        """The state as bytes: the C ABI's checked blob (rtire_tyre_get_state)."""
        return self._tire.save()

    def restore(self, state):
        """Restores save()'s bytes of a tyre with the same property text, law and dt (else ValueError)."""
        self._tire.restore(state)

    def reset(self):
        """Zero deflections, tick 0, no held wrench."""
        self._tire.reset()

    @property
    def time_s(self):
        """Time of the state: tick * dt, s."""
        return self._tire.time_s

    @property
    def dt_s(self):
        """The fixed step, s."""
        return self._tire.dt_s


class DriveResult:
    """A manoeuvre's results (rtire.drive): `history` a dict of arrays, one row per step, the
    columns of `rtire drive`'s CSV (t_s, x_m, y_m, yaw_rad, vx_mps, vy_mps, yaw_rate_radps, ax_mps2,
    ay_mps2, steer_rad, fz_fl_N ... omega_rr_radps per wheel fl/fr/rl/rr, drive_torque_Nm,
    brake_front_Nm, brake_rear_Nm, z_body_m, z_upright_m, road_z_m, health); `checks` a list of
    (name, passed, detail); `notes`; `title`; `model`; `bode` (ride: f_Hz, gains and phases)."""

    def __init__(self, d):
        self.history = d["history"]
        self.checks = d["checks"]
        self.notes = d["notes"]
        self.title = d["title"]
        self.model = d["model"]
        self.bode = d["bode"]

    @property
    def passed(self):
        """True when every check passed."""
        return all(ok for _, ok, _ in self.checks)


def drive(vehicle="builtin:small_car", manoeuvre="step-steer", model=None, front=None, rear=None, out=None,
          **options):
    """Runs a manoeuvre of `rtire drive` (docs/vehicle.md) and returns a DriveResult.

    vehicle: a vehicle file or builtin:NAME; manoeuvre: one of MANOEUVRE_NAMES; model:
    'single-track' | 'two-track' | 'quarter-car' (None: the manoeuvre's); front, rear: a tyre (an
    rtire.Tyre, a path or builtin:NAME) replacing the vehicle file's; out: a directory to write
    MANOEUVRE.csv, MANOEUVRE.svg and summary.md as `rtire drive --out` does. Options (None or
    absent: the manoeuvre's default): speed_mps (m/s), steer_rad (road-wheel steer amplitude, rad,
    > 0 left), step_time_s, duration_s, dt_s (s), linear_slip, parallel_steer (bools).
    Errors: rtire.LoadError (a file), ValueError (an option)."""
    opts = {k: v for k, v in options.items() if v is not None}
    return DriveResult(_rtire._drive(vehicle, manoeuvre, model or "", front, rear, out or "", opts))


class RigResult:
    """A rig run (rtire.rig): `history` a dict of arrays per step (t_s, speed_mps, yaw_rad,
    camber_rad, kappa, alpha_rad, gamma_rad, Fx_N ... Mz_Nm ISO-W, omega_radps, Re_m, Rl_m, z_m,
    travel_m, mu_x, mu_y, health); `status` 'ok' | 'unstable' | 'config error'; `message`;
    `dead_load_N`."""

    def __init__(self, d):
        self.history = d["history"]
        self.status = d["status"]
        self.message = d["message"]
        self.dead_load_N = d["dead_load_N"]


def rig(tyre, duration_s, dt_s=1e-3, shape="disc", **setup):
    """One run of the virtual tyre test rig (tools/rig Run; docs/rig.md). `tyre` an rtire.Tyre;
    shape 'disc' | 'toroidal'; setup by name: speed_mps (carriage speed, m/s, < 0 reverse),
    mass_kg, damping_zeta, anti_rad, drop_m, spin_inertia_kgm2, spin ('free' | 'overspeed' |
    'stationary' | 'torque'), and the ramps slip_angle_rad, camber_rad (rad, > 0 top to the right),
    overspeed (-), torque_Nm, each a number (held) or (v0, v1, t0_s, t1_s). Returns a RigResult."""
    if shape not in ("disc", "toroidal"):
        raise ValueError("rtire.rig: shape must be 'disc' or 'toroidal'")
    return RigResult(_rtire._rig(tyre, shape == "toroidal", float(duration_s), float(dt_s), setup))
