"""The Python module rtire against the C++ API, bit for bit (docs/python.md). Run by ctest
(tests/python/python_tests.cmake), which sets PYTHONPATH to the build tree's package and names the
helpers: RTIRE_PYTHON_REFERENCE (python_reference.cpp: the C++ API on rows from stdin),
RTIRE_LIB (librtire.so: the C ABI through ctypes, an independent path), RTIRE_TOOL (the rtire
command)."""
import importlib.util
import os
import re
import subprocess
import sys
import time

import numpy as np
import pytest

import rtire

REFERENCE = os.environ.get("RTIRE_PYTHON_REFERENCE", "")
SOURCE_DIR = os.environ.get("RTIRE_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
TYRES = rtire.builtin_names()
WRENCH = ["Fx_N", "Fy_N", "Fz_N", "Mx_Nm", "My_Nm", "Mz_Nm"]
STEP_FIELDS = ["rho_m", "rho_dot_mps", "Re_m", "gamma_rad", "vx_mps", "vy_mps", "vsx_mps", "vsy_mps", "kappa",
               "alpha_rad", "phit_1pm", "kappa_t", "alpha_t_rad", "low_speed_weight", "k_low_Nspm",
               "dFx_domega_Nsprad"]
EXTRAS18 = ["Re_m", "Rl_m"] + rtire.EXTRA_NAMES


def bits(a):
    """The IEEE bits of a float64 array (so -0.0 differs from 0.0 and NaN equals itself)."""
    return np.ascontiguousarray(a, dtype=np.float64).view(np.uint64)


def assert_same_bits(actual, expected, what):
    a, e = bits(actual), bits(expected)
    bad = np.flatnonzero(a != e)
    assert bad.size == 0, "%s: %d of %d values differ, first at %d: %r vs %r" % (
        what, bad.size, a.size, bad[0], np.ravel(actual)[bad[0]], np.ravel(expected)[bad[0]])


def reference(args, rows):
    """Runs python_reference with `rows` (lists of floats) on stdin; its output rows as strings."""
    assert REFERENCE, "RTIRE_PYTHON_REFERENCE is not set (run through ctest)"
    text = "\n".join(" ".join(float(v).hex() for v in r) for r in rows) + "\n"
    p = subprocess.run([REFERENCE] + args, input=text, capture_output=True, text=True, check=True)
    return [line.split() for line in p.stdout.splitlines()]


def operating_points():
    """A grid over load, slips, camber, speed (both directions, low), pressure and friction, plus
    rows with NaN, Inf and absurd values in every input: (fz, kappa, alpha, gamma, vx, p, phit, mu)."""
    g = np.meshgrid([0.0, 600.0, 4000.0, 9000.0], [-1.0, -0.08, 0.0, 0.03, 0.4], [-0.35, 0.0, 0.02, 0.25],
                    [0.0, 0.06], [12.0, -4.0, 0.3], indexing="ij")
    n = g[0].size
    cols = [x.ravel() for x in g] + [np.where(np.arange(n) % 3 == 0, 2.1e5, 0.0), np.where(np.arange(n) % 5 == 0, 0.01, 0.0),
                                     np.where(np.arange(n) % 4 == 0, 0.7, 1.0)]
    pts = np.stack(cols, axis=1)
    bad = []
    for j in range(8):
        for v in (np.nan, np.inf, -np.inf, 1e12):
            r = np.array([3000.0, 0.05, 0.03, 0.01, 15.0, 0.0, 0.0, 1.0])
            r[j] = v
            bad.append(r)
    return np.vstack([pts, np.array(bad)])


def evaluate_rows(tyre, pts, omega, outputs):
    fz, kappa, alpha, gamma, vx, p, phit, mu = pts.T
    return tyre.evaluate(fz, kappa, alpha, gamma=gamma, vx=vx, omega=omega, p=p, phit=phit, mu=mu, outputs=outputs)


@pytest.mark.parametrize("name", TYRES)
@pytest.mark.parametrize("outputs", ["wrench", "all"])
def test_evaluate_equals_cxx(name, outputs):
    tyre = rtire.Tyre.builtin(name)
    pts = operating_points()
    assert len(pts) == 512  # docs/python.md
    for omega in (None, np.where(pts[:, 4] > 0, 1.02, 0.97) * pts[:, 4] / 0.3):
        got = evaluate_rows(tyre, pts, omega, outputs)
        given = 0.0 if omega is None else 1.0
        om = np.zeros(len(pts)) if omega is None else omega
        rows = [[r[0], r[1], r[2], r[3], r[4], o, given, r[5], r[6], r[7]] for r, o in zip(pts, om)]
        ref = reference(["evaluate", name, outputs], rows)
        assert len(ref) == len(pts)
        for k, key in enumerate(WRENCH):
            assert_same_bits(got[key], [float.fromhex(r[k]) for r in ref], "%s %s %s" % (name, outputs, key))
        assert list(got["health"]) == [int(r[6]) for r in ref]
        keys = EXTRAS18 if outputs == "all" else EXTRAS18[:2]
        for key in keys:
            k = 7 + EXTRAS18.index(key)
            assert_same_bits(got[key], [float.fromhex(r[k]) for r in ref], "%s %s %s" % (name, outputs, key))
        assert set(got) == set(WRENCH + keys + ["health"])


def load_ctypes_example():
    path = os.path.join(SOURCE_DIR, "examples", "python", "rtire_sweep.py")
    spec = importlib.util.spec_from_file_location("rtire_sweep", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.mark.parametrize("name", TYRES)
def test_evaluate_equals_the_c_abi_through_ctypes(name):
    """The same points through librtire.so's rtire_evaluate (ctypes; the C ABI evaluates the
    wrench alone with the default configuration, as outputs='wrench')."""
    import ctypes
    c = load_ctypes_example()
    lib = c.load_library(os.environ["RTIRE_LIB"])
    handle, err = ctypes.c_void_p(), c.Error()
    assert lib.rtire_tyre_create(("builtin:" + name).encode(), None, 1e-3, ctypes.byref(handle), ctypes.byref(err)) == 0
    try:
        pts = operating_points()
        got = evaluate_rows(rtire.Tyre.builtin(name), pts, None, "wrench")
        out = c.ForceOutput()
        for i, r in enumerate(pts):
            s = c.SlipInput(Fz_N=r[0], kappa=r[1], alpha_rad=r[2], gamma_rad=r[3], vx_mps=r[4], p_pa=r[5],
                            phit_1pm=r[6], mu_road=r[7])
            assert lib.rtire_evaluate(handle, ctypes.byref(s), ctypes.byref(out)) == 0
            want = [out.Fx_N, out.Fy_N, out.Fz_N, out.Mx_Nm, out.My_Nm, out.Mz_Nm, out.extras.Re_m, out.extras.Rl_m]
            have = [got[k][i] for k in WRENCH + ["Re_m", "Rl_m"]]
            assert_same_bits(have, want, "%s row %d" % (name, i))
            assert got["health"][i] == out.health
    finally:
        lib.rtire_tyre_destroy(handle)


def test_broadcasting_follows_numpy_and_equals_pointwise_calls():
    tyre = rtire.Tyre.builtin("mf61_car")
    fz = np.array([[2000.0], [4000.0], [6000.0]])      # (3, 1)
    alpha = np.radians([-4.0, 0.0, 1.0, 6.0])          # (4,)
    f = tyre.evaluate(fz, 0.02, alpha, gamma=0.01)
    assert all(v.shape == (3, 4) for v in f.values())
    assert f["health"].dtype == np.uint32 and f["Fy_N"].dtype == np.float64
    for i in range(3):
        for j in range(4):
            one = tyre.evaluate(float(fz[i, 0]), 0.02, float(alpha[j]), gamma=0.01)
            assert one["Fy_N"].shape == ()
            assert_same_bits(f["Fy_N"][i, j], one["Fy_N"], "Fy_N[%d, %d]" % (i, j))
    # Strided and transposed views give what their contiguous copies give.
    grid = np.linspace(-0.3, 0.3, 60).reshape(6, 10)
    view = grid.T[::2, 1:]
    assert not view.flags.c_contiguous
    a = tyre.evaluate(4000.0, view, 0.01, vx=[[20.0]])
    b = tyre.evaluate(4000.0, np.ascontiguousarray(view), 0.01, vx=20.0)
    for k in b:
        assert_same_bits(a[k], b[k], k)
    # A view into a record array (elements 12 bytes apart) is read as its values.
    rec = np.zeros(5, dtype=[("kappa", "f8"), ("tag", "i4")])
    rec["kappa"] = np.linspace(-0.1, 0.1, 5)
    c = tyre.evaluate(4000.0, rec["kappa"], 0.0)
    d = tyre.evaluate(4000.0, np.linspace(-0.1, 0.1, 5), 0.0)
    assert_same_bits(c["Fx_N"], d["Fx_N"], "record view")
    # out= writes a previous result's arrays in place and returns them.
    prev = tyre.evaluate(fz, 0.02, alpha, gamma=0.01)
    arrays = {k: v for k, v in prev.items()}
    again = tyre.evaluate(fz * 1.1, 0.02, alpha, gamma=0.01, out=prev)
    assert all(again[k] is arrays[k] for k in arrays)
    for k in arrays:
        assert_same_bits(again[k], tyre.evaluate(fz * 1.1, 0.02, alpha, gamma=0.01)[k], "out= " + k)
    with pytest.raises(ValueError, match="overlaps"):
        tyre.evaluate(again["Fz_N"], 0.02, alpha, out=again)
    with pytest.raises(ValueError, match="broadcast shape"):
        tyre.evaluate(3000.0, 0.0, 0.0, out=again)
    with pytest.raises(ValueError, match="has no"):
        tyre.evaluate(fz, 0.02, alpha, outputs="all", out=again)
    # Integers and lists are converted; an empty input gives empty outputs; bad shapes raise.
    assert tyre.evaluate([3000, 4000], 0, 0)["Fz_N"].shape == (2,)
    assert tyre.evaluate(np.zeros((0, 3)), 0.0, 0.0)["Fx_N"].shape == (0, 3)
    with pytest.raises(ValueError):
        tyre.evaluate([1.0, 2.0], [0.0, 0.1, 0.2], 0.0)
    with pytest.raises(ValueError):
        tyre.evaluate(3000.0, 0.0, 0.0, outputs="forces")


def test_evaluate_and_run_release_the_gil():
    """While a long C++ loop runs on one thread, Python code runs on another: it would not if
    the loop held the GIL."""
    import threading
    tyre = rtire.Tyre.builtin("mf61_car")
    alpha = np.linspace(-0.2, 0.2, 400_000)
    tire = rtire.Tire(tyre)
    for work in (lambda: tyre.evaluate(4000.0, 0.01, alpha),
                 lambda: tire.run({"Fz_N": 4000.0, "alpha_rad": alpha[:100_000], "vx_mps": 20.0})):
        window, ticks = {}, []

        def worker():
            window["start"] = time.perf_counter()
            work()
            window["end"] = time.perf_counter()

        t = threading.Thread(target=worker)
        t.start()
        while t.is_alive():
            ticks.append(time.perf_counter())
        t.join()
        lo, hi = window["start"], window["end"]
        inside = [x for x in ticks if lo + 0.25 * (hi - lo) < x < hi - 0.25 * (hi - lo)]
        assert hi - lo > 0.02 and len(inside) > 100, (hi - lo, len(inside))


@pytest.mark.parametrize("name", TYRES)
def test_nonfinite_inputs_give_finite_outputs_and_the_health_bit(name):
    tyre = rtire.Tyre.builtin(name)
    nonfinite = rtire.HEALTH_BITS["nonfinite_input"]
    base = dict(fz=3000.0, kappa=0.05, alpha=0.03, gamma=0.01, vx=15.0, omega=50.0, p=2e5, phit=0.0, mu=1.0)
    for key in base:
        for v in (np.nan, np.inf, -np.inf):
            f = tyre.evaluate(**dict(base, **{key: v}), outputs="all")
            for k, a in f.items():
                assert np.all(np.isfinite(a)), (name, key, v, k)
            assert f["health"] & nonfinite, (name, key, v)
    clamped = tyre.evaluate(3000.0, 0.05, 0.03, vx=1e9)
    assert clamped["health"] & rtire.HEALTH_BITS["input_clamped"]
    assert rtire.health_names(nonfinite | rtire.HEALTH_BITS["saturated"]) == ["nonfinite_input", "saturated"]


def trajectory(n, pen):
    """Slip-level inputs over n steps: load (or penetration) waves, slip sweeps, a slow-down to
    standstill with slip velocities, camber, and a few NaN/absurd rows (rejected, held)."""
    t = np.arange(n) * 1e-3
    vx = np.maximum(20.0 - 60.0 * t, 0.0)
    inputs = {
        "kappa": 0.08 * np.sin(40.0 * t), "alpha_rad": 0.12 * np.sin(25.0 * t), "gamma_rad": 0.02 * np.cos(9.0 * t),
        "vx_mps": vx, "omega_radps": vx / 0.3 * (1.0 + 0.05 * np.sin(30.0 * t)), "mu_road": 1.0,
        "vsx_mps": -0.3 * np.sin(40.0 * t), "vsy_mps": 0.2 * np.sin(25.0 * t),
    }
    if pen:
        inputs["pen_m"] = 0.012 + 0.004 * np.sin(60.0 * t)
        inputs["pen_rate_mps"] = 0.24 * np.cos(60.0 * t)
    else:
        inputs["Fz_N"] = 3500.0 + 1500.0 * np.sin(15.0 * t)
    inputs["alpha_rad"][n // 3] = np.nan
    inputs["kappa"][n // 2] = np.inf
    inputs["vx_mps"][2 * n // 3] = 1e9
    return inputs


def reference_rows(inputs, n, pen):
    names = ["Fz_N", "pen_m", "pen_rate_mps", "kappa", "alpha_rad", "gamma_rad", "phit_1pm", "vx_mps", "omega_radps",
             "p_pa", "mu_road", None, "vsx_mps", "vsy_mps"]
    cols = [np.full(n, 1.0 if pen else 0.0)]
    for k in names:
        if k is None:
            cols.append(np.ones(n))  # slip velocities given
        else:
            cols.append(np.broadcast_to(np.asarray(inputs.get(k, 0.0), dtype=np.float64), (n,)))
    return np.stack(cols, axis=1)


def assert_run_equals_reference(name, out, ref, extras):
    assert list(out["status"]) == [int(r[0]) for r in ref]
    assert list(out["health"]) == [int(r[1]) for r in ref]
    for k, key in enumerate(WRENCH + STEP_FIELDS):
        assert_same_bits(out[key], [float.fromhex(r[2 + k]) for r in ref], "%s %s" % (name, key))
    if extras:
        for k, key in enumerate(EXTRAS18):
            assert_same_bits(out["law_" + key], [float.fromhex(r[24 + k]) for r in ref], "%s law_%s" % (name, key))


@pytest.mark.parametrize("name", TYRES)
def test_tire_run_and_step_equal_cxx(name):
    tyre = rtire.Tyre.builtin(name)
    n = 400
    for pen, extras in ((False, True), (True, False)):
        inputs = trajectory(n, pen)
        tire = rtire.Tire(tyre, {"law_extras": extras}, dt_s=1e-3)
        out = tire.run(inputs)
        ref = reference(["step", name, "1000000", "1" if extras else "0"], reference_rows(inputs, n, pen))
        assert_run_equals_reference(name, out, ref, extras)
        assert {1} == set(out["status"][[n // 3, n // 2, 2 * n // 3]])
        for k in WRENCH:
            assert np.all(np.isfinite(out[k]))
        # step() row by row gives run()'s bits.
        again = rtire.Tire(tyre, {"law_extras": extras}, dt_s=1e-3)
        rows = [again.step(**{k: (v[i] if np.ndim(v) else v) for k, v in inputs.items()}) for i in range(n)]
        for key in WRENCH + STEP_FIELDS + ["health", "status"]:
            assert_same_bits([r[key] for r in rows], out[key], "%s step %s" % (name, key))


def wheel_trajectory(n, road):
    """Wheel-level inputs over n steps: a wheel rolling along x_E over the built-in road (or a
    given inclined road sample) at a varying height, yawing (slip angle) and rolling (camber),
    its spin a little off free rolling; a NaN row and a row whose spin axis is not a unit vector
    (both rejected)."""
    t = np.arange(n) * 1e-3
    yaw, camber = 0.08 * np.sin(20.0 * t), 0.03 * np.sin(7.0 * t)
    cy, sy, cg, sg = np.cos(yaw), np.sin(yaw), np.cos(camber), np.sin(camber)
    R = np.zeros((n, 3, 3))  # Rz(yaw) Rx(camber): columns x_C, y_C, z_C in E
    R[:, 0, 0], R[:, 0, 1], R[:, 0, 2] = cy, -sy * cg, sy * sg
    R[:, 1, 0], R[:, 1, 1], R[:, 1, 2] = sy, cy * cg, -cy * sg
    R[:, 2, 1], R[:, 2, 2] = sg, cg
    vx = 15.0 + 5.0 * np.sin(3.0 * t)
    inputs = {
        "centre_pos_E_m": np.column_stack([np.cumsum(vx) * 1e-3, np.zeros(n), 0.300 + 0.004 * np.sin(50.0 * t)]),
        "centre_vel_E_mps": np.column_stack([vx, np.zeros(n), 0.2 * np.cos(50.0 * t)]),
        "R_EC": R, "carrier_angvel_E_radps": [0.0, 0.0, 0.1],
        "omega_radps": vx / 0.305 * (1.0 + 0.03 * np.sin(11.0 * t)),
    }
    if road:
        inputs["road_point_E_m"] = [0.0, 0.0, 0.01]
        inputs["road_normal_E"] = [0.0, np.sin(0.02), np.cos(0.02)]
        inputs["road_mu_scale"] = 0.8
    inputs["omega_radps"][n // 4] = np.nan
    inputs["R_EC"][n // 2] *= 1.1
    return inputs


def wheel_rows(inputs, n, road):
    """python_reference's wheel rows for `inputs` (defaults as rtire.Tire.run_wheel's)."""
    def col(name, default, width=3):
        return np.broadcast_to(np.asarray(inputs.get(name, default), dtype=np.float64).reshape(-1, width), (n, width))
    return np.hstack([col("centre_pos_E_m", [0.0] * 3), col("centre_vel_E_mps", [0.0] * 3),
                      col("R_EC", np.eye(3), 9), col("carrier_angvel_E_radps", [0.0] * 3),
                      col("omega_radps", 0.0, 1), col("p_pa", 0.0, 1), np.full((n, 1), 1.0 if road else 0.0),
                      col("road_point_E_m", [0.0] * 3), col("road_normal_E", [0.0, 0.0, 1.0]),
                      col("road_velocity_E_mps", [0.0] * 3), col("road_mu_scale", 1.0, 1)])


@pytest.mark.parametrize("name", TYRES)
def test_tire_wheel_level_equals_cxx(name):
    n = 300
    for road in (False, True):
        inputs = wheel_trajectory(n, road)
        out = rtire.Tire(rtire.Tyre.builtin(name)).run_wheel(inputs)
        rows = wheel_rows(inputs, n, road)
        assert rows.shape == (n, 31)
        ref = reference(["wheel", name, "1000000"], rows)
        assert_run_equals_reference(name, out, ref, False)
        assert set(out["status"][[n // 4, n // 2]]) == {1} and np.sum(out["status"] == 0) == n - 2
        col = 42
        for key, width in (("Rl_m", 1), ("F_E_N", 3), ("M_E_Nm", 3), ("P_E_m", 3)):
            want = [[float.fromhex(x) for x in r[col:col + width]] for r in ref]
            assert_same_bits(out[key].reshape(n, width), want, "%s %s" % (name, key))
            col += width
        want = np.array([[float.fromhex(x) for x in r[col:col + 9]] for r in ref]).reshape(n, 3, 3).transpose(0, 2, 1)
        assert_same_bits(out["R_EW"], want, "%s R_EW" % name)  # [i, j]: row i, column j
        assert np.max(out["Fz_N"]) > 500.0
        first = {k: (v[0] if np.ndim(v) > 0 and np.shape(v)[0] == n else v) for k, v in inputs.items()}
        one = rtire.Tire(rtire.Tyre.builtin(name)).step_wheel(**first)
        assert_same_bits(one["F_E_N"], out["F_E_N"][0], "%s step_wheel" % name)
    with pytest.raises(ValueError, match="unknown wheel input"):
        rtire.Tire(rtire.Tyre.builtin(name)).run_wheel({"centre_pos": [0.0, 0.0, 0.3]})


def test_tire_wheel_level_ring_config():
    """GIVEN swift_car (USE_MODE 434: the file asks for the rigid ring) WHEN run at wheel level
    with config ring 'as_model' (the default), 'on' and 'off' THEN 'on' is the default bit for
    bit and 'off' (the relaxation) gives other axle forces; 'on' for linear_car (no
    [STRUCTURAL] keys) is an rtire.LoadError naming ring_structure, an unknown ring a ValueError."""
    n = 300
    inputs = wheel_trajectory(n, False)
    tyre = rtire.Tyre.builtin("swift_car")
    as_model = rtire.Tire(tyre).run_wheel(inputs)
    on = rtire.Tire(tyre, {"ring": "on"}).run_wheel(inputs)
    off = rtire.Tire(tyre, {"ring": "off"}).run_wheel(inputs)
    assert_same_bits(on["F_E_N"], as_model["F_E_N"], "swift_car ring on")
    assert np.all(np.isfinite(off["F_E_N"])) and np.all(np.isfinite(on["F_E_N"]))
    assert np.max(np.abs(on["F_E_N"][:, 2] - off["F_E_N"][:, 2])) > 10.0
    with pytest.raises(rtire.LoadError, match="ring_structure"):
        rtire.Tire(rtire.Tyre.builtin("linear_car"), {"ring": "on"})
    with pytest.raises(ValueError, match="ring must be"):
        rtire.Tire(tyre, {"ring": "belt"})


@pytest.mark.parametrize("name", ["mf61_car", "harty_car", "brush_car"])
def test_tire_save_restore_replays_bit_for_bit(name):
    tyre = rtire.Tyre.builtin(name)
    inputs = trajectory(300, False)
    first = {k: (v[:150] if np.ndim(v) else v) for k, v in inputs.items()}
    rest = {k: (v[150:] if np.ndim(v) else v) for k, v in inputs.items()}
    a = rtire.Tire(tyre)
    a.run(first)
    blob = a.save()
    assert isinstance(blob, bytes) and a.time_s == pytest.approx(0.149, abs=1e-12)  # row 100 (NaN) held
    one = a.run(rest)
    a.restore(blob)
    two = a.run(rest)
    b = rtire.Tire(tyre)
    b.restore(blob)
    three = b.run(rest)
    for key in WRENCH + STEP_FIELDS:
        assert_same_bits(two[key], one[key], key)
        assert_same_bits(three[key], one[key], key)
    other = rtire.Tire(rtire.Tyre.builtin("linear_car"))
    with pytest.raises(ValueError, match="STATE_MODEL|state|model"):
        other.restore(blob)
    with pytest.raises(ValueError):
        rtire.Tire(tyre, dt_s=2e-3).restore(blob)
    corrupt = bytearray(blob)
    corrupt[40] ^= 1
    with pytest.raises(ValueError):
        b.restore(bytes(corrupt))
    with pytest.raises(ValueError):
        b.restore(blob[:-1])
    # A refused blob leaves the state as it was.
    assert_same_bits(b.step(Fz_N=3000.0, vx_mps=10.0)["Fz_N"], 3000.0, "step after refusals")


def tir_text(replace):
    with open(os.path.join(SOURCE_DIR, "data", "tyres", "mf61_car.tir")) as f:
        text = f.read()
    for old, new in replace:
        assert re.search(old, text, flags=re.M), old
        text = re.sub(old, new, text, count=1, flags=re.M)
    return text


def line_of(text, key):
    return next(i + 1 for i, line in enumerate(text.splitlines()) if line.strip().startswith(key))


def test_load_errors_name_key_line_and_column(tmp_path):
    text = tir_text([(r"^UNLOADED_RADIUS\s*=.*$", "UNLOADED_RADIUS = -0.3")])
    with pytest.raises(rtire.LoadError) as e:
        rtire.Tyre.from_text("bad.tir", text)
    assert e.value.key == "UNLOADED_RADIUS" and e.value.line == line_of(text, "UNLOADED_RADIUS")
    assert e.value.status == "invalid parameter" and "bad.tir:%d" % e.value.line in str(e.value)
    text = tir_text([(r"^FNOMIN\s*=.*$", "FNOMIN = 4000 junk")])
    with pytest.raises(rtire.LoadError) as e:
        rtire.Tyre.from_text("junk.tir", text)
    assert e.value.line == line_of(text, "FNOMIN") and e.value.column > 1 and e.value.status == "parse error"
    text = tir_text([(r"^UNLOADED_RADIUS\s*=.*$", "")])
    with pytest.raises(rtire.LoadError) as e:
        rtire.Tyre.from_text("missing.tir", text)
    assert e.value.key == "UNLOADED_RADIUS" and e.value.status == "missing key"
    with pytest.raises(rtire.LoadError, match="no such file|cannot open"):
        rtire.Tyre.load(str(tmp_path / "absent.tir"))
    with pytest.raises(rtire.LoadError, match="no such built-in tyre"):
        rtire.Tyre.builtin("nope")
    path = tmp_path / "ok.tir"
    path.write_text(tir_text([]))
    assert rtire.Tyre.load(str(path)).law == "mf"
    assert issubclass(rtire.LoadError, ValueError)


def test_configuration_errors_are_value_errors():
    tyre = rtire.Tyre.builtin("harty_car")
    with pytest.raises(ValueError, match="unknown config key 'transiant'"):
        rtire.Tire(tyre, {"transiant": False})
    with pytest.raises(ValueError, match="dt_s"):
        rtire.Tire(tyre, dt_s=0.0)
    with pytest.raises(ValueError, match="dt_s"):
        rtire.Tire(tyre, dt_s=float("nan"))
    with pytest.raises(ValueError, match="rejected the configuration"):
        rtire.Tire(tyre, {"v_eps_mps": -1.0})
    tire = rtire.Tire(tyre)
    with pytest.raises(ValueError, match="unknown input 'Fz'"):
        tire.step(Fz=3000.0)
    with pytest.raises(ValueError):
        tire.run({"Fz_N": [1.0, 2.0], "kappa": [0.0, 0.1, 0.2]})
    assert tire.time_s == 0.0  # nothing stepped


def run_tool(args):
    return subprocess.run([os.environ["RTIRE_TOOL"]] + args, capture_output=True, text=True)


@pytest.mark.parametrize("manoeuvre", ["step-steer", "brake"])
def test_drive_equals_the_rtire_drive_command(tmp_path, manoeuvre):
    opts = ["--duration", "1.5"]
    tool = run_tool(["drive", "--manoeuvre", manoeuvre, "--out", str(tmp_path / "tool")] + opts)
    assert tool.returncode in (0, 1), tool.stderr
    r = rtire.drive("builtin:small_car", manoeuvre, duration_s=1.5, out=str(tmp_path / "py"))
    csv_tool = (tmp_path / "tool" / (manoeuvre + ".csv")).read_text()
    csv_py = (tmp_path / "py" / (manoeuvre + ".csv")).read_text()
    assert csv_py == csv_tool
    header, *rows = csv_tool.splitlines()
    names = header.split(",")
    assert names == list(r.history)
    assert len(rows) == len(r.history["t_s"])
    for k, name in enumerate(names):
        want = [row.split(",")[k] for row in rows[::50]]
        have = [("%.10g" % v) if name != "health" else str(v) for v in r.history[name][::50]]
        assert have == want, name
    assert (tmp_path / "py" / "summary.md").exists() and (tmp_path / "py" / (manoeuvre + ".svg")).exists()
    assert r.passed == (tool.returncode == 0)


def test_drive_tyre_override_and_errors():
    a = rtire.drive(manoeuvre="step-steer", duration_s=1.0, step_time_s=0.2, front=rtire.Tyre.builtin("linear_car"),
                    rear="builtin:linear_car")
    b = rtire.drive(manoeuvre="step-steer", duration_s=1.0, step_time_s=0.2)
    assert np.max(np.abs(b.history["yaw_rate_radps"])) > 0.01
    assert not np.array_equal(a.history["yaw_rate_radps"], b.history["yaw_rate_radps"])
    with pytest.raises(ValueError, match="unknown manoeuvre"):
        rtire.drive(manoeuvre="loop-the-loop")
    with pytest.raises(ValueError, match="unknown option"):
        rtire.drive(speed=20.0)
    with pytest.raises(rtire.LoadError):
        rtire.drive(vehicle="no/such/vehicle.tir")


def test_rig_run_signs_and_static_load():
    tyre = rtire.Tyre.builtin("harty_car")
    r = rtire.rig(tyre, 2.0, dt_s=1e-3, speed_mps=15.0, mass_kg=400.0, slip_angle_rad=(0.0, 0.05, 0.5, 1.0))
    h = r.history
    assert r.status == "ok" and len(h["t_s"]) == 2000
    assert abs(r.dead_load_N - 400.0 * 9.80665) < 1e-9
    assert abs(h["Fz_N"][-1] - r.dead_load_N) < 0.01 * r.dead_load_N
    assert h["alpha_rad"][-1] > 0.04 and h["Fy_N"][-1] < 0.0  # ISO: alpha > 0 gives F_y < 0
    with pytest.raises(ValueError, match="unknown option"):
        rtire.rig(tyre, 1.0, slip=0.1)


def test_installed_package_imports(tmp_path):
    prefix = tmp_path / "prefix"
    subprocess.run([os.environ["RTIRE_CMAKE"], "--install", os.environ["RTIRE_BUILD_DIR"], "--component", "python",
                    "--prefix", str(prefix)], check=True, capture_output=True)
    site = prefix / "lib" / "python3" / "dist-packages"
    env = dict(os.environ, PYTHONPATH=str(site))
    p = subprocess.run([sys.executable, "-c", "import rtire; print(rtire.__version__); print(rtire.__file__)"],
                       cwd=str(tmp_path), env=env, capture_output=True, text=True, check=True)
    version, path = p.stdout.split()
    with open(os.path.join(SOURCE_DIR, "CMakeLists.txt")) as f:
        assert version == re.search(r"project\(rtire VERSION ([0-9.]+)", f.read()).group(1)
    assert path.startswith(str(site))
    assert (site / "rtire" / "__init__.pyi").exists() and (site / "rtire" / "study.py").exists()
