#!/usr/bin/env python3
"""rtire's Python module: a tyre's steady-state curves in two calls of Tyre.evaluate (numpy
broadcasting: loads down a column, slips along a row), written as CSV; with python3-matplotlib
installed, also a PNG.

Usage: curves.py [--tir FILE|builtin:NAME] [--out DIR]    (PYTHONPATH: the rtire package's directory)
"""
import argparse
import os
import sys

import numpy as np

import rtire


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tir", default="builtin:mf61_car", help="property file or builtin:NAME")
    ap.add_argument("--out", default="curves-out", help="output directory")
    args = ap.parse_args()
    try:
        tyre = rtire.Tyre.builtin(args.tir[8:]) if args.tir.startswith("builtin:") else rtire.Tyre.load(args.tir)
    except rtire.LoadError as e:  # names the key, line and column
        print("curves.py: %s" % e, file=sys.stderr)
        return 2
    loads_N = np.array([[2000.0], [4000.0], [6000.0]])       # (3, 1): one row per load
    alpha_rad = np.radians(np.linspace(-15.0, 15.0, 301))    # (301,)
    kappa = np.linspace(-0.3, 0.3, 301)
    lateral = tyre.evaluate(loads_N, 0.0, alpha_rad, vx=20.0)    # (3, 301) arrays
    longitudinal = tyre.evaluate(loads_N, kappa, 0.0, vx=20.0)
    os.makedirs(args.out, exist_ok=True)
    path = os.path.join(args.out, "curves.csv")
    with open(path, "w") as f:
        f.write("Fz_N,alpha_rad,Fy_N,Mz_Nm,kappa,Fx_N\n")
        for i, fz in enumerate(loads_N[:, 0]):
            for j in range(alpha_rad.size):
                f.write("%r,%r,%r,%r,%r,%r\n" % (fz, alpha_rad[j], lateral["Fy_N"][i, j], lateral["Mz_Nm"][i, j],
                                                 kappa[j], longitudinal["Fx_N"][i, j]))
    print("curves.py: %s (%s law), %d points in 2 calls; wrote %s" % (tyre.name, tyre.law, 2 * lateral["Fy_N"].size,
                                                                      path))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("curves.py: python3-matplotlib not installed, no PNG")
        return 0
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
    for i, fz in enumerate(loads_N[:, 0]):
        ax1.plot(np.degrees(alpha_rad), lateral["Fy_N"][i], label="F_z = %g N" % fz)
        ax2.plot(kappa, longitudinal["Fx_N"][i], label="F_z = %g N" % fz)
    ax1.set(xlabel="slip angle alpha (deg)", ylabel="F_y (N, ISO-W: > 0 left)", title=tyre.name)
    ax2.set(xlabel="longitudinal slip kappa (-)", ylabel="F_x (N)", title=tyre.name)
    for ax in (ax1, ax2):
        ax.grid(True)
        ax.legend()
    png = os.path.join(args.out, "curves.png")
    fig.tight_layout()
    fig.savefig(png, dpi=100)
    print("curves.py: wrote %s" % png)
    return 0


if __name__ == "__main__":
    sys.exit(main())
