"""An FMI 2.0 co-simulation master independent of the project's FMI headers and of fmu_check.

Written from the function prototypes of the FMI 2.0 standard (FMI for Model Exchange and
Co-Simulation 2.0, sections 2.1.2 - 2.1.8 and 4.2) with ctypes and the standard library only: it
unzips rtire_tyre.fmu, reads modelDescription.xml, resolves the fmi2 functions from
binaries/<platform>/<modelIdentifier>.so, and on every built-in tyre runs instantiate / setup /
initialisation / 1,000 communication steps / get, set, serialize and deserialize an FMU state /
terminate. The outputs are compared bit for bit with the C ABI's (tests/fmu/capi_driver.c, which
steps the same inputs through rtire.h as the FMU's defaults do).

Environment: RTIRE_FMU (the .fmu), RTIRE_CAPI_DRIVER (the capi_driver executable).
Run by ctest (fmu_independent_importer, gcc preset) with pytest.
"""
import ctypes
import math
import os
import platform
import struct
import subprocess
import tempfile
import xml.etree.ElementTree as ET
import zipfile

import pytest

# ---- FMI 2.0 types (fmi2TypesPlatform.h of the standard, "default" platform) -------------------
fmi2Component = ctypes.c_void_p
fmi2ComponentEnvironment = ctypes.c_void_p
fmi2FMUstate = ctypes.c_void_p
fmi2ValueReference = ctypes.c_uint
fmi2Real = ctypes.c_double
fmi2Integer = ctypes.c_int
fmi2Boolean = ctypes.c_int
fmi2String = ctypes.c_char_p
fmi2Byte = ctypes.c_char
fmi2Status = ctypes.c_int  # fmi2OK 0, fmi2Warning 1, fmi2Discard 2, fmi2Error 3, fmi2Fatal 4
fmi2OK = 0
fmi2CoSimulation = 1  # fmi2Type: fmi2ModelExchange 0, fmi2CoSimulation 1
fmi2True, fmi2False = 1, 0

# The logger is variadic in the standard; ctypes callbacks take the five fixed arguments (the
# message's format arguments are ignored: the message is kept as the FMU formats it).
fmi2CallbackLogger = ctypes.CFUNCTYPE(None, fmi2ComponentEnvironment, fmi2String, fmi2Status,
                                      fmi2String, fmi2String)
fmi2CallbackAllocateMemory = ctypes.CFUNCTYPE(ctypes.c_void_p, ctypes.c_size_t, ctypes.c_size_t)
fmi2CallbackFreeMemory = ctypes.CFUNCTYPE(None, ctypes.c_void_p)
fmi2StepFinished = ctypes.CFUNCTYPE(None, fmi2ComponentEnvironment, fmi2Status)


class fmi2CallbackFunctions(ctypes.Structure):
    _fields_ = [("logger", fmi2CallbackLogger),
                ("allocateMemory", fmi2CallbackAllocateMemory),
                ("freeMemory", fmi2CallbackFreeMemory),
                ("stepFinished", fmi2StepFinished),
                ("componentEnvironment", fmi2ComponentEnvironment)]


