// The rig judges a tyre by its own law (docs/rig.md, "How a check is judged"): what the law
// predicts in steady state for the slips a sample ran at, and the operating ranges its property
// file declares, into which every scenario is clipped.
#pragma once

#include <string>
#include <vector>

#include "rig/rig.h"
#include "rtire/model.h"

namespace rtire::rig {

/// The law's steady state (rtire::Evaluate, every output) at a sample's kinematic slips, load,
/// inclination, contact-point speed and spin: what the runtime must give once its transient
/// slips have settled.
ForceOutput LawSteadyState(const Model& m, const Sample& s) noexcept;

/// The law at exactly the inputs the runtime gave it (transient slips, turn slip, penetration
/// rate included): what the runtime's wrench is when it adds nothing of its own.
ForceOutput LawAtRuntimeInputs(const Model& m, const Sample& s) noexcept;

/// True when the sample's transient slips have settled on its kinematic ones (within 0.1 deg
/// and 0.005): there the law's steady state is what the runtime must give.
bool Settled(const Sample& s) noexcept;

/// The same with the slips and the inclination replaced (pure-slip and zero-camber references).
ForceOutput LawSteadyStateAt(const Model& m, const Sample& s, Real kappa, Real alpha_rad, Real gamma_rad) noexcept;

/// The operating ranges a property file declares (MF: [VERTICAL_FORCE_RANGE], [LONG_SLIP_RANGE],
/// [SLIP_ANGLE_RANGE], [INCLINATION_ANGLE_RANGE]). The reverse run negates the slip angle and
/// the camber, so those are kept symmetric: the smaller side of the declared range.
struct DeclaredRanges {
  bool declared = false;             ///< false: the law declares none (the seed's matrix runs as it is)
  Real kappa_min = -1, kappa_max = 1;  ///< running-direction slip (KPUMIN, KPUMAX), (-)
  Real alpha_max_rad = 0;            ///< |alpha| limit, rad
  const char* alpha_key = "";        ///< the key that sets it (ALPMIN or ALPMAX)
  Real gamma_max_rad = 0;            ///< |gamma| limit, rad
  const char* gamma_key = "";        ///< CAMMIN or CAMMAX
  Real Fz_min_N = 0, Fz_max_N = 0;   ///< FZMIN, FZMAX, N
};

/// The ranges of the file behind `m` (declared only for the Magic Formula families).
DeclaredRanges RangesOf(const Model& m) noexcept;

/// `setup` with its slip angle, camber and slip (overspeed, a locked wheel) inside `r`; each
/// clipping appends a line to `notes` ("camber 45 deg -> 6.02 deg: CAMMAX"). A locked wheel
/// (kappa -1) outside [KPUMIN, KPUMAX] becomes a prescribed slip of KPUMIN.
RigSetup ClipToRanges(const RigSetup& setup, const DeclaredRanges& r, std::vector<std::string>& notes);

}  // namespace rtire::rig
