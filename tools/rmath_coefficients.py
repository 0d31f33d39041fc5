#!/usr/bin/env python3
"""Regenerates the polynomial coefficients and constants of core/src/rmath.cpp.

Chebyshev fits (mpmath.chebyfit, 120-bit arithmetic) of the reduced kernels, printed as hex
floats (highest degree first, as the Horner loops in rmath.cpp use them). 'eff' is the fit error's
effect on the result, relative; the smallest degree with eff < 2e-17 (0.2 ulp) is chosen.
Needs python3-mpmath (Debian package).
"""
import mpmath as mp

mp.mp.prec = 120


def fit(name, f, a, b, scale, target=2e-17):
    for n in range(2, 16):
        c, err = mp.chebyfit(f, [a, b], n, error=True)
        if err * scale < target:
            print(f"{name}: {n} coefficients, fit error {mp.nstr(err, 3)}, eff {mp.nstr(err * scale, 3)}")
            print("  " + ", ".join(float(x).hex() for x in c))
            return
    print(name, "no fit below the target")


half_ln2 = mp.log(2) / 2
fit("expm1: (e^r - 1 - r)/r^2, |r| <= ln2/2", lambda r: (mp.expm1(r) - r) / r**2 if r != 0 else mp.mpf(1) / 2,
    -half_ln2, half_ln2, 0.35)
q = (mp.pi / 4) ** 2
fit("sin: (sin(r)/r - 1)/r^2 in z = r^2, |r| <= pi/4",
    lambda z: (mp.sin(mp.sqrt(z)) / mp.sqrt(z) - 1) / z if z != 0 else -mp.mpf(1) / 6, 0, q, q)
fit("cos: (cos r - 1 + r^2/2)/r^4 in z = r^2, |r| <= pi/4",
    lambda z: (mp.cos(mp.sqrt(z)) - 1 + z / 2) / z**2 if z != 0 else mp.mpf(1) / 24, 0, q, q * q / 0.7)
u2 = mp.mpf(1) / 16**2 * 1.0001
fit("atan: (atan(u)/u - 1)/u^2 in z = u^2, |u| <= 1/16",
    lambda z: (mp.atan(mp.sqrt(z)) / mp.sqrt(z) - 1) / z if z != 0 else -mp.mpf(1) / 3, 0, u2, u2)
s2 = ((mp.sqrt(2) - 1) / (mp.sqrt(2) + 1)) ** 2 * 1.0001
fit("log: (atanh(s)/s - 1)/s^2 in z = s^2, |s| <= 3 - 2 sqrt 2",
    lambda z: (mp.atanh(mp.sqrt(z)) / mp.sqrt(z) - 1) / z if z != 0 else mp.mpf(1) / 3, 0, s2, s2)


def tan_pade():
    """tan r = r P(z)/Q(z), z = r^2, |r| <= pi/4: the [4/4] Pade approximant of tan(r)/r in z.
    Prints P and Q (highest degree first, the order of rmath_inline.h's Horner steps) and the
    error of the rounded coefficients over [0, (pi/4)^2]."""
    tc = mp.taylor(mp.tan, 0, 21)
    p, q = mp.pade([tc[2 * k + 1] for k in range(10)], 4, 4)
    pd, qd = [float(x) for x in p], [float(x) for x in q]
    z_max = (mp.pi / 4) ** 2

    def rel_err(z):
        num = mp.polyval([mp.mpf(a) for a in reversed(pd)], z)
        den = mp.polyval([mp.mpf(a) for a in reversed(qd)], z)
        return abs(num / den / (mp.tan(mp.sqrt(z)) / mp.sqrt(z)) - 1)

    err = max(rel_err(z) for z in mp.linspace(mp.mpf(1e-30), z_max, 2000))
    print(f"tan: [4/4] Pade in z, rounded-coefficient error {mp.nstr(err, 3)}")
    print("  P: " + ", ".join(x.hex() for x in reversed(pd)))
    print("  Q: " + ", ".join(x.hex() for x in reversed(qd)))


tan_pade()


def split(v, bits):
    e = mp.floor(mp.log(abs(v), 2))
    scale = mp.mpf(2) ** (bits - 1 - e)
    return mp.floor(v * scale) / scale


pio2 = mp.pi / 2
p1 = split(pio2, 33)
p2 = split(pio2 - p1, 33)
print("pi/2 in three parts:", float(p1).hex(), float(p2).hex(), float(pio2 - p1 - p2).hex())
l1 = split(mp.log(2), 32)
print("ln 2 in two parts:", float(l1).hex(), float(mp.log(2) - l1).hex())
print("atan(i/8):", ", ".join(float(mp.atan(mp.mpf(i) / 8)).hex() for i in range(9)))