P = ctypes.POINTER
# name: (restype, argtypes), from the standard's prototypes.
PROTOTYPES = {
    "fmi2GetTypesPlatform": (ctypes.c_char_p, []),
    "fmi2GetVersion": (ctypes.c_char_p, []),
    "fmi2Instantiate": (fmi2Component, [fmi2String, ctypes.c_int, fmi2String, fmi2String,
                                        P(fmi2CallbackFunctions), fmi2Boolean, fmi2Boolean]),
    "fmi2FreeInstance": (None, [fmi2Component]),
    "fmi2SetupExperiment": (fmi2Status, [fmi2Component, fmi2Boolean, fmi2Real, fmi2Real,
                                         fmi2Boolean, fmi2Real]),
    "fmi2EnterInitializationMode": (fmi2Status, [fmi2Component]),
    "fmi2ExitInitializationMode": (fmi2Status, [fmi2Component]),
    "fmi2Terminate": (fmi2Status, [fmi2Component]),
    "fmi2GetReal": (fmi2Status, [fmi2Component, P(fmi2ValueReference), ctypes.c_size_t, P(fmi2Real)]),
    "fmi2GetInteger": (fmi2Status, [fmi2Component, P(fmi2ValueReference), ctypes.c_size_t,
                                    P(fmi2Integer)]),
    "fmi2GetBoolean": (fmi2Status, [fmi2Component, P(fmi2ValueReference), ctypes.c_size_t,
                                    P(fmi2Boolean)]),
    "fmi2SetReal": (fmi2Status, [fmi2Component, P(fmi2ValueReference), ctypes.c_size_t, P(fmi2Real)]),
    "fmi2SetString": (fmi2Status, [fmi2Component, P(fmi2ValueReference), ctypes.c_size_t,
                                   P(fmi2String)]),
    "fmi2GetFMUstate": (fmi2Status, [fmi2Component, P(fmi2FMUstate)]),
    "fmi2SetFMUstate": (fmi2Status, [fmi2Component, fmi2FMUstate]),
    "fmi2FreeFMUstate": (fmi2Status, [fmi2Component, P(fmi2FMUstate)]),
    "fmi2SerializedFMUstateSize": (fmi2Status, [fmi2Component, fmi2FMUstate, P(ctypes.c_size_t)]),
    "fmi2SerializeFMUstate": (fmi2Status, [fmi2Component, fmi2FMUstate, P(fmi2Byte), ctypes.c_size_t]),
    "fmi2DeSerializeFMUstate": (fmi2Status, [fmi2Component, P(fmi2Byte), ctypes.c_size_t,
                                             P(fmi2FMUstate)]),
    "fmi2DoStep": (fmi2Status, [fmi2Component, fmi2Real, fmi2Real, fmi2Boolean]),
}

INPUTS = ["pos[1]", "pos[2]", "pos[3]", "vel[1]", "vel[2]", "vel[3]"] + \
         ["R_EC[%d]" % i for i in range(1, 10)] + ["angvel[1]", "angvel[2]", "angvel[3]", "omega"]
OUTPUTS = ["F[1]", "F[2]", "F[3]", "M[1]", "M[2]", "M[3]", "Fx", "Fy", "Fz", "Mx", "My", "Mz",
           "kappa", "alpha", "gamma", "Rl", "Re"]
FIXED_STEP_S = 0.001   # the FMU's default fixed_step (modelDescription start value, checked)
STEPS_PER_CALL = 10
COMM_STEP_S = STEPS_PER_CALL * FIXED_STEP_S
N_STEPS = 1000
K_SAVE = 500
N_REPLAY = 100


def manoeuvre(t_s, z_m):
    """The wheel-centre inputs at t_s: roll at 12 m/s, steer 0.04 rad/s from 1 s, brake at
    kappa = -0.06 from 3 s with 5 m/s^2 to a stop (standing still to the end)."""
    v0_mps, decel_mps2, R_m = 12.0, 5.0, 0.3
    t_stop_s = 3.0 + v0_mps / decel_mps2
    tb_s = max(0.0, min(t_s, t_stop_s) - 3.0)
    x_m = v0_mps * min(t_s, 3.0) + v0_mps * tb_s - 0.5 * decel_mps2 * tb_s * tb_s
    v_mps = v0_mps - decel_mps2 * tb_s if t_s < t_stop_s else 0.0
    delta_rad = 0.04 * min(max(t_s - 1.0, 0.0), 1.0)
    rate_radps = 0.04 if 1.0 <= t_s < 2.0 else 0.0
    slip = -0.06 if 3.0 <= t_s < t_stop_s else 0.0
    c, s = math.cos(delta_rad), math.sin(delta_rad)
    return [x_m, 0.0, z_m, v_mps, 0.0, 0.0, c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0,
            0.0, 0.0, rate_radps, v_mps * (1.0 + slip) / R_m]


