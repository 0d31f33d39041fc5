#!/usr/bin/env python3
"""Tyre.evaluate over 10^6 points against the C++ loop over the same points (docs/python.md):
MF 6.1 and Harty, in one run and one process (the C++ loop is bench/evaluate_loop.cpp, loaded
with ctypes), passes alternating so both see the same machine load; the best pass of each. Both
write into arrays allocated once (Tyre.evaluate(out=...) on the Python side), so the figure is
the binding's cost, not the allocator's; a pass returning new arrays is timed too. Every pass's
outputs are compared bit for bit with the C++ loop's. Exit 0 when the worst ratio is at most
1.2 (or with --bits-only), 1 above, 3 if the outputs differ.

Usage: python_evaluate.py --build BUILD [--points N] [--repeats R] [--tyres mf61_car,harty_car]
(BUILD/python is put on sys.path; BUILD/bench/libevaluate_loop.so is the C++ loop).
"""
import argparse
import ctypes
import os
import sys
import time

import numpy as np


def points(n, seed=1):
    """F_z, kappa, alpha, gamma, v_x, omega (unused), p, phi_t, mu_road: a seeded uniform sample."""
    rng = np.random.Generator(np.random.PCG64(seed))
    return [rng.uniform(0.0, 8000.0, n), rng.uniform(-0.3, 0.3, n), rng.uniform(-0.25, 0.25, n),
            rng.uniform(-0.05, 0.05, n), rng.uniform(5.0, 40.0, n), np.zeros(n), np.zeros(n), np.zeros(n),
            np.ones(n)]


OUT = ("Fx_N", "Fy_N", "Fz_N", "Mx_Nm", "My_Nm", "Mz_Nm", "Re_m", "Rl_m")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", required=True)
    ap.add_argument("--points", type=int, default=1_000_000)
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--tyres", default="mf61_car,harty_car")
    ap.add_argument("--bits-only", action="store_true", help="exit 0 whatever the ratio (the smoke test)")
    args = ap.parse_args()
    sys.path.insert(0, os.path.join(args.build, "python"))
    import rtire
    lib = ctypes.CDLL(os.path.join(args.build, "bench", "libevaluate_loop.so"))
    lib.rtire_bench_model_size.restype = ctypes.c_size_t
    lib.rtire_bench_evaluate.restype = ctypes.c_double
    lib.rtire_bench_evaluate.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_void_p), ctypes.c_size_t,
                                         ctypes.c_void_p, ctypes.c_void_p]
    n = args.points
    cols = points(n)
    col_ptrs = (ctypes.c_void_p * 9)(*[c.ctypes.data for c in cols])
    cpp_out = np.empty(8 * n)
    cpp_health = np.empty(n, dtype=np.uint32)
    print("rtire %s: Tyre.evaluate vs the C++ loop, %d points, best of %d alternating passes" % (
        rtire.__version__, n, args.repeats))
    worst = 0.0
    for name in args.tyres.split(","):
        tyre = rtire.Tyre.builtin(name)
        model = ctypes.create_string_buffer(lib.rtire_bench_model_size())
        if lib.rtire_bench_load(name.encode(), model) != 0:
            print("%s: the C++ loop cannot load it" % name)
            return 2
        call = dict(gamma=cols[3], vx=cols[4], p=cols[6], phit=cols[7], mu=cols[8])
        out = tyre.evaluate(cols[0], cols[1], cols[2], **call)
        best = {"python": np.inf, "python_new": np.inf, "cpp": np.inf}
        for _ in range(args.repeats):
            t0 = time.perf_counter()
            out = tyre.evaluate(cols[0], cols[1], cols[2], out=out, **call)
            best["python"] = min(best["python"], time.perf_counter() - t0)
            best["cpp"] = min(best["cpp"], lib.rtire_bench_evaluate(model, col_ptrs, n, cpp_out.ctypes.data,
                                                                    cpp_health.ctypes.data))
            t0 = time.perf_counter()
            fresh = tyre.evaluate(cols[0], cols[1], cols[2], **call)
            best["python_new"] = min(best["python_new"], time.perf_counter() - t0)
            for o in (out, fresh):
                if not (np.array_equal(np.concatenate([o[k] for k in OUT]).view(np.uint64), cpp_out.view(np.uint64))
                        and np.array_equal(o["health"], cpp_health)):
                    print("%s: the outputs differ from the C++ loop's" % name)
                    return 3
        ns = {k: v * 1e9 / n for k, v in best.items()}
        ratio = ns["python"] / ns["cpp"]
        worst = max(worst, ratio)
        print("  %-10s (%-5s) C++ %.1f ns/point; Tyre.evaluate(out=) %.1f ns/point, ratio %.3f; new arrays %.1f "
              "ns/point, ratio %.3f; same output bits" % (name, tyre.law, ns["cpp"], ns["python"], ratio,
                                                          ns["python_new"], ns["python_new"] / ns["cpp"]))
    print("worst ratio (out=) %.3f (target <= 1.2)" % worst)
    return 0 if worst <= 1.2 or args.bits_only else 1


if __name__ == "__main__":
    sys.exit(main())
