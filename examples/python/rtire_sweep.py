#!/usr/bin/env python3
"""rtire from Python through the C ABI (ctypes over librtire.so): a slip-angle sweep of the law
at half, once and 1.5 times the file's own nominal load, written as CSV; with python3-matplotlib
installed, also a PNG. Before it, one wheel stands at the loaded radius of the nominal load
(rtire_tyre_geometry, then rtire_tyre_loaded_radius) and a slip-level step from that penetration
gives back the load it carries. A law without a nominal load gets 4000 N.

Usage: rtire_sweep.py [--lib PATH/librtire.so] [--tir FILE|builtin:NAME] [--out DIR]
The library is found from --lib, else $RTIRE_LIB, else the system's loader path (librtire.so.6).
"""
import argparse
import csv
import ctypes
import math
import os
import sys


class Error(ctypes.Structure):
    _fields_ = [("status", ctypes.c_int32), ("line", ctypes.c_int32), ("column", ctypes.c_int32),
                ("reserved", ctypes.c_int32), ("key", ctypes.c_char * 64), ("message", ctypes.c_char * 192)]


class SlipInput(ctypes.Structure):
    """rtire_slip_input: SI units, ISO-W signs, ISO kappa."""
    _fields_ = [(n, ctypes.c_double) for n in ("Fz_N", "kappa", "alpha_rad", "gamma_rad", "phit_1pm", "vx_mps",
                                              "omega_radps", "p_pa", "mu_road", "pen_rate_mps")] + \
               [("omega_given", ctypes.c_bool)]


class Extras(ctypes.Structure):
    _fields_ = [(n, ctypes.c_double) for n in (
        "Re_m", "Rl_m", "rho_m", "contact_length_m", "contact_width_m", "trail_m", "Mzr_Nm", "mu_x", "mu_y",
        "Cx_Npm", "Cy_Npm", "Cz_Npm", "Kxk_N", "Kya_Nprad", "sigma_x_m", "sigma_y_m", "kappa_sat", "alpha_sat_rad")]


class ForceOutput(ctypes.Structure):
    _fields_ = [(n, ctypes.c_double) for n in ("Fx_N", "Fy_N", "Fz_N", "Mx_Nm", "My_Nm", "Mz_Nm")] + \
               [("extras", Extras), ("health", ctypes.c_uint32), ("reserved", ctypes.c_uint32)]


class Geometry(ctypes.Structure):
    """rtire_geometry."""
    _fields_ = [(n, ctypes.c_double) for n in ("R0_m", "width_m", "Kz_Npm", "Cz_Nspm", "Fz_nominal_N")] + \
               [("side", ctypes.c_int32), ("reserved", ctypes.c_int32)]


class SlipLevelInput(ctypes.Structure):
    """rtire_slip_level_input."""
    _fields_ = [("use_penetration", ctypes.c_bool)] + \
               [(n, ctypes.c_double) for n in ("Fz_N", "pen_m", "pen_rate_mps", "kappa", "alpha_rad", "gamma_rad",
                                              "phit_1pm", "vx_mps", "omega_radps", "p_pa", "mu_road")] + \
               [("slip_velocity_given", ctypes.c_bool), ("vsx_mps", ctypes.c_double), ("vsy_mps", ctypes.c_double)]


class Output(ctypes.Structure):
    """rtire_output: the contact wrench, then 35 doubles this example does not read."""
    _fields_ = [("contact", ForceOutput), ("rest", ctypes.c_double * 35), ("health", ctypes.c_uint32),
                ("reserved", ctypes.c_uint32)]


def load_library(path):
    lib = ctypes.CDLL(path or os.environ.get("RTIRE_LIB") or "librtire.so.6")
    lib.rtire_version.restype = ctypes.c_char_p
    lib.rtire_abi_version.restype = ctypes.c_int32
    lib.rtire_status_name.restype = ctypes.c_char_p
    lib.rtire_status_name.argtypes = [ctypes.c_int32]
    lib.rtire_tyre_create.restype = ctypes.c_int32
    lib.rtire_tyre_create.argtypes = [ctypes.c_char_p, ctypes.c_void_p, ctypes.c_double,
                                      ctypes.POINTER(ctypes.c_void_p), ctypes.POINTER(Error)]
    lib.rtire_tyre_destroy.argtypes = [ctypes.c_void_p]
    lib.rtire_tyre_model_name.restype = ctypes.c_char_p
    lib.rtire_tyre_model_name.argtypes = [ctypes.c_void_p]
    lib.rtire_evaluate.restype = ctypes.c_int32
    lib.rtire_evaluate.argtypes = [ctypes.c_void_p, ctypes.POINTER(SlipInput), ctypes.POINTER(ForceOutput)]
    lib.rtire_tyre_geometry.restype = ctypes.c_int32
    lib.rtire_tyre_geometry.argtypes = [ctypes.c_void_p, ctypes.POINTER(Geometry)]
    lib.rtire_tyre_loaded_radius.restype = ctypes.c_int32
    lib.rtire_tyre_loaded_radius.argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.POINTER(ctypes.c_double)]
    lib.rtire_tyre_step_slip.restype = ctypes.c_int32
    lib.rtire_tyre_step_slip.argtypes = [ctypes.c_void_p, ctypes.POINTER(SlipLevelInput), ctypes.POINTER(Output)]
    if lib.rtire_abi_version() != 6:
        sys.exit("rtire_sweep.py: written for RTIRE_ABI_VERSION 6, library has %d" % lib.rtire_abi_version())
    if ctypes.sizeof(Output) != 488 or ctypes.sizeof(SlipLevelInput) != 120 or ctypes.sizeof(Geometry) != 48:
        sys.exit("rtire_sweep.py: ctypes layouts differ from rtire.h (CLayout.SizesAreTheAbiOfThisVersion)")
    return lib


