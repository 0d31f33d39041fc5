// The closed-form solution of the linear single-track equations (derived here, for the tests):
// state x = [v_y, r], input delta, axle cornering stiffnesses C_f, C_r > 0 (F_y = -C alpha),
//   dx/dt = A x + B delta,
//   A = [ -(C_f + C_r)/(m V)          -V - (a C_f - b C_r)/(m V)   ]    B = [ C_f / m      ]
//       [ -(a C_f - b C_r)/(I V)      -(a^2 C_f + b^2 C_r)/(I V)   ]        [ a C_f / I_zz ]
// Step response from rest: x(t) = (I - e^{A t}) x_ss, x_ss = -A^{-1} B delta, with e^{A t} by
// Cayley-Hamilton (complex pair sigma +- i omega_d, or two real roots).
#pragma once

#include <cmath>

namespace rtire::test {

struct LinearBicycle {
  double m, izz, a, b, Cf, Cr, V;

  double A11() const { return -(Cf + Cr) / (m * V); }
  double A12() const { return -V - (a * Cf - b * Cr) / (m * V); }
  double A21() const { return -(a * Cf - b * Cr) / (izz * V); }
  double A22() const { return -(a * a * Cf + b * b * Cr) / (izz * V); }
  double B1() const { return Cf / m; }
  double B2() const { return a * Cf / izz; }
  double trace() const { return A11() + A22(); }
  double det() const { return A11() * A22() - A12() * A21(); }
  double omega_n() const { return std::sqrt(det()); }
  double zeta() const { return -trace() / (2 * omega_n()); }
  /// Understeer gradient K = m/L (b/C_f - a/C_r), s^2/m (rad per m/s^2).
  double K() const { return m / (a + b) * (b / Cf - a / Cr); }
  /// Steady yaw-rate gain r/delta = V / (L + K V^2), 1/s.
  double yaw_gain() const { return V / (a + b + K() * V * V); }
  /// Steady state [v_y, r] for delta.
  void Steady(double delta, double& vy, double& r) const {
    const double d = det();
    vy = -(A22() * B1() - A12() * B2()) / d * delta;
    r = -(-A21() * B1() + A11() * B2()) / d * delta;
  }
  /// r(t) of a step delta at t = 0 from rest.
  double YawRate(double delta, double t) const {
    double vy_ss, r_ss;
    Steady(delta, vy_ss, r_ss);
    const double T = trace(), D = det();
    const double disc = T * T / 4 - D;
    double e11, e12, e21, e22;  // e^{A t}
    if (disc < 0) {
      const double s = T / 2, w = std::sqrt(-disc), e = std::exp(s * t);
      const double c = std::cos(w * t), sn = std::sin(w * t) / w;
      e11 = e * (c + sn * (A11() - s));
      e12 = e * sn * A12();
      e21 = e * sn * A21();
      e22 = e * (c + sn * (A22() - s));
    } else {
      const double q = std::sqrt(disc), l1 = T / 2 + q, l2 = T / 2 - q;
      const double x1 = std::exp(l1 * t), x2 = std::exp(l2 * t);
      // e^{At} = (x1 (A - l2 I) - x2 (A - l1 I)) / (l1 - l2)
      e11 = (x1 * (A11() - l2) - x2 * (A11() - l1)) / (l1 - l2);
      e12 = (x1 - x2) * A12() / (l1 - l2);
      e21 = (x1 - x2) * A21() / (l1 - l2);
      e22 = (x1 * (A22() - l2) - x2 * (A22() - l1)) / (l1 - l2);
    }
    (void)e11;
    (void)e12;
    return r_ss - (e21 * vy_ss + e22 * r_ss);
  }
};

}  // namespace rtire::test