class Fmu:
    """The unzipped FMU: model description and resolved functions."""

    def __init__(self, path, work):
        with zipfile.ZipFile(path) as z:
            z.extractall(work)
        root = ET.parse(os.path.join(work, "modelDescription.xml")).getroot()
        assert root.tag == "fmiModelDescription" and root.get("fmiVersion") == "2.0"
        self.guid = root.get("guid").encode()
        cs = root.find("CoSimulation")
        assert cs is not None, "no CoSimulation element"
        assert cs.get("canGetAndSetFMUstate") == "true" and cs.get("canSerializeFMUstate") == "true"
        self.identifier = cs.get("modelIdentifier")
        self.vr, self.start = {}, {}
        for v in root.find("ModelVariables").findall("ScalarVariable"):
            self.vr[v.get("name")] = int(v.get("valueReference"))
            typed = list(v)[0]
            if typed.get("start") is not None:
                self.start[v.get("name")] = typed.get("start")
        machine = platform.machine()
        folder = "linux64" if machine in ("x86_64", "AMD64") else machine + "-linux"
        self.lib = ctypes.CDLL(os.path.join(work, "binaries", folder, self.identifier + ".so"))
        for name, (restype, argtypes) in PROTOTYPES.items():
            f = getattr(self.lib, name)
            f.restype, f.argtypes = restype, argtypes
            setattr(self, name[4:], f)
        self.resources = ("file://" + os.path.join(work, "resources")).encode()
        self.log = []
        self.live = {}
        self.allocations = 0
        self._callbacks_keepalive = (
            fmi2CallbackLogger(self._logger), fmi2CallbackAllocateMemory(self._allocate),
            fmi2CallbackFreeMemory(self._free), fmi2StepFinished())
        self.callbacks = fmi2CallbackFunctions(*self._callbacks_keepalive, None)

    def _logger(self, env, name, status, category, message):
        self.log.append("%s: %s" % ((category or b"").decode(), (message or b"").decode()))

    def _allocate(self, n, size):
        buf = ctypes.create_string_buffer(max(1, n * size))  # zeroed, as calloc
        addr = ctypes.addressof(buf)
        self.live[addr] = buf
        self.allocations += 1
        return addr

    def _free(self, p):
        if p:
            self.live.pop(p, None)

    def vrs(self, names):
        return (fmi2ValueReference * len(names))(*[self.vr[n] for n in names])


def ok(status, what, fmu):
    assert status == fmi2OK, "%s: status %d; log: %s" % (what, status, fmu.log[-3:])


class Run:
    """One instance on one tyre, stepped through the manoeuvre."""

    def __init__(self, fmu, tir, strings=None):
        """strings: further string parameters by name (road_file, contact)."""
        self.fmu = fmu
        self.c = fmu.Instantiate(b"independent", fmi2CoSimulation, fmu.guid, fmu.resources,
                                 ctypes.byref(fmu.callbacks), fmi2False, fmi2False)
        assert self.c, "fmi2Instantiate returned NULL: %s" % fmu.log[-3:]
        ok(fmu.SetupExperiment(self.c, fmi2False, 0.0, 0.0, fmi2False, 0.0), "setupExperiment", fmu)
        ok(fmu.EnterInitializationMode(self.c), "enterInitializationMode", fmu)
        for name, text in [("tir", tir)] + sorted((strings or {}).items()):
            value = (fmi2String * 1)(text.encode())
            ok(fmu.SetString(self.c, fmu.vrs([name]), 1, value), "setString " + name, fmu)
        ok(fmu.ExitInitializationMode(self.c), "exitInitializationMode", fmu)
        z = (fmi2Real * 1)()
        ok(fmu.GetReal(self.c, fmu.vrs(["pos[3]"]), 1, z), "getReal pos[3]", fmu)
        self.z_m = z[0]
        self.in_vr, self.out_vr = fmu.vrs(INPUTS), fmu.vrs(OUTPUTS)
        self.health_vr, self.rejected_vr = fmu.vrs(["health"]), fmu.vrs(["rejected"])

    def step(self, k):
        """Communication step k: inputs set, fmi2DoStep, outputs read; (inputs, outputs)."""
        fmu = self.fmu
        inputs = manoeuvre(k * COMM_STEP_S, self.z_m)
        ok(fmu.SetReal(self.c, self.in_vr, len(INPUTS), (fmi2Real * len(INPUTS))(*inputs)),
           "setReal inputs", fmu)
        ok(fmu.DoStep(self.c, k * COMM_STEP_S, COMM_STEP_S, fmi2True), "doStep %d" % k, fmu)
        out = (fmi2Real * len(OUTPUTS))()
        ok(fmu.GetReal(self.c, self.out_vr, len(OUTPUTS), out), "getReal outputs", fmu)
        health = (fmi2Integer * 1)()
        rejected = (fmi2Boolean * 1)()
        ok(fmu.GetInteger(self.c, self.health_vr, 1, health), "getInteger health", fmu)
        ok(fmu.GetBoolean(self.c, self.rejected_vr, 1, rejected), "getBoolean rejected", fmu)
        return inputs, struct.pack("<%ddii" % len(OUTPUTS), *out, health[0], 1 if rejected[0] else 0)


