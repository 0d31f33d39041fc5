#include "fit/units.h"

#include <cctype>

namespace rtire::fit {
namespace {

struct UnitRow {
  const char* name;
  Dimension dim;
  double factor;  ///< to SI
};

constexpr double kPi = 3.14159265358979323846;

// The TYDEX 1.3 unit names seen in files (and the CSV conventions' units), lower case.
constexpr UnitRow kUnits[] = {
    {"n", Dimension::kForce, 1.0},          {"kn", Dimension::kForce, 1000.0},
    {"dan", Dimension::kForce, 10.0},       {"lbf", Dimension::kForce, 4.4482216152605},
    {"nm", Dimension::kMoment, 1.0},        {"n.m", Dimension::kMoment, 1.0},
    {"n*m", Dimension::kMoment, 1.0},       {"knm", Dimension::kMoment, 1000.0},
    {"danm", Dimension::kMoment, 10.0},     {"ftlbf", Dimension::kMoment, 1.3558179483314},
    {"m", Dimension::kLength, 1.0},         {"mm", Dimension::kLength, 1e-3},
    {"cm", Dimension::kLength, 1e-2},       {"inch", Dimension::kLength, 0.0254},
    {"in", Dimension::kLength, 0.0254},     {"rad", Dimension::kAngle, 1.0},
    {"deg", Dimension::kAngle, kPi / 180.0}, {"grad", Dimension::kAngle, kPi / 180.0},
    {"-", Dimension::kSlip, 1.0},           {"1", Dimension::kSlip, 1.0},
    {"", Dimension::kSlip, 1.0},            {"%", Dimension::kSlip, 0.01},
    {"-", Dimension::kRatio, 1.0},          {"1", Dimension::kRatio, 1.0},
    {"", Dimension::kRatio, 1.0},           {"%", Dimension::kRatio, 0.01},
    {"m/s", Dimension::kSpeed, 1.0},        {"km/h", Dimension::kSpeed, 1.0 / 3.6},
    {"kph", Dimension::kSpeed, 1.0 / 3.6},  {"kmh", Dimension::kSpeed, 1.0 / 3.6},
    {"mph", Dimension::kSpeed, 0.44704},    {"rad/s", Dimension::kAngularSpeed, 1.0},
    {"1/s", Dimension::kAngularSpeed, 1.0}, {"deg/s", Dimension::kAngularSpeed, kPi / 180.0},
    {"rpm", Dimension::kAngularSpeed, 2.0 * kPi / 60.0}, {"1/min", Dimension::kAngularSpeed, 2.0 * kPi / 60.0},
    {"pa", Dimension::kPressure, 1.0},      {"kpa", Dimension::kPressure, 1e3},
    {"mpa", Dimension::kPressure, 1e6},     {"bar", Dimension::kPressure, 1e5},
    {"mbar", Dimension::kPressure, 1e2},    {"psi", Dimension::kPressure, 6894.757293168},
    {"s", Dimension::kTime, 1.0},           {"ms", Dimension::kTime, 1e-3},
    {"min", Dimension::kTime, 60.0},
};

std::string Normalised(const std::string& unit) {
  std::string u;
  for (const char c : unit)
    if (!std::isspace(static_cast<unsigned char>(c)))
      u += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return u;
}

}  // namespace

const char* DimensionName(Dimension d) {
  switch (d) {
    case Dimension::kForce: return "force";
    case Dimension::kMoment: return "moment";
    case Dimension::kLength: return "length";
    case Dimension::kAngle: return "angle";
    case Dimension::kSlip: return "slip";
    case Dimension::kSpeed: return "speed";
    case Dimension::kAngularSpeed: return "angular speed";
    case Dimension::kPressure: return "pressure";
    case Dimension::kTime: return "time";
    case Dimension::kRatio: return "ratio";
  }
  return "?";
}

bool UnitFactor(const std::string& unit, Dimension d, double& factor) {
  const std::string u = Normalised(unit);
  for (const UnitRow& r : kUnits)
    if (r.dim == d && u == r.name) {
      factor = r.factor;
      return true;
    }
  return false;
}

}  // namespace rtire::fit