def standing_wheel(lib, tyre):
    """The wheel at the loaded radius of the nominal load: (nominal load, R_l, the load it carries), N, m, N."""
    g = Geometry()
    if lib.rtire_tyre_geometry(tyre, ctypes.byref(g)) != 0:
        return None
    nominal = g.Fz_nominal_N if g.Fz_nominal_N > 0 else 4000.0
    rolling = ForceOutput()  # R_e rolling at 20 m/s, for the spin rate
    rl = ctypes.c_double()
    if lib.rtire_evaluate(tyre, ctypes.byref(SlipInput(Fz_N=nominal, vx_mps=20.0, mu_road=1.0)),
                          ctypes.byref(rolling)) != 0 or \
       lib.rtire_tyre_loaded_radius(tyre, nominal, ctypes.byref(rl)) != 0:
        return None
    step = SlipLevelInput(use_penetration=True, pen_m=g.R0_m - rl.value, vx_mps=20.0,
                          omega_radps=20.0 / rolling.extras.Re_m, mu_road=1.0)
    out = Output()
    if lib.rtire_tyre_step_slip(tyre, ctypes.byref(step), ctypes.byref(out)) != 0:
        return None
    return nominal, rl.value, out.contact.Fz_N


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--lib", help="path of librtire.so")
    ap.add_argument("--tir", default="builtin:mf61_car", help="property file or builtin:NAME")
    ap.add_argument("--out", default="sweep-out", help="output directory")
    args = ap.parse_args()
    lib = load_library(args.lib)

    tyre = ctypes.c_void_p()
    err = Error()
    status = lib.rtire_tyre_create(args.tir.encode(), None, 1e-3, ctypes.byref(tyre), ctypes.byref(err))
    if status != 0:
        print("rtire_sweep.py: %s:%d:%d: %s: %s (%s)" % (args.tir, err.line, err.column,
              lib.rtire_status_name(status).decode(), err.message.decode(), err.key.decode()), file=sys.stderr)
        return 2
    standing = standing_wheel(lib, tyre)
    if standing is None:
        return 1
    nominal, rl, fz_standing = standing
    print("wheel centre at R_l %.4f m, the loaded radius at the nominal load F_z %.1f N: carries F_z %.1f N"
          % (rl, nominal, fz_standing))
    os.makedirs(args.out, exist_ok=True)
    rows = []
    for fz in (0.5 * nominal, nominal, 1.5 * nominal):
        for i in range(-60, 61):
            alpha = math.radians(i * 0.25)
            s = SlipInput(Fz_N=fz, alpha_rad=alpha, vx_mps=20.0, mu_road=1.0)
            f = ForceOutput()
            if lib.rtire_evaluate(tyre, ctypes.byref(s), ctypes.byref(f)) != 0:
                return 1
            rows.append((fz, alpha, f.Fy_N, f.Mz_Nm, f.Mx_Nm, f.health))
    lib.rtire_tyre_destroy(tyre)

    csv_path = os.path.join(args.out, "fy_alpha.csv")
    with open(csv_path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["Fz_N", "alpha_rad", "Fy_N", "Mz_Nm", "Mx_Nm", "health"])
        w.writerows(rows)
    print("rtire %s (%s law): wrote %s (%d rows)" % (lib.rtire_version().decode(), args.tir, csv_path, len(rows)))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("python3-matplotlib not installed: no PNG")
        return 0
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for fz in sorted({r[0] for r in rows}):
        pts = [r for r in rows if r[0] == fz]
        ax.plot([math.degrees(r[1]) for r in pts], [r[2] for r in pts], label="F_z = %.0f N" % fz)
    ax.set_xlabel("slip angle alpha (deg)")
    ax.set_ylabel("lateral force F_y (N), ISO-W")
    ax.set_title("%s: F_y(alpha), steady state, kappa = 0, gamma = 0" % args.tir)
    ax.grid(True)
    ax.legend()
    png_path = os.path.join(args.out, "fy_alpha.png")
    fig.savefig(png_path, dpi=100)
    print("wrote %s" % png_path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