def c_abi_outputs(driver, tir, inputs, rigid_ring="as_model"):
    """The C ABI's outputs for the records of inputs (capi_driver, rtire_config.ring as the FMU's
    rigid_ring), one bytes record each."""
    stdin = b"".join(struct.pack("=%dd" % len(r), *r) for r in inputs)
    res = subprocess.run([driver, tir, repr(FIXED_STEP_S), str(STEPS_PER_CALL), rigid_ring], input=stdin,
                         capture_output=True, check=True)
    size = 8 * len(OUTPUTS) + 8
    assert len(res.stdout) == size * len(inputs)
    # Native order from the driver; the FMU side was packed little-endian: repack to compare.
    records = []
    for i in range(len(inputs)):
        values = struct.unpack("=%ddii" % len(OUTPUTS), res.stdout[i * size:(i + 1) * size])
        records.append(struct.pack("<%ddii" % len(OUTPUTS), *values))
    return records


def first_difference(a, b):
    for i, (x, y) in enumerate(zip(a, b)):
        if x != y:
            return i
    return -1 if len(a) == len(b) else min(len(a), len(b))


@pytest.fixture(scope="module")
def fmu():
    with tempfile.TemporaryDirectory() as work:
        yield Fmu(os.environ["RTIRE_FMU"], work)


def builtin_tyres():
    out = subprocess.run([os.environ["RTIRE_CAPI_DRIVER"], "--list"], capture_output=True,
                         check=True, text=True).stdout.split()
    assert len(out) >= 8, out
    return out


def test_model_description_and_version(fmu):
    assert fmu.GetVersion() == b"2.0"
    assert fmu.GetTypesPlatform() == b"default"
    assert fmu.identifier == "rtire_tyre"
    assert float(fmu.start["fixed_step"]) == FIXED_STEP_S
    for name in INPUTS + OUTPUTS + ["tir", "health", "rejected", "road_file", "contact", "rigid_ring"]:
        assert name in fmu.vr, name
    assert fmu.start["road_file"] == "" and fmu.start["contact"] == "point"
    assert fmu.start["rigid_ring"] == "as_model"


@pytest.mark.parametrize("tyre", builtin_tyres())
def test_every_builtin_equals_the_c_abi_bit_for_bit(fmu, tyre):
    run_equals_the_c_abi_and_replays(fmu, "builtin:" + tyre)


