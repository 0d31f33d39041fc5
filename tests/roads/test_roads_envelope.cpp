// The grid road's geometry and the tandem elliptical cams: the plane degeneracy (envelope ==
// point on any plane), and the effective road over a step and a cleat against a brute-force
// sampling of the cam over the bilinear surface (a different method, computed here).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "rtire/roads/envelope.h"
#include "rtire/roads/grid.h"
#include "rtire/roads/surface.h"

namespace rtire {
namespace {


// A straight grid along +x from the origin: z(x) from a profile, the same across v.
struct TestGrid {
  std::vector<double> z;
  roads::GridRoad g;
  TestGrid(double length, double du, double width, double dv, double (*profile)(double)) {
    g.n_u = static_cast<std::int32_t>(std::lround(length / du)) + 1;
    g.n_v = static_cast<std::int32_t>(std::lround(width / dv)) + 1;
    g.u_inc_m = du;
    g.v_first_m = -width / 2;
    g.v_inc_m = dv;
    z.resize(static_cast<std::size_t>(g.n_u * g.n_v));
    for (int i = 0; i < g.n_u; ++i)
      for (int j = 0; j < g.n_v; ++j) z[static_cast<std::size_t>(i * g.n_v + j)] = profile(i * du);
    g.z_f64_m = z.data();
    EXPECT_EQ(roads::PrepareGrid(g), Status::kOk);
  }
  // The bilinear surface along x (constant across v), evaluated independently of core.
  double At(double x) const {
    const double f = x / g.u_inc_m;
    if (f <= 0) return z[0];
    const int i = static_cast<int>(f);
    if (i >= g.n_u - 1) return z[static_cast<std::size_t>((g.n_u - 1) * g.n_v)];
    const double t = f - i;
    return (1 - t) * z[static_cast<std::size_t>(i * g.n_v)] + t * z[static_cast<std::size_t>((i + 1) * g.n_v)];
  }
};

double Step20(double x) { return x >= 5.0 - 1e-12 ? 0.02 : 0.0; }
double Cleat10x50(double x) { return (x >= 5.0 - 1e-12 && x <= 5.05 + 1e-12) ? 0.01 : 0.0; }

roads::CamGeometry TestCams() {
  roads::CamGeometry geo;
  geo.half_length_m = 0.31;  // a = R0 (ELLIPS_LENGTH 1)
  geo.half_height_m = 0.31;  // b = R0
  geo.exponent = 1.8;
  geo.spacing_m = 0.8 * 2 * 0.07;
  geo.rows = 5;
  geo.width_m = 0.2;
  geo.max_step_m = 0.025;
  geo.samples = 41;
  return geo;
}

// Brute force: one cam's rest height, max over 20001 offsets in [-a, a] of z(xc + xi) - g(xi),
// with g written out here from the contour's definition.
double BruteCam(const TestGrid& t, const roads::CamGeometry& geo, double xc) {
  double best = -1e300;
  const int n = 20000;
  for (int k = 0; k <= n; ++k) {
    const double xi = -geo.half_length_m + 2 * geo.half_length_m * k / n;
    const double r = std::abs(xi / geo.half_length_m);
    const double g = geo.half_height_m - geo.half_height_m * std::pow(std::max(0.0, 1 - std::pow(r, geo.exponent)),
                                                                      1 / geo.exponent);
    best = std::max(best, t.At(xc + xi) - g);
  }
  return best;
}

void ExpectEnvelopeMatchesBruteForce(double (*profile)(double), const char* what) {
  const TestGrid t(10, 0.005, 3, 0.1, profile);
  ASSERT_EQ(roads::ValidateGrid(t.g), Status::kOk);
  const roads::Road road = roads::MakeGridRoad(t.g);
  const roads::CamGeometry geo = TestCams();
  roads::EnvelopeSetup setup;
  ASSERT_EQ(roads::ConfigureEnvelope(geo, setup), Status::kOk);
  double worst_h = 0, worst_s = 0;
  for (double x = 4.5; x <= 5.6; x += 0.005) {
    roads::EffectiveRoad e;
    ASSERT_EQ(roads::EvaluateEnvelope(setup, road, x, 0.0, 0.0, e), Status::kOk);
    const double hf = BruteCam(t, geo, x + geo.spacing_m / 2), hr = BruteCam(t, geo, x - geo.spacing_m / 2);
    worst_h = std::max(worst_h, std::abs(e.height_m - (hf + hr) / 2));
    worst_s = std::max(worst_s, std::abs(e.slope_x - (hf - hr) / geo.spacing_m));
    EXPECT_NEAR(e.slope_y, 0.0, 1e-12);
  }
  EXPECT_LE(worst_h, 0.2e-3) << what;
  EXPECT_LE(worst_s, 0.002) << what;
  std::printf("[envelope] %s: worst height error %.3g m, worst slope error %.3g\n", what, worst_h, worst_s);
}

TEST(Envelope, StepMatchesBruteForceCam) { ExpectEnvelopeMatchesBruteForce(Step20, "step 20 mm"); }
TEST(Envelope, CleatMatchesBruteForceCam) { ExpectEnvelopeMatchesBruteForce(Cleat10x50, "cleat 10 x 50 mm"); }

// A grid that varies along u and across v: 1 cm rows, 10 cm long sections, a smooth swell plus a
// 10 mm step at u = 2 m that starts at v = -0.3 m (so a row crosses it or not).
struct RoughGrid {
  std::vector<float> z;
  roads::GridRoad g;
  explicit RoughGrid(bool prepare) {
    g.n_u = 401;
    g.u_inc_m = 0.01;
    g.n_v = 31;
    g.v_first_m = -1.5;
    g.v_inc_m = 0.1;
    z.resize(static_cast<std::size_t>(g.n_u * g.n_v));
    for (int i = 0; i < g.n_u; ++i)
      for (int j = 0; j < g.n_v; ++j) {
        const double u = i * g.u_inc_m, v = g.v_first_m + j * g.v_inc_m;
        const double swell = 0.004 * std::sin(7.0 * u) * std::cos(3.0 * v);
        const double step = (u >= 2.0 - 1e-9 && v >= -0.3 - 1e-9) ? 0.01 : 0.0;
        z[static_cast<std::size_t>(i * g.n_v + j)] = static_cast<float>(swell + step);
      }
    g.z_f32_m = z.data();
    if (prepare) {
      EXPECT_EQ(roads::PrepareGrid(g), Status::kOk);
    }
  }
};

// GIVEN the same grid prepared (the cams on each row's profile) and unprepared (GridProfile
// declines it: every cam searches its own road heights) WHEN the envelope is evaluated along
// paths at several headings, forwards and backwards THEN the two methods agree within 0.05 mm
// in height and 0.001 in slope.
TEST(Envelope, RowProfileAgreesWithThePointSearch) {
  const RoughGrid fast(true), slow(false);
  const roads::Road fast_road = roads::MakeGridRoad(fast.g), slow_road = roads::MakeGridRoad(slow.g);
  static roads::EnvelopeSetup setup;
  ASSERT_EQ(roads::ConfigureEnvelope(TestCams(), setup), Status::kOk);
  double worst_h = 0, worst_s = 0, worst_y = 0, worst_c = 0;
  for (const double heading : {0.0, 0.05, -0.3, 0.6, 3.14159265358979, 2.9})
    for (double t = -0.4; t <= 0.4; t += 0.0037) {
      const double x = 2.0 + t * std::cos(heading), y = -0.3 + 0.02 + t * std::sin(heading);
      roads::EffectiveRoad a, b;
      ASSERT_EQ(roads::EvaluateEnvelope(setup, fast_road, x, y, heading, a), Status::kOk);
      ASSERT_EQ(roads::EvaluateEnvelope(setup, slow_road, x, y, heading, b), Status::kOk);
      worst_h = std::max(worst_h, std::abs(a.height_m - b.height_m));
      worst_s = std::max(worst_s, std::abs(a.slope_x - b.slope_x));
      worst_y = std::max(worst_y, std::abs(a.slope_y - b.slope_y));
      worst_c = std::max(worst_c, std::abs(a.curvature_1pm - b.curvature_1pm));
    }
  EXPECT_LE(worst_h, 0.05e-3);
  EXPECT_LE(worst_s, 0.001);
  EXPECT_LE(worst_y, 0.001);
  std::printf("[envelope] row profile vs point search: height %.3g m, slope_x %.3g, slope_y %.3g, curvature %.3g 1/m\n",
              worst_h, worst_s, worst_y, worst_c);
}

// A grid that is a plane through the origin: zero heights, a slope channel (slope along u) and a
// constant banking channel (bank across v).
struct PlaneGrid {
  std::vector<double> z;
  std::vector<Real> bank, refz;
  roads::GridRoad g;
  PlaneGrid(int n_u, double du, int n_v, double v_first, double dv, double slope, double bank_slope)
      : z(static_cast<std::size_t>(n_u * n_v), 0.0), bank(static_cast<std::size_t>(n_u), bank_slope),
        refz(static_cast<std::size_t>(n_u)) {
    for (int i = 0; i < n_u; ++i) refz[static_cast<std::size_t>(i)] = slope * du * i;
    g.n_u = n_u;
    g.u_inc_m = du;
    g.n_v = n_v;
    g.v_first_m = v_first;
    g.v_inc_m = dv;
    g.z_f64_m = z.data();
    g.bank = bank.data();
    g.has_bank = true;
    g.ref_z_m = refz.data();
  }
};

// GIVEN grids that are planes (slope and banking channels, the grid's general nodes), one
// steeper than the cams' contour in their span WHEN the envelope contact and the point contact
// are evaluated at several wheel headings THEN they give the same plane within 1e-9 m and 1e-9
// rad (the row profile's lift cancels its own).
TEST(Envelope, GridPlaneGivesThePointContactPlane) {
  static roads::EnvelopeSetup setup;
  ASSERT_EQ(roads::ConfigureEnvelope(TestCams(), setup), Status::kOk);
  // A 15 % grade banked 4 %, and a 60 % grade, steeper than the cams' steepest contour slope in
  // their span (the maximum then at a window's end).
  PlaneGrid banked(401, 0.01, 31, -1.5, 0.1, 0.15, 0.04), steep(401, 0.01, 31, -1.5, 0.1, 0.6, 0.0);
  ASSERT_EQ(roads::PrepareGrid(banked.g), Status::kOk);
  ASSERT_EQ(roads::PrepareGrid(steep.g), Status::kOk);
  ASSERT_LT(setup.max_slope, 0.6);
  for (const PlaneGrid* plane : {&banked, &steep}) {
    const roads::Road road = roads::MakeGridRoad(plane->g);
    for (const double heading : {0.0, 0.2, -0.5, 3.0}) {
      RoadSample point, env;
      ASSERT_EQ(roads::PointContact(road, 2.0, 0.1, point), Status::kOk);
      ASSERT_EQ(roads::EnvelopeContact(setup, road, 2.0, 0.1, heading, env), Status::kOk);
      EXPECT_NEAR(env.point_E_m.z(), point.point_E_m.z(), 1e-9) << heading;
      EXPECT_LE(env.normal_E.cross(point.normal_E).norm(), 1e-9) << heading;
    }
  }
}

// GridProfile: its nodes are the ends and every row crossed between, in increasing s, each at
// the grid's own height there; it declines lines it cannot give exactly.
TEST(GridRoad, ProfileNodesAreTheRowCrossings) {
  const RoughGrid t(true);
  Real s[64], z[64];
  const double heading = 0.1, c = std::cos(heading), sn = std::sin(heading);
  const std::int32_t n = roads::GridProfile(t.g, 1.5, 0.2, c, sn, -0.1, 0.2, 64, s, z);
  // 0.3 m at 0.1 rad crosses 1 cm rows floor or ceil of 0.3 cos(0.1) / 0.01 = 29.85 times.
  ASSERT_GE(n, 31);
  ASSERT_LE(n, 32);
  EXPECT_EQ(s[0], -0.1);
  EXPECT_EQ(s[n - 1], 0.2);
  for (std::int32_t k = 0; k < n; ++k) {
    if (k > 0) {
      EXPECT_GT(s[k], s[k - 1]);
    }
    const double x = 1.5 + s[k] * c, y = 0.2 + s[k] * sn;
    EXPECT_NEAR(z[k], roads::EvaluateGrid(t.g, x, y).z_m, 1e-12) << k;
    if (k > 0 && k < n - 1) {
      const double fu = x / t.g.u_inc_m;  // straight line from the origin along +x: u = x
      EXPECT_NEAR(fu, std::round(fu), 1e-9) << k;
    }
  }
  EXPECT_EQ(roads::GridProfile(t.g, 1.5, 0.2, c, sn, -0.1, 0.2, 16, s, z), 0);  // more nodes than given
  EXPECT_EQ(roads::GridProfile(t.g, 1.5, 0.2, 0.0, 1.0, -0.1, 0.2, 64, s, z), 0);  // across the long sections
  EXPECT_EQ(roads::GridProfile(t.g, 3.95, 0.2, 1.0, 0.0, -0.1, 0.2, 64, s, z), 0);  // beyond the last row
  const RoughGrid unprepared(false);
  EXPECT_EQ(roads::GridProfile(unprepared.g, 1.5, 0.2, c, sn, -0.1, 0.2, 64, s, z), 0);
}

// GIVEN a configured setup WHEN a geometry out of range is configured into it THEN the call says
// kInvalidArgument and the setup keeps the cams it had.
TEST(Envelope, BadGeometryLeavesTheSetupUntouched) {
  static roads::EnvelopeSetup setup;
  ASSERT_EQ(roads::ConfigureEnvelope(TestCams(), setup), Status::kOk);
  const double span = setup.span_m, lift = roads::CamInclineOffset(setup, 0.1);
  roads::CamGeometry bad = TestCams();
  bad.rows = roads::kMaxCamRows + 1;
  EXPECT_EQ(roads::ConfigureEnvelope(bad, setup), Status::kInvalidArgument);
  bad = TestCams();
  bad.exponent = 0.5;
  EXPECT_EQ(roads::ConfigureEnvelope(bad, setup), Status::kInvalidArgument);
  EXPECT_EQ(setup.geo.rows, 5);
  EXPECT_EQ(setup.span_m, span);
  EXPECT_EQ(roads::CamInclineOffset(setup, 0.1), lift);
}

// Over a cleat shorter than the contact length the effective height stays below the cleat.
TEST(Envelope, CleatShorterThanPatchStaysBelowItsHeight) {
  const TestGrid t(10, 0.005, 3, 0.1, Cleat10x50);
  const roads::Road road = roads::MakeGridRoad(t.g);
  roads::EnvelopeSetup setup;
  ASSERT_EQ(roads::ConfigureEnvelope(TestCams(), setup), Status::kOk);
  double peak = 0;
  for (double x = 4.5; x <= 5.6; x += 0.005) {
    roads::EffectiveRoad e;
    ASSERT_EQ(roads::EvaluateEnvelope(setup, road, x, 0.0, 0.0, e), Status::kOk);
    peak = std::max(peak, e.height_m);
  }
  EXPECT_GT(peak, 0.001);
  EXPECT_LT(peak, 0.01);
}

// GIVEN planes of several grades and headings, and wheels of several headings WHEN the envelope
// contact and the point contact are evaluated THEN they give the same plane within 1e-9 m and
// 1e-9 rad.
TEST(Envelope, EveryPlaneGivesThePointContactPlane) {
  roads::EnvelopeSetup setup;
  ASSERT_EQ(roads::ConfigureEnvelope(TestCams(), setup), Status::kOk);
  for (const double grade : {0.0, 0.05, 0.2, -0.15})
    for (const double plane_heading : {0.0, 0.7, 2.0, -2.5})
      for (const double wheel_heading : {0.0, 0.3, 1.6, -3.0}) {
        const roads::Road road = roads::MakePlaneRoad(InclinedRoad(grade, plane_heading, 0.1));
        RoadSample point, env;
        ASSERT_EQ(roads::PointContact(road, 3.0, -2.0, point), Status::kOk);
        ASSERT_EQ(roads::EnvelopeContact(setup, road, 3.0, -2.0, wheel_heading, env), Status::kOk);
        EXPECT_NEAR(env.point_E_m.z(), point.point_E_m.z(), 1e-9) << grade << " " << plane_heading;
        // |n1 x n2| = sin(angle): exact for small angles (acos near 1 is not).
        const double angle = env.normal_E.cross(point.normal_E).norm();
        EXPECT_LE(angle, 1e-9) << grade << " " << plane_heading << " " << wheel_heading;
      }
}

// The cams' own output on an incline keeps the lift c(k) > 0 (about R k^2 / 2): for a circular
// cam, within the contour table's interpolation error (2e-8 m here).
TEST(Envelope, CamsOwnHeightOnInclineKeepsTheLift) {
  roads::CamGeometry geo = TestCams();
  geo.exponent = 2;
  roads::EnvelopeSetup setup;
  ASSERT_EQ(roads::ConfigureEnvelope(geo, setup), Status::kOk);
  const double k = 0.2;
  const double lift = roads::CamInclineOffset(setup, k);
  // Circle of radius R: max over xi of k xi - (R - sqrt(R^2 - xi^2)) = R (sqrt(1 + k^2) - 1).
  EXPECT_NEAR(lift, 0.31 * (std::sqrt(1 + k * k) - 1), 1e-7);
  const roads::Road road = roads::MakePlaneRoad(InclinedRoad(std::atan(k)));
  roads::EffectiveRoad e;
  ASSERT_EQ(roads::EvaluateEnvelope(setup, road, 2.0, 0.0, 0.0, e), Status::kOk);
  EXPECT_NEAR(e.height_m, k * 2.0 + lift, 1e-12);
  EXPECT_NEAR(e.slope_x, k, 1e-12);
  EXPECT_NEAR(e.curvature_1pm, 0.0, 1e-9);
}

// Banked and sloped grid planes are exact: a grid that is a plane evaluates as the plane.
TEST(GridRoad, BankedAndSlopedPlanesExact) {
  const PlaneGrid plane(11, 1, 5, -2, 1, 0.03, 0.04);
  const roads::GridRoad& g = plane.g;
  ASSERT_EQ(roads::ValidateGrid(g), Status::kOk);
  for (double x = 0.1; x < 10; x += 0.37)
    for (double y = -1.9; y < 2; y += 0.41) {
      const roads::GridPoint p = roads::EvaluateGrid(g, x, y);
      ASSERT_EQ(p.status, roads::GridEval::kOk);
      EXPECT_NEAR(p.z_m, 0.03 * x + 0.04 * y, 1e-12);
      EXPECT_NEAR(p.dz_dx, 0.03, 1e-12);
      EXPECT_NEAR(p.dz_dy, 0.04, 1e-12);
    }
}

// The prepared grid's fast path and the general path agree to rounding, inside and at the
// borders, with slope and banking channels, in float and in double storage.
TEST(GridRoad, FastPathEqualsGeneralPath) {
  std::vector<double> zd(41 * 9);
  std::vector<float> zf(zd.size());
  for (std::size_t i = 0; i < zd.size(); ++i) {
    zd[i] = 0.01 * std::sin(0.37 * static_cast<double>(i));
    zf[i] = static_cast<float>(zd[i]);
  }
  std::vector<Real> bank(41), refz(41);
  for (int i = 0; i < 41; ++i) {
    bank[static_cast<std::size_t>(i)] = 0.01 * i;
    refz[static_cast<std::size_t>(i)] = 0.002 * i * i;
  }
  for (const bool use_float : {false, true}) {
    roads::GridRoad slow;
    slow.n_u = 41;
    slow.u_first_m = 3;
    slow.u_inc_m = 0.25;
    slow.n_v = 9;
    slow.v_first_m = -2;
    slow.v_inc_m = 0.5;
    if (use_float) slow.z_f32_m = zf.data();
    else slow.z_f64_m = zd.data();
    slow.bank = bank.data();
    slow.has_bank = true;
    slow.ref_z_m = refz.data();
    slow.x0_m = 1;
    slow.y0_m = -1;
    slow.cos_phi0 = std::cos(0.4);
    slow.sin_phi0 = std::sin(0.4);
    roads::GridRoad fast = slow;
    ASSERT_EQ(roads::PrepareGrid(fast), Status::kOk);
    for (int k = 0; k < 2000; ++k) {
      const double x = -2 + 16 * std::fmod(0.6180339887 * k, 1.0), y = -5 + 10 * std::fmod(0.7548776662 * k, 1.0);
      const roads::GridPoint a = roads::EvaluateGrid(slow, x, y), b = roads::EvaluateGrid(fast, x, y);
      ASSERT_EQ(a.status, b.status);
      EXPECT_NEAR(a.z_m, b.z_m, 1e-12) << x << ", " << y;
      EXPECT_NEAR(a.dz_dx, b.dz_dx, 1e-9) << x << ", " << y;
      EXPECT_NEAR(a.dz_dy, b.dz_dy, 1e-9) << x << ", " << y;
      Real h = 0;
      ASSERT_TRUE(roads::GridHeight(fast, x, y, h));
      EXPECT_NEAR(h, b.z_m, 1e-12);
    }
  }
}

// Evaluating a grid, the cams and a contact sample allocates nothing (and leaves Eigen's
// no-malloc check quiet).
TEST(GridRoad, QueriesDoNotAllocate) {
  const TestGrid t(10, 0.005, 3, 0.1, Cleat10x50);
  const roads::Road road = roads::MakeGridRoad(t.g);
  static roads::EnvelopeSetup setup;
  ASSERT_EQ(roads::ConfigureEnvelope(TestCams(), setup), Status::kOk);
  roads::GridHint hint;
  double sink = 0;
  const test::AllocGuard guard;
  for (int k = 0; k < 50; ++k) {
    const double x = 4.8 + 0.01 * k;
    sink += roads::EvaluateGrid(t.g, x, 0.3, &hint).z_m;
    roads::EffectiveRoad e;
    EXPECT_EQ(roads::EvaluateEnvelope(setup, road, x, 0.0, 0.1, e), Status::kOk);
    RoadSample s;
    EXPECT_EQ(roads::EnvelopeContact(setup, road, x, 0.0, 0.1, s), Status::kOk);
    sink += e.height_m + s.point_E_m.z();
  }
  EXPECT_EQ(guard.allocations(), 0);
  EXPECT_TRUE(std::isfinite(sink));
}

// Border modes in u (OpenCRG's definitions) on a ramp z = u over u in [0, 4].
TEST(GridRoad, BorderModesInU) {
  std::vector<double> z;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 2; ++j) z.push_back(i);
  roads::GridRoad g;
  g.n_u = 5;
  g.n_v = 2;
  g.v_first_m = -1;
  g.v_inc_m = 2;
  g.z_f64_m = z.data();
  g.border_offset_u_m = 0.5;
  g.border_u = roads::BorderMode::kKeepLast;
  EXPECT_DOUBLE_EQ(roads::EvaluateGridUV(g, 6, 0).z_m, 4.5);
  EXPECT_DOUBLE_EQ(roads::EvaluateGridUV(g, -1, 0).z_m, 0.5);
  g.border_u = roads::BorderMode::kZero;
  EXPECT_DOUBLE_EQ(roads::EvaluateGridUV(g, 6, 0).z_m, 0.5);
  g.border_u = roads::BorderMode::kRepeat;
  EXPECT_DOUBLE_EQ(roads::EvaluateGridUV(g, 5, 0).z_m, 1);
  g.border_u = roads::BorderMode::kReflect;
  EXPECT_DOUBLE_EQ(roads::EvaluateGridUV(g, 5, 0).z_m, 3);
  g.border_u = roads::BorderMode::kNone;
  EXPECT_EQ(roads::EvaluateGridUV(g, 5, 0).status, roads::GridEval::kOutside);
}

// A curved line, a circle of radius 20 m: 101 rows 0.5 m apart, n_v long sections from v = -2 m
// every v_inc_m, heights 1 mm times (cell index mod period).
struct CircleGrid {
  std::vector<Real> phi, x, y;
  std::vector<double> z;
  roads::GridRoad g;
  CircleGrid(int n_v, double v_inc_m, std::size_t period) : phi(101), x(101), y(101) {
    const int n = 101;
    for (int i = 0; i < n; ++i) phi[static_cast<std::size_t>(i)] = i * 0.5 / 20.0;
    EXPECT_EQ(roads::PrepareReferenceLine(phi.data(), n, 0.5, 0, 0, false, 0, 0, x.data(), y.data()), Status::kOk);
    z.resize(static_cast<std::size_t>(n * n_v));
    for (std::size_t i = 0; i < z.size(); ++i) z[i] = 0.001 * static_cast<double>(i % period);
    g.n_u = n;
    g.u_inc_m = 0.5;
    g.n_v = n_v;
    g.v_first_m = -2;
    g.v_inc_m = v_inc_m;
    g.z_f64_m = z.data();
    g.ref_x_m = x.data();
    g.ref_y_m = y.data();
  }
};

// GIVEN a prepared curved grid WHEN the height alone is asked, with and without a hint, inside
// the rows and beyond both ends THEN it is EvaluateGrid's height within 1e-12 m (the lean cell
// position from the walk against XYToUVDir's u).
TEST(GridRoad, CurvedHeightEqualsEvaluateGrid) {
  CircleGrid c(5, 1, 11);
  roads::GridRoad& g = c.g;
  ASSERT_EQ(roads::PrepareGrid(g), Status::kOk);
  ASSERT_TRUE(g.plain);
  roads::GridHint hint;
  for (int k = 0; k < 500; ++k) {
    const double s = -3 + 0.113 * k, r = 20 - 1.9 + 0.0076 * k;  // arc length from before the start to beyond the end
    const double px = s < 0 ? s : r * std::sin(s / 20), py = s < 0 ? 20 - r : 20 - r * std::cos(s / 20);
    const roads::GridPoint p = roads::EvaluateGrid(g, px, py);
    Real h = 0, h_hint = 0;
    ASSERT_EQ(roads::GridHeight(g, px, py, h), p.status == roads::GridEval::kOk) << k;
    ASSERT_EQ(roads::GridHeight(g, px, py, h_hint, &hint), p.status == roads::GridEval::kOk) << k;
    EXPECT_NEAR(h, p.z_m, 1e-12) << k;
    EXPECT_EQ(h, h_hint) << k;
  }
}

// A curved line (a circle of radius 20 m): the search hint changes nothing but the walk.
TEST(GridRoad, CurvedSearchHintGivesTheSameBits) {
  const CircleGrid c(3, 2, 7);
  const roads::GridRoad& g = c.g;
  ASSERT_EQ(roads::ValidateGrid(g), Status::kOk);
  roads::GridHint hint;
  for (int k = 0; k < 400; ++k) {
    const double s = 0.123 * k, r = 20 - 1.9 + 0.0095 * (k % 400);
    const double px = r * std::sin(s / 20), py = 20 - r * std::cos(s / 20);
    const roads::GridPoint a = roads::EvaluateGrid(g, px, py);
    const roads::GridPoint b = roads::EvaluateGrid(g, px, py, &hint);
    EXPECT_EQ(a.z_m, b.z_m);
    EXPECT_EQ(a.u_m, b.u_m);
    EXPECT_EQ(a.v_m, b.v_m);
  }
}

}  // namespace
}  // namespace rtire
