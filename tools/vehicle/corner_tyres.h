// rtire vehicle host: the tyre of each corner, mounted on its own side (docs/vehicle.md,
// "Mounting sides").
//
// A left corner (FL, RL) mounts its tyre on the left, a right corner (FR, RR) on the right, as
// ADAMS does with a property file's TYRESIDE: a Magic Formula file written for the other side
// is mirrored (y -> -y: ply steer, conicity and every other asymmetric coefficient change sign;
// rtire::MountOnSide), so that a left/right pair of one file cancels in a straight line. Laws
// without sidedness (Harty, linear, HSRI, Fiala, foundation, brush, MF files with TYRESIDE
// 'UNKNOWN') are mounted as they are.
#pragma once

#include "rtire/model.h"
#include "vehicle/vehicle_output.h"

namespace rtire::vehicle {

/// The side of a wheel: left for FL, RL; right for FR, RR.
constexpr mf::Side WheelSide(int wheel) noexcept { return wheel % 2 == 0 ? mf::Side::kLeft : mf::Side::kRight; }

/// The four corners' tyre models, wheel order (kFL, kFR, kRL, kRR), each mounted on its side.
struct CornerTyres {
  Model wheel[kWheels]{};
  const Model& front() const noexcept { return wheel[kFL]; }  ///< the front-left tyre
  const Model& rear() const noexcept { return wheel[kRL]; }   ///< the rear-left tyre
};

/// Copies the four corners' models and mounts each on its corner's side (WheelSide).
inline CornerTyres MountCorners(const Model& fl, const Model& fr, const Model& rl, const Model& rr) noexcept {
  CornerTyres t;
  const Model* m[kWheels] = {&fl, &fr, &rl, &rr};
  for (int w = 0; w < kWheels; ++w) {
    t.wheel[w] = *m[w];
    (void)MountOnSide(t.wheel[w], WheelSide(w));
  }
  return t;
}

/// One file's model on both corners of each axle (mirrored for the other side where handed).
inline CornerTyres MountCorners(const Model& front, const Model& rear) noexcept {
  return MountCorners(front, front, rear, rear);
}

}  // namespace rtire::vehicle