def run_equals_the_c_abi_and_replays(fmu, tir, rigid_ring=None):
    """The manoeuvre through the FMU (rigid_ring set when given) equals the C ABI's bit for bit;
    an FMU state saved mid-run, set again and serialized into a second instance, replays the
    next steps bit for bit. Returns the outputs."""
    strings = {"rigid_ring": rigid_ring} if rigid_ring else None
    run = Run(fmu, tir, strings)
    inputs, got = [], []
    state = fmi2FMUstate()
    for k in range(N_STEPS):
        i, o = run.step(k)
        inputs.append(i)
        got.append(o)
        if k == K_SAVE - 1:
            ok(fmu.GetFMUstate(run.c, ctypes.byref(state)), "getFMUstate", fmu)
    ref = c_abi_outputs(os.environ["RTIRE_CAPI_DRIVER"], tir, inputs, rigid_ring or "as_model")
    assert first_difference(got, ref) == -1, \
        "%s: first communication step differing from the C ABI: %d" % (tir, first_difference(got, ref))
    fz = struct.unpack("<%ddii" % len(OUTPUTS), got[K_SAVE])[8]
    assert fz > 0.0, "%s: no load at step %d" % (tir, K_SAVE)

    # Set the state saved after step K_SAVE - 1: the next steps replay bit for bit.
    ok(fmu.SetFMUstate(run.c, state), "setFMUstate", fmu)
    replay = [run.step(k)[1] for k in range(K_SAVE, K_SAVE + N_REPLAY)]
    assert replay == got[K_SAVE:K_SAVE + N_REPLAY], "%s: replay from the FMU state differs" % tir

    # Serialize, free, deserialize into a second instance: the same replay.
    size = ctypes.c_size_t()
    ok(fmu.SerializedFMUstateSize(run.c, state, ctypes.byref(size)), "serializedFMUstateSize", fmu)
    buf = (fmi2Byte * size.value)()
    ok(fmu.SerializeFMUstate(run.c, state, buf, size.value), "serializeFMUstate", fmu)
    ok(fmu.FreeFMUstate(run.c, ctypes.byref(state)), "freeFMUstate", fmu)
    assert not state.value, "fmi2FreeFMUstate sets the state to NULL"
    other = Run(fmu, tir, strings)
    restored = fmi2FMUstate()
    ok(fmu.DeSerializeFMUstate(other.c, buf, size.value, ctypes.byref(restored)),
       "deSerializeFMUstate", fmu)
    ok(fmu.SetFMUstate(other.c, restored), "setFMUstate (deserialized)", fmu)
    replay = [other.step(k)[1] for k in range(K_SAVE, K_SAVE + N_REPLAY)]
    assert replay == got[K_SAVE:K_SAVE + N_REPLAY], "%s: replay from the serialized state differs" % tir
    ok(fmu.FreeFMUstate(other.c, ctypes.byref(restored)), "freeFMUstate", fmu)

    for r in (run, other):
        ok(fmu.Terminate(r.c), "terminate", fmu)
        fmu.FreeInstance(r.c)
    assert not fmu.live, "%s: %d blocks not returned to freeMemory" % (tir, len(fmu.live))
    return got


def failed_init(fmu, strings):
    """Initialisation with the string parameters `strings` fails; the last log line."""
    c = fmu.Instantiate(b"bad", fmi2CoSimulation, fmu.guid, fmu.resources, ctypes.byref(fmu.callbacks),
                        fmi2False, fmi2False)
    ok(fmu.SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), "setupExperiment", fmu)
    ok(fmu.EnterInitializationMode(c), "enterInitializationMode", fmu)
    for name, text in sorted(strings.items()):
        ok(fmu.SetString(c, fmu.vrs([name]), 1, (fmi2String * 1)(text.encode())), "setString", fmu)
    assert fmu.ExitInitializationMode(c) != fmi2OK, strings
    fmu.FreeInstance(c)
    return fmu.log[-1]


def test_rigid_ring_reaches_the_tyre_and_its_state(fmu):
    """GIVEN swift_car (USE_MODE 434) with rigid_ring off and on, and mf61_car with rigid_ring on
    (its MF file's placeholder structure) WHEN each runs the manoeuvre THEN each equals the C ABI
    with rtire_config.ring set so bit for bit, its FMU state (the belt's states in the tyre's
    blob) replays bit for bit after set and after serialize/deserialize, and swift_car's ring and
    relaxation runs differ; an unknown rigid_ring, or on for a law without [STRUCTURAL] keys
    (linear_car), fails initialisation naming it."""
    relax = run_equals_the_c_abi_and_replays(fmu, "builtin:swift_car", "off")
    ring = run_equals_the_c_abi_and_replays(fmu, "builtin:swift_car", "on")
    assert first_difference(relax, ring) >= 0, "rigid_ring on and off gave the same run"
    run_equals_the_c_abi_and_replays(fmu, "builtin:mf61_car", "on")
    assert "rigid_ring" in failed_init(fmu, {"rigid_ring": "bogus"})
    assert "ring_structure" in failed_init(fmu, {"tir": "builtin:linear_car", "rigid_ring": "on"})
    assert not fmu.live, "%d blocks not returned to freeMemory" % len(fmu.live)


@pytest.fixture(scope="module")
def cleat_road():
    """A 10 mm x 50 mm cleat at x = 5 m on a 60 m road (rtire road make), as a .crg file."""
    with tempfile.TemporaryDirectory() as work:
        path = os.path.join(work, "cleat.crg")
        subprocess.run([os.environ["RTIRE_TOOL"], "road", "make", "cleat", "--length", "60", "--width", "3",
                        "--du", "0.005", "--dv", "0.1", "--position", "5", "--height", "0.01",
                        "--obstacle-length", "0.05", "-o", path], check=True, capture_output=True)
        yield path


def test_road_file_with_point_and_envelope_contact(fmu, cleat_road):
    """GIVEN mf61_car on the cleat road file WHEN the manoeuvre rolls it over the cleat (12 m/s,
    at 0.42 s) with contact point and envelope THEN every step is accepted and finite, the
    cleat raises F_z above its level before, and the envelope's F_z peak is below the point
    contact's; a missing road file or an unknown contact fails initialisation, naming it."""
    peak = {}
    for contact in ("point", "envelope"):
        run = Run(fmu, "builtin:mf61_car", {"road_file": cleat_road, "contact": contact})
        fz = []
        for k in range(150):
            _, o = run.step(k)
            values = struct.unpack("<%ddii" % len(OUTPUTS), o)
            assert all(math.isfinite(v) for v in values[:len(OUTPUTS)]), (contact, k)
            assert values[-1] == 0, "%s: step %d rejected" % (contact, k)
            fz.append(values[8])
        before = fz[int(0.3 / COMM_STEP_S)]
        peak[contact] = max(fz[int(0.35 / COMM_STEP_S):int(0.5 / COMM_STEP_S)])
        assert peak[contact] > before + 200.0, (contact, before, peak[contact])
        ok(fmu.Terminate(run.c), "terminate", fmu)
        fmu.FreeInstance(run.c)
    assert peak["envelope"] < peak["point"], peak
    for strings, word in (({"road_file": cleat_road + ".missing"}, "road_file"),
                          ({"road_file": cleat_road, "contact": "bogus"}, "contact")):
        last = failed_init(fmu, strings)
        assert word in last, last
    assert not fmu.live, "%d blocks not returned to freeMemory" % len(fmu.live)


def test_builtin_road_file_is_the_tools_builtin_road(fmu):
    """GIVEN road_file = builtin:cleat_10x50 (resources/cleat_10x50.crg in the FMU) and the same
    road written by `rtire road make builtin:cleat_10x50` WHEN mf61_car runs the manoeuvre over
    each with the envelope THEN every communication step's outputs are the same bits."""
    with tempfile.TemporaryDirectory() as work:
        path = os.path.join(work, "cleat.crg")
        subprocess.run([os.environ["RTIRE_TOOL"], "road", "make", "builtin:cleat_10x50", "-o", path], check=True,
                       capture_output=True)
        runs = []
        for road in ("builtin:cleat_10x50", path):
            run = Run(fmu, "builtin:mf61_car", {"road_file": road, "contact": "envelope"})
            runs.append([run.step(k)[1] for k in range(100)])
            ok(fmu.Terminate(run.c), "terminate", fmu)
            fmu.FreeInstance(run.c)
        assert runs[0] == runs[1], "first differing step %d" % first_difference(runs[0], runs[1])
