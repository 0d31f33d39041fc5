// rtire C ABI (rtire/rtire.h) over the C++ runtime. The tyre lives in caller memory. rtire.h's
// structs are the ABI's own layout: a step copies the caller's input into the C++ one field by
// field, steps, and copies the C++ output into the caller's (the tables of port/capi/abi_fields.h),
// so a C++ struct may change without changing rtire.h.
#include "rtire/rtire.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string_view>
#include <type_traits>

#include "abi_fields.h"
#include "rtire/builtin_tyres.h"
#include "rtire/contact_patch.h"
#include "rtire/crg_file.h"
#include "rtire/fnv1a.h"
#include "rtire/model.h"
#include "rtire/ring.h"
#include "rtire/port/file.h"
#include "rtire/status.h"
#include "rtire/law_load.h"
#include "rtire/rmath.h"
#include "rtire/roads/surface.h"
#include "rtire/tir.h"
#include "rtire/tire.h"
#include "rtire/types.h"

#ifndef RTIRE_VERSION_STRING
#error "RTIRE_VERSION_STRING is set by port/CMakeLists.txt"
#endif

namespace {

using rtire::Real;
static_assert(std::is_same_v<Real, double>, "the C ABI is double: build it on the double core");

constexpr std::uint64_t kLiveMagic = 0x72746972'6554594Bull;  // "rtireTYK"
constexpr std::uint64_t kLiveRoadMagic = 0x72746972'65524F44ull;  // "rtireROD"
constexpr std::uint32_t kStateMagic = 0x54535452u;              // "RTST"
constexpr std::uint32_t kStateVersion = 1;
constexpr double kMaxDt_s = 1.0;

// The allocation probe: a test build of this library only (RTIRE_ALLOC_PROBE, set for the
// target rtire_c_alloc_probe when RTIRE_ALLOC_PROBES is on). Each rtire_tyre_init and
// rtire_road_init_* makes one malloc and one free, each rtire_tyre_step and rtire_tyre_step_road
// one operator new and one operator delete, so the
// tests can show that their allocation guard sees heap calls made inside the shared library
// (tests/capi/test_capi_alloc_probe.cpp). The volatile pointer keeps the pair from being elided.
#if defined(RTIRE_ALLOC_PROBE)
void ProbeMalloc() noexcept {
  void* volatile p = std::malloc(16);
  std::free(p);
}
void ProbeNew() noexcept {
  char* volatile p = new (std::nothrow) char[16];
  delete[] p;
}
#else
constexpr void ProbeMalloc() noexcept {}
constexpr void ProbeNew() noexcept {}
#endif

}  // namespace

/// The object behind the opaque handle.
struct rtire_tyre {
  std::uint64_t magic = 0;         ///< kLiveMagic once constructed
  rtire::Tire tire{};
  std::uint64_t tag = 0;           ///< hash of the property text, the law and dt (state blobs)
  bool heap = false;               ///< from rtire_tyre_create
  /// The attached road (rtire_tyre_attach_road) with the tyre's contact, the grid hint and the
  /// envelope's working memory: rtire_tyre_step_road's, off its stack.
  rtire::RoadContact road{};
};

/// A road: a caller-memory grid, a host callback or a loaded OpenCRG file.
struct rtire_road {
  std::uint64_t magic = 0;                 ///< kLiveRoadMagic once built
  rtire::roads::Road road{};               ///< what a tyre steps on
  rtire::roads::GridRoad grid{};           ///< rtire_road_init_grid's view of the caller's heights
  rtire::crg::CrgRoad* file = nullptr;     ///< rtire_road_create_crg's (heap), the grid it views
  bool heap = false;                       ///< from rtire_road_create_crg
};

namespace {

// ---- the copies between the C structs and the C++ ones (port/capi/abi_fields.h) ---------------
// One function per struct, each the expansion of its table: a field of the C struct is copied
// from (or to) its C++ counterpart by the Copy overload of the pair's types.
void Copy(double from, double& to) noexcept { to = from; }
void Copy(bool from, bool& to) noexcept { to = from; }
void Copy(const rtire::Vec3& from, double (&to)[3]) noexcept {
  Eigen::Map<rtire::Vec3> to_map(to);
  to_map = from;
}
void Copy(const double (&from)[3], rtire::Vec3& to) noexcept { to = Eigen::Map<const rtire::Vec3>(from); }
// rtire_output.R_EW is column-major (R_EW[3 j + i] is row i, column j), as a Mat33 is stored.
void Copy(const rtire::Mat33& from, double (&to)[9]) noexcept {
  Eigen::Map<rtire::Mat33> to_map(to);
  to_map = from;
}
// rtire_wheel_input.R_EC is row-major (R_EC[3 i + j] is row i, column j).
void Copy(const double (&from)[9], rtire::Mat33RowMajor& to) noexcept {
  to = Eigen::Map<const rtire::Mat33RowMajor>(from);
}
void Copy(const rtire::Health& from, std::uint32_t& to) noexcept { to = from.bits; }

// The functions below take their two structs __restrict: the caller's struct never overlaps the
// C++ one, so the compiler may copy two doubles per instruction pair.
// Row macros of the tables: C++ to C (outputs, the default limits) and C to C++ (inputs).
#define RTIRE_TO_C(c_struct, c_field, cpp_field) Copy(from.cpp_field, to.c_field);
#define RTIRE_ZERO_IN_C(c_struct, c_field) to.c_field = 0;
#define RTIRE_FROM_C(c_struct, c_field, cpp_field) Copy(from.c_field, to.cpp_field);
#define RTIRE_NOT_IN_CPP(c_struct, c_field)

void CopyExtras(const rtire::ModelExtras& __restrict from, rtire_extras& __restrict to) noexcept {
  RTIRE_ABI_EXTRAS(RTIRE_TO_C, RTIRE_ZERO_IN_C)
}
void Copy(const rtire::ModelExtras& from, rtire_extras& to) noexcept { CopyExtras(from, to); }

void CopyForceOutput(const rtire::ForceOutput& __restrict from, rtire_force_output& __restrict to) noexcept {
  RTIRE_ABI_FORCE_OUTPUT(RTIRE_TO_C, RTIRE_ZERO_IN_C)
}

// What a C step reports: the step's output and its diagnostics (a C tyre asks for every group
// rtire_output holds: CDiagnostics). Without law_extras the contact's extras hold just the radii.
struct StepResult {
  const rtire::StepOutput& out;
  const rtire::StepDiagnostics& diag;
  bool law_extras;  ///< the tyre computes the law's extras (kDiagLawExtras)
  /// The source of rtire_output's contact row: the wrench, the extras and the health of the step.
  const StepResult& contact() const noexcept { return *this; }
};
void Copy(const StepResult& from, rtire_force_output& to) noexcept {
  to.Fx_N = from.out.contact.Fx_N;
  to.Fy_N = from.out.contact.Fy_N;
  to.Fz_N = from.out.contact.Fz_N;
  to.Mx_Nm = from.out.contact.Mx_Nm;
  to.My_Nm = from.out.contact.My_Nm;
  to.Mz_Nm = from.out.contact.Mz_Nm;
  if (from.law_extras) {
    CopyExtras(from.diag.extras, to.extras);
  } else {
    to.extras = rtire_extras{};
    to.extras.Re_m = from.out.Re_m;
    to.extras.Rl_m = from.out.Rl_m;
  }
  to.health = from.out.health.bits;  // every bit of the step
  to.reserved = 0;
}

void CopyStepOutput(const StepResult& from, rtire_output& __restrict to) noexcept {
  RTIRE_ABI_OUTPUT(RTIRE_TO_C, RTIRE_ZERO_IN_C)
}

void CopyWheelInput(const rtire_wheel_input& __restrict from, rtire::WheelInput& __restrict to) noexcept {
  RTIRE_ABI_WHEEL_INPUT(RTIRE_FROM_C, RTIRE_NOT_IN_CPP)
}

void CopySlipLevelInput(const rtire_slip_level_input& __restrict from,
                        rtire::SlipLevelInput& __restrict to) noexcept {
  RTIRE_ABI_SLIP_LEVEL_INPUT(RTIRE_FROM_C, RTIRE_NOT_IN_CPP)
}

void CopySlipInput(const rtire_slip_input& __restrict from, rtire::SlipInput& __restrict to) noexcept {
  RTIRE_ABI_SLIP_INPUT(RTIRE_FROM_C, RTIRE_NOT_IN_CPP)
}

void CopySlipLimits(const rtire::InputLimits& from, rtire_slip_limits& to) noexcept {
  RTIRE_ABI_SLIP_LIMITS(RTIRE_TO_C, RTIRE_ZERO_IN_C)
}
void CopySlipLimits(const rtire_slip_limits& from, rtire::InputLimits& to) noexcept {
  RTIRE_ABI_SLIP_LIMITS(RTIRE_FROM_C, RTIRE_NOT_IN_CPP)
}

void CopyWheelLimits(const rtire::WheelInputLimits& from, rtire_wheel_limits& to) noexcept {
  RTIRE_ABI_WHEEL_LIMITS(RTIRE_TO_C, RTIRE_ZERO_IN_C)
}
void CopyWheelLimits(const rtire_wheel_limits& from, rtire::WheelInputLimits& to) noexcept {
  RTIRE_ABI_WHEEL_LIMITS(RTIRE_FROM_C, RTIRE_NOT_IN_CPP)
}

void Copy(std::int32_t from, std::int32_t& to) noexcept { to = from; }
void CopyCams(const rtire::roads::CamGeometry& from, rtire_cams& to) noexcept {
  RTIRE_ABI_CAMS(RTIRE_TO_C, RTIRE_ZERO_IN_C)
}
void CopyCams(const rtire_cams& from, rtire::roads::CamGeometry& to) noexcept {
  RTIRE_ABI_CAMS(RTIRE_FROM_C, RTIRE_NOT_IN_CPP)
}

void CopyRingStructure(const rtire::RingStructure& from, rtire_ring_structure& to) noexcept {
  RTIRE_ABI_RING_STRUCTURE(RTIRE_TO_C, RTIRE_ZERO_IN_C)
}
void CopyRingStructure(const rtire_ring_structure& from, rtire::RingStructure& to) noexcept {
  RTIRE_ABI_RING_STRUCTURE(RTIRE_FROM_C, RTIRE_NOT_IN_CPP)
}

#undef RTIRE_TO_C
#undef RTIRE_ZERO_IN_C
#undef RTIRE_FROM_C
#undef RTIRE_NOT_IN_CPP

// ---- errors ----------------------------------------------------------------------------------
void CopyText(char* dst, std::size_t cap, std::string_view src) noexcept {
  const std::size_t n = src.size() < cap - 1 ? src.size() : cap - 1;
  if (n > 0) std::memcpy(dst, src.data(), n);
  dst[n] = '\0';
}

rtire_status Fail(rtire_error* err, rtire_status status, std::string_view message,
                  std::int32_t line = 0, std::int32_t column = 0,
                  std::string_view key = {}) noexcept {
  if (err != nullptr) {
    err->status = status;
    err->line = line;
    err->column = column;
    err->reserved = 0;
    CopyText(err->key, sizeof(err->key), key);
    CopyText(err->message, sizeof(err->message), message);
  }
  return status;
}

rtire_status Succeed(rtire_error* err) noexcept {
  if (err != nullptr) std::memset(err, 0, sizeof(*err));
  return RTIRE_OK;
}

rtire_status ToCStatus(rtire::Status s) noexcept {
  return static_cast<rtire_status>(static_cast<std::uint8_t>(s));
}

// ---- configuration ---------------------------------------------------------------------------
/// The C++ configuration of a C one; false (with the field's name) for an enum out of range.
// The C tyre's diagnostic groups: every field of rtire_output (the law's extras and dF_x/domega
// when the C configuration asks for them).
std::uint32_t CDiagnostics(bool linearise_spin, bool law_extras) noexcept {
  return rtire::kDiagContact | rtire::kDiagSlips | (law_extras ? rtire::kDiagLawExtras : 0u) |
         (linearise_spin ? rtire::kDiagSpinLinearisation : 0u);
}

/// Every number of a ring structure finite (PrepareRing reads a NaN total as "the law's").
bool RingStructureFinite(const rtire_ring_structure& r) noexcept {
  bool finite = true;
#define RTIRE_FINITE_ROW(c_struct, c_field, cpp_field) finite = finite && std::isfinite(r.c_field);
#define RTIRE_NO_ROW(c_struct, c_field)
  RTIRE_ABI_RING_STRUCTURE(RTIRE_FINITE_ROW, RTIRE_NO_ROW)
#undef RTIRE_FINITE_ROW
#undef RTIRE_NO_ROW
  return finite;
}

/// Value domains are Tire::Configure's to check.
bool FromC(const rtire_config& c, rtire::TireConfig& o, const char*& bad_field) noexcept {
  if (c.shape != RTIRE_SHAPE_DISC && c.shape != RTIRE_SHAPE_TOROIDAL) return bad_field = "shape", false;
  o.shape = c.shape == RTIRE_SHAPE_DISC ? rtire::ContactShape::kDisc : rtire::ContactShape::kToroidal;
  o.transient = c.transient;
  o.continuous_touchdown = c.continuous_touchdown;
  o.diagnostics = CDiagnostics(c.linearise_spin, c.law_extras);
  o.crown_radius_m = c.crown_radius_m;
  o.v_low_mps = c.v_low_mps;
  o.lowspeed_zeta = c.lowspeed_zeta;
  o.lowspeed_damping_Nspm = c.lowspeed_damping_Nspm;
  o.v_eps_mps = c.v_eps_mps;
  o.gravity_mps2 = c.gravity_mps2;
  o.road = rtire::RoadPlane{c.road_height_m, c.road_grade_rad, c.road_heading_rad, c.road_mu_scale};
  CopySlipLimits(c.slip_limits, o.slip_limits);
  CopyWheelLimits(c.wheel_limits, o.wheel_limits);
  if (c.contact != RTIRE_CONTACT_POINT && c.contact != RTIRE_CONTACT_ENVELOPE) return bad_field = "contact", false;
  o.contact.method =
      c.contact == RTIRE_CONTACT_POINT ? rtire::roads::ContactMethod::kPoint : rtire::roads::ContactMethod::kEnvelope;
  o.contact.cams_given = c.cams_given;
  CopyCams(c.cams, o.contact.cams);
  switch (c.ring) {
    case RTIRE_RING_AS_MODEL: o.ring = rtire::RingMode::kAsModel; break;
    case RTIRE_RING_OFF: o.ring = rtire::RingMode::kOff; break;
    case RTIRE_RING_ON: o.ring = rtire::RingMode::kOn; break;
    default: return bad_field = "ring", false;
  }
  if (c.ring_structure_given) {
    CopyRingStructure(c.ring_structure, o.ring_structure);
    if (!RingStructureFinite(c.ring_structure)) return bad_field = "ring_structure", false;
  }
  return true;
}

/// dt in whole nanoseconds; false unless finite, > 0 and <= 1 s.
bool DtFromSeconds(double dt_s, rtire::Dt& dt) noexcept {
  if (!(dt_s > 0.0) || !(dt_s <= kMaxDt_s)) return false;
  const double ns = dt_s * 1e9;
  const auto whole = static_cast<std::int64_t>(ns + 0.5);
  if (whole < 1) return false;
  dt.ns = whole;
  return true;
}

// ---- the state blob's tag and checksum: FNV-1a 64 (rtire/fnv1a.h) -------------------------
using rtire::Fnv1a64;

/// The mounting side of a C one; false for a value out of range.
bool SideFromC(std::int32_t side, rtire::mf::Side& out) noexcept {
  switch (side) {
    case RTIRE_SIDE_AS_FILE: out = rtire::mf::Side::kAsFile; return true;
    case RTIRE_SIDE_LEFT: out = rtire::mf::Side::kLeft; return true;
    case RTIRE_SIDE_RIGHT: out = rtire::mf::Side::kRight; return true;
    default: return false;
  }
}

std::int32_t SideToC(rtire::mf::Side side) noexcept {
  return side == rtire::mf::Side::kLeft ? RTIRE_SIDE_LEFT
         : side == rtire::mf::Side::kRight ? RTIRE_SIDE_RIGHT
                                           : RTIRE_SIDE_AS_FILE;
}

/// The state blob's tag: the text, the law, dt and (when mounted on a side) the side, so that a
/// left tyre's state is not restored into a right one. As-file tyres hash no side. A tyre on the
/// rigid ring hashes that and, when its law takes the given structure, the structure's numbers
/// (`ring_given`; nullptr: the file's own): a relaxation tyre's state is not a ring tyre's.
std::uint64_t TyreTag(std::string_view text, rtire::ModelKind kind, rtire::Dt dt, std::int32_t side, bool ring,
                      const rtire_ring_structure* ring_given) noexcept {
  std::uint64_t h = Fnv1a64(text.data(), text.size());
  const auto k = static_cast<std::uint8_t>(kind);
  h = Fnv1a64(&k, sizeof k, h);
  h = Fnv1a64(&dt.ns, sizeof dt.ns, h);
  if (side != RTIRE_SIDE_AS_FILE) h = Fnv1a64(&side, sizeof side, h);
  if (ring) {
    const std::uint8_t on = 1;
    h = Fnv1a64(&on, sizeof on, h);
    static_assert(sizeof(rtire_ring_structure) == 16 * sizeof(double), "rtire_ring_structure: doubles, no padding");
    if (ring_given != nullptr) h = Fnv1a64(ring_given, sizeof *ring_given, h);
  }
  return h;
}

struct StateBlob {
  std::uint32_t magic;     ///< kStateMagic
  std::uint32_t version;   ///< kStateVersion
  std::uint64_t size;      ///< sizeof(StateBlob)
  std::uint64_t tag;       ///< rtire_tyre::tag of the tyre it came from
  rtire::TireState state;
  std::uint64_t checksum;  ///< Fnv1a of every byte before it
};
static_assert(std::is_trivially_copyable_v<StateBlob>, "the blob is copied as bytes");
// No padding anywhere (the checksum covers every byte, so none may be indeterminate).
static_assert(sizeof(rtire::TireState) == sizeof(std::int64_t) + sizeof(rtire::Deflection) +
                                              sizeof(rtire::HeldWrench) + 2 * sizeof(std::uint32_t) +
                                              sizeof(rtire::RingState),
              "TireState has padding");
static_assert(sizeof(StateBlob) == 4 + 4 + 8 + 8 + sizeof(rtire::TireState) + 8, "StateBlob has padding");
constexpr std::size_t kChecksummed = offsetof(StateBlob, checksum);

bool Live(const rtire_tyre* t) noexcept { return t != nullptr && t->magic == kLiveMagic; }

bool Aligned(const void* p, std::size_t align) noexcept {
  return reinterpret_cast<std::uintptr_t>(p) % align == 0u;
}
bool LiveRoad(const rtire_road* r) noexcept { return r != nullptr && r->magic == kLiveRoadMagic; }

/// The border mode of a C one; false for a value out of range.
bool BorderFromC(std::int32_t mode, rtire::roads::BorderMode& out) noexcept {
  if (mode < RTIRE_BORDER_NONE || mode > RTIRE_BORDER_REFLECT) return false;
  out = static_cast<rtire::roads::BorderMode>(mode);  // the same codes (OpenCRG's)
  return true;
}
static_assert(static_cast<int>(rtire::roads::BorderMode::kReflect) == RTIRE_BORDER_REFLECT &&
                  static_cast<int>(rtire::roads::BorderMode::kKeepLast) == RTIRE_BORDER_KEEP_LAST,
              "rtire_grid's border codes are the core's");

/// The road storage checks of the init functions: a constructed road in `storage`, or a status.
rtire_status PlaceRoad(void* storage, std::size_t storage_size, rtire_road** out_road, rtire_error* err,
                       rtire_road*& road) noexcept {
  if (out_road != nullptr) *out_road = nullptr;
  if (storage == nullptr || out_road == nullptr) {
    return Fail(err, RTIRE_NULL_ARGUMENT, "storage and out_road must not be NULL");
  }
  if (storage_size < sizeof(rtire_road)) {
    return Fail(err, RTIRE_BUFFER_TOO_SMALL, "storage smaller than rtire_road_storage_size()");
  }
  if (!Aligned(storage, alignof(rtire_road))) {
    return Fail(err, RTIRE_MISALIGNED, "storage not aligned to rtire_road_storage_align()");
  }
  road = new (storage) rtire_road{};
  return RTIRE_OK;
}

/// The core grid of a C description; the name of the first field out of its domain otherwise.
bool GridFromC(const rtire_grid& c, rtire::roads::GridRoad& g, const char*& bad_field) noexcept {
  if (c.z_m == nullptr) return bad_field = "z_m", false;
  if (!std::isfinite(c.heading_rad) || std::abs(c.heading_rad) > 1e6) return bad_field = "heading_rad", false;
  if (!BorderFromC(c.border_u, g.border_u)) return bad_field = "border_u", false;
  if (!BorderFromC(c.border_v, g.border_v)) return bad_field = "border_v", false;
  // The sizes in int64: n_u * n_v of two int32 overflows int32.
  if (c.n_u < 2 || c.n_v < 2 || static_cast<std::int64_t>(c.n_u) * c.n_v > rtire::crg::kMaxCells) {
    return bad_field = c.n_u < 2 ? "n_u" : "n_v", false;
  }
  g.n_u = c.n_u;
  g.n_v = c.n_v;
  g.u_first_m = c.u_first_m;
  g.u_inc_m = c.u_inc_m;
  g.v_first_m = c.v_first_m;
  g.v_inc_m = c.v_inc_m;
  g.z_f64_m = c.z_m;
  g.x0_m = c.x0_m;
  g.y0_m = c.y0_m;
  double sin_h = 0, cos_h = 1;
  rtire::rmath::SinCos(c.heading_rad, sin_h, cos_h);
  g.cos_phi0 = g.cos_phi_end = cos_h;
  g.sin_phi0 = g.sin_phi_end = sin_h;
  g.mu_scale = c.mu_scale;
  return true;
}


/// Parses, loads and configures into the constructed tyre `t`, with `doc` as scratch.
rtire_status Build(rtire_tyre& t, std::string_view text, const rtire_config* config, double dt_s,
                   rtire::tir::Document& doc, rtire_error* err) noexcept {
  const rtire_config cfg_c = config != nullptr ? *config : rtire_config_default();
  rtire::TireConfig cfg;
  const char* bad_field = "";
  if (!FromC(cfg_c, cfg, bad_field)) {
    return Fail(err, RTIRE_INVALID_ARGUMENT, "config field out of range", 0, 0, bad_field);
  }
  rtire::mf::Side side = rtire::mf::Side::kAsFile;
  if (!SideFromC(cfg_c.side, side)) {
    return Fail(err, RTIRE_INVALID_ARGUMENT, "config field out of range", 0, 0, "side");
  }
  rtire::Dt dt;
  if (!DtFromSeconds(dt_s, dt)) {
    return Fail(err, RTIRE_INVALID_ARGUMENT, "dt_s must be finite, > 0 and <= 1 s", 0, 0, "dt_s");
  }
  const rtire::tir::ParseError pe = doc.Parse(text);
  if (pe.status != rtire::Status::kOk) {
    return Fail(err, ToCStatus(pe.status), pe.message, pe.line, pe.column, pe.key);
  }
  rtire::Model model;
  rtire::LoadError le;
  const rtire::Status ls = rtire::LoadModel(doc, model, le);
  if (ls != rtire::Status::kOk) return Fail(err, ToCStatus(ls), le.message, le.line, 0, le.key);
  if (cfg.contact.method == rtire::roads::ContactMethod::kEnvelope && !cfg.contact.cams_given) {
    // The envelope's factors from the text's [CONTACT_PATCH] keys (MFeval's placeholders where absent).
    const rtire::Status ps = rtire::ReadContactPatch(doc, cfg.contact.factors, cfg.contact.fz_nominal_N, le);
    if (ps != rtire::Status::kOk) return Fail(err, ToCStatus(ps), le.message, le.line, 0, le.key);
  }
  (void)rtire::MountOnSide(model, side);  // a law without sidedness stays as it is
  // The ring's structure: the file's (a Magic Formula file's keys) or the one given; a law whose
  // file has none takes the ring only with a structure given, not MFeval's placeholders unasked.
  const bool own_structure = rtire::ModelCarriesRingStructure(model);
  if (cfg.ring == rtire::RingMode::kOn && !own_structure && !cfg_c.ring_structure_given) {
    return Fail(err, RTIRE_INVALID_PARAMETER,
                "ring on: the law's file has no [STRUCTURAL]/[INERTIA] keys; give ring_structure (ring_structure_given)",
                0, 0, "ring_structure");
  }
  const rtire::Status cs = t.tire.Configure(model, cfg, dt);
  if (cs != rtire::Status::kOk) {
    const bool ring_wanted =
        cfg.ring == rtire::RingMode::kOn || (cfg.ring == rtire::RingMode::kAsModel && rtire::ModelAsksForRing(model));
    if (ring_wanted) {
      return Fail(err, ToCStatus(cs),
                  "the runtime rejected the configuration, the law's geometry or the rigid ring's structure (out of "
                  "its domain, a sidewall not stiffer than its total, a loaded mode at or above 1/(2 dt))",
                  0, 0, own_structure ? "[STRUCTURAL]" : "ring_structure");
    }
    return Fail(err, ToCStatus(cs), "the runtime rejected the configuration or the law's geometry");
  }
  const bool ring = t.tire.ring().active;
  t.tag = TyreTag(text, model.kind, dt, cfg_c.side, ring, ring && !own_structure ? &cfg_c.ring_structure : nullptr);
  return Succeed(err);
}

// The step's result is the C++ StepStatus, value for value.
static_assert(RTIRE_STEP_ACCEPTED == static_cast<int>(rtire::StepStatus::kAccepted) &&
                  RTIRE_STEP_REJECTED_HELD == static_cast<int>(rtire::StepStatus::kRejectedHeld) &&
                  RTIRE_STEP_NOT_CONFIGURED == static_cast<int>(rtire::StepStatus::kUnconfigured),
              "rtire_step_result mirrors rtire::StepStatus");
constexpr bool SameBit(std::uint32_t c, rtire::Health::Bit cpp) { return c == static_cast<std::uint32_t>(cpp); }
static_assert(SameBit(RTIRE_HEALTH_NONFINITE_INPUT, rtire::Health::kNonFiniteInput) &&
                  SameBit(RTIRE_HEALTH_INPUT_CLAMPED, rtire::Health::kInputClamped) &&
                  SameBit(RTIRE_HEALTH_AIRBORNE, rtire::Health::kAirborne) &&
                  SameBit(RTIRE_HEALTH_LOW_SPEED, rtire::Health::kLowSpeed) &&
                  SameBit(RTIRE_HEALTH_SATURATED, rtire::Health::kSaturated) &&
                  SameBit(RTIRE_HEALTH_FRICTION_FLOORED, rtire::Health::kFrictionFloored) &&
                  SameBit(RTIRE_HEALTH_DEGENERATE_GEOMETRY, rtire::Health::kDegenerateGeometry) &&
                  SameBit(RTIRE_HEALTH_UNSTABLE, rtire::Health::kUnstable) &&
                  SameBit(RTIRE_HEALTH_REJECTED, rtire::Health::kRejected),
              "the health bits are the C++ ones");
rtire_step_result ToC(rtire::StepStatus s) noexcept { return static_cast<rtire_step_result>(s); }

bool LawExtras(const rtire_tyre& tyre) noexcept {
  return (tyre.tire.config().diagnostics & rtire::kDiagLawExtras) != 0;
}
// The tyre's last step: its own output and diagnostics (nothing constructed per call).
StepResult Result(const rtire_tyre& tyre) noexcept {
  const rtire::StepOutput& o = tyre.tire.output();
  const rtire::StepDiagnostics& d = tyre.tire.diagnostics();
  return StepResult{o, d, LawExtras(tyre)};
}

}  // namespace

extern "C" {

const char* rtire_version(void) { return RTIRE_VERSION_STRING; }

int32_t rtire_abi_version(void) { return RTIRE_ABI_VERSION; }

const char* rtire_status_name(rtire_status status) {
  switch (status) {
    case RTIRE_OK: return "ok";
    case RTIRE_INVALID_ARGUMENT: return "invalid argument";
    case RTIRE_PARSE_ERROR: return "parse error";
    case RTIRE_MISSING_KEY: return "missing key";
    case RTIRE_INVALID_PARAMETER: return "invalid parameter";
    case RTIRE_UNSUPPORTED: return "unsupported";
    case RTIRE_CAPACITY_EXCEEDED: return "capacity exceeded";
    case RTIRE_NON_FINITE: return "non-finite value";
    case RTIRE_NULL_ARGUMENT: return "null argument";
    case RTIRE_BUFFER_TOO_SMALL: return "buffer too small";
    case RTIRE_MISALIGNED: return "misaligned storage";
    case RTIRE_FILE_ERROR: return "file error";
    case RTIRE_OUT_OF_MEMORY: return "out of memory";
    case RTIRE_STATE_VERSION: return "state of another version";
    case RTIRE_STATE_MODEL: return "state of another tyre";
    case RTIRE_STATE_CORRUPT: return "corrupt state";
    case RTIRE_NOT_CONFIGURED: return "not configured";
    default: return "unknown status";
  }
}

const char* rtire_health_bit_name(uint32_t bit) {
  switch (bit) {
    case RTIRE_HEALTH_NONFINITE_INPUT: return "nonfinite_input";
    case RTIRE_HEALTH_INPUT_CLAMPED: return "input_clamped";
    case RTIRE_HEALTH_AIRBORNE: return "airborne";
    case RTIRE_HEALTH_LOW_SPEED: return "low_speed";
    case RTIRE_HEALTH_SATURATED: return "saturated";
    case RTIRE_HEALTH_FRICTION_FLOORED: return "friction_floored";
    case RTIRE_HEALTH_DEGENERATE_GEOMETRY: return "degenerate_geometry";
    case RTIRE_HEALTH_UNSTABLE: return "unstable";
    case RTIRE_HEALTH_REJECTED: return "rejected";
    default: return "";
  }
}

const char* rtire_step_result_name(rtire_step_result result) {
  switch (result) {
    case RTIRE_STEP_ACCEPTED: return "accepted";
    case RTIRE_STEP_REJECTED_HELD: return "rejected-held";
    case RTIRE_STEP_NOT_CONFIGURED: return "not-configured";
    case RTIRE_STEP_BAD_ARGUMENT: return "bad-argument";
    default: return "unknown";
  }
}

rtire_config rtire_config_default(void) {
  const rtire::TireConfig d{};
  rtire_config c{};
  c.shape = d.shape == rtire::ContactShape::kDisc ? RTIRE_SHAPE_DISC : RTIRE_SHAPE_TOROIDAL;
  c.transient = d.transient;
  c.continuous_touchdown = d.continuous_touchdown;
  c.linearise_spin = (d.diagnostics & rtire::kDiagSpinLinearisation) != 0;
  c.law_extras = (d.diagnostics & rtire::kDiagLawExtras) != 0;
  c.crown_radius_m = d.crown_radius_m;
  c.v_low_mps = d.v_low_mps;
  c.lowspeed_zeta = d.lowspeed_zeta;
  c.lowspeed_damping_Nspm = d.lowspeed_damping_Nspm;
  c.v_eps_mps = d.v_eps_mps;
  c.gravity_mps2 = d.gravity_mps2;
  c.road_height_m = d.road.height_m;
  c.road_grade_rad = d.road.grade_rad;
  c.road_heading_rad = d.road.heading_rad;
  c.road_mu_scale = d.road.mu_scale;
  CopySlipLimits(d.slip_limits, c.slip_limits);
  CopyWheelLimits(d.wheel_limits, c.wheel_limits);
  c.side = RTIRE_SIDE_AS_FILE;
  c.contact = d.contact.method == rtire::roads::ContactMethod::kPoint ? RTIRE_CONTACT_POINT : RTIRE_CONTACT_ENVELOPE;
  c.cams_given = d.contact.cams_given;
  CopyCams(d.contact.cams, c.cams);
  c.ring = d.ring == rtire::RingMode::kOff ? RTIRE_RING_OFF
           : d.ring == rtire::RingMode::kOn ? RTIRE_RING_ON
                                            : RTIRE_RING_AS_MODEL;
  c.ring_structure_given = false;
  CopyRingStructure(d.ring_structure, c.ring_structure);
  return c;
}

size_t rtire_tyre_storage_size(void) { return sizeof(rtire_tyre); }
size_t rtire_tyre_storage_align(void) { return alignof(rtire_tyre); }
size_t rtire_parse_workspace_size(void) { return sizeof(rtire::tir::Document) + alignof(rtire::tir::Document); }

rtire_status rtire_tyre_init(void* storage, size_t storage_size, const char* tir, size_t tir_len,
                             const rtire_config* config, double dt_s, void* workspace,
                             size_t workspace_size, rtire_tyre** out_tyre, rtire_error* error) {
  ProbeMalloc();
  if (out_tyre != nullptr) *out_tyre = nullptr;
  if (storage == nullptr || tir == nullptr || workspace == nullptr || out_tyre == nullptr) {
    return Fail(error, RTIRE_NULL_ARGUMENT, "storage, tir, workspace and out_tyre must not be NULL");
  }
  if (storage_size < sizeof(rtire_tyre)) {
    return Fail(error, RTIRE_BUFFER_TOO_SMALL, "storage smaller than rtire_tyre_storage_size()");
  }
  if (!Aligned(storage, alignof(rtire_tyre))) {
    return Fail(error, RTIRE_MISALIGNED, "storage not aligned to rtire_tyre_storage_align()");
  }
  // The workspace need not be aligned: the Document is placed at its first aligned address.
  const std::size_t doc_align = alignof(rtire::tir::Document);
  const std::size_t skip = (doc_align - reinterpret_cast<std::uintptr_t>(workspace) % doc_align) % doc_align;
  if (workspace_size < skip + sizeof(rtire::tir::Document)) {
    return Fail(error, RTIRE_BUFFER_TOO_SMALL, "workspace smaller than rtire_parse_workspace_size()");
  }
  auto* t = new (storage) rtire_tyre{};
  t->magic = kLiveMagic;
  auto* doc = new (static_cast<char*>(workspace) + skip) rtire::tir::Document{};
  const rtire_status s = Build(*t, std::string_view(tir, tir_len), config, dt_s, *doc, error);
  doc->~Document();
  if (s == RTIRE_OK) *out_tyre = t;
  return s;
}

rtire_status rtire_tyre_create(const char* spec, const rtire_config* config, double dt_s,
                               rtire_tyre** out_tyre, rtire_error* error) {
  if (out_tyre != nullptr) *out_tyre = nullptr;
  if (spec == nullptr || out_tyre == nullptr) {
    return Fail(error, RTIRE_NULL_ARGUMENT, "spec and out_tyre must not be NULL");
  }
  // The text: a built-in's static string, or the file read into a temporary buffer.
  constexpr std::string_view kBuiltin = "builtin:";
  const std::string_view spec_view(spec);
  std::string_view text;
  rtire::port::FileBuffer file;  // freed on return: the tyre keeps no copy of its text
  if (spec_view.substr(0, kBuiltin.size()) == kBuiltin) {
    const rtire::BuiltinTyre* b = rtire::FindBuiltinTyre(spec_view.substr(kBuiltin.size()));
    if (b == nullptr) return Fail(error, RTIRE_FILE_ERROR, "no such built-in tyre", 0, 0, spec_view);
    text = b->text;
  } else {
    const rtire::port::FileStatus fs = file.Read(spec);
    if (fs == rtire::port::FileStatus::kOutOfMemory) {
      return Fail(error, RTIRE_OUT_OF_MEMORY, "cannot allocate the file buffer", 0, 0, spec_view);
    }
    if (fs != rtire::port::FileStatus::kOk) {
      return Fail(error, RTIRE_FILE_ERROR, rtire::port::ToString(fs), 0, 0, spec_view);
    }
    text = file.text();
  }
  void* storage = std::aligned_alloc(alignof(rtire_tyre), (sizeof(rtire_tyre) + alignof(rtire_tyre) - 1) /
                                                              alignof(rtire_tyre) * alignof(rtire_tyre));
  const std::size_t ws_size = rtire_parse_workspace_size();
  void* workspace = std::malloc(ws_size);
  rtire_status s = RTIRE_OUT_OF_MEMORY;
  rtire_tyre* t = nullptr;
  if (storage == nullptr || workspace == nullptr) {
    Fail(error, s, "cannot allocate the tyre");
  } else {
    s = rtire_tyre_init(storage, sizeof(rtire_tyre), text.data(), text.size(), config, dt_s,
                        workspace, ws_size, &t, error);
  }
  std::free(workspace);
  if (s != RTIRE_OK) {
    if (storage != nullptr && Live(static_cast<rtire_tyre*>(storage))) {
      static_cast<rtire_tyre*>(storage)->~rtire_tyre();
    }
    std::free(storage);
    return s;
  }
  t->heap = true;
  *out_tyre = t;
  return RTIRE_OK;
}

void rtire_tyre_destroy(rtire_tyre* tyre) {
  if (!Live(tyre) || !tyre->heap) return;
  tyre->magic = 0;
  tyre->~rtire_tyre();
  std::free(tyre);
}

size_t rtire_builtin_count(void) { return rtire::kBuiltinTyreCount; }

const char* rtire_builtin_name(size_t i) {
  return i < rtire::kBuiltinTyreCount ? rtire::kBuiltinTyres[i].name : nullptr;
}

const char* rtire_tyre_model_name(const rtire_tyre* tyre) {
  if (!Live(tyre) || !tyre->tire.configured()) return "none";
  return rtire::ModelName(tyre->tire.model().kind);
}

rtire_status rtire_tyre_geometry(const rtire_tyre* tyre, rtire_geometry* out) {
  if (!Live(tyre) || out == nullptr) return RTIRE_NULL_ARGUMENT;
  if (!tyre->tire.configured()) return RTIRE_NOT_CONFIGURED;
  const rtire::Model& m = tyre->tire.model();
  const rtire::ModelGeometry g = rtire::Geometry(m);
  *out = rtire_geometry{g.R0_m, g.width_m, g.Kz_Npm, g.Cz_Nspm, g.Fz_rated_N, SideToC(rtire::MountedSide(m)), 0};
  return RTIRE_OK;
}

rtire_status rtire_tyre_loaded_radius(const rtire_tyre* tyre, double Fz_N, double* Rl_m) {
  if (!Live(tyre) || Rl_m == nullptr) return RTIRE_NULL_ARGUMENT;
  if (!tyre->tire.configured()) return RTIRE_NOT_CONFIGURED;
  const rtire::Model& m = tyre->tire.model();
  const double R0 = rtire::Geometry(m).R0_m;
  const rtire::SlipInput rest{};  // as the step's vertical load: no spin, no camber
  auto load = [&m, &rest](double pen_m) { return static_cast<double>(rtire::VerticalForce(m, pen_m, 0, rest)); };
  if (!(Fz_N >= 0.0) || !std::isfinite(Fz_N) || !(load(R0) >= Fz_N)) return RTIRE_INVALID_ARGUMENT;
  double lo = 0, hi = R0;  // load(lo) <= Fz_N <= load(hi): the vertical law rises with penetration
  while (hi - lo > 1e-12) {
    const double mid = 0.5 * (lo + hi);
    (load(mid) < Fz_N ? lo : hi) = mid;
  }
  *Rl_m = R0 - 0.5 * (lo + hi);
  return RTIRE_OK;
}

double rtire_tyre_dt(const rtire_tyre* tyre) {
  return Live(tyre) && tyre->tire.configured() ? static_cast<double>(tyre->tire.dt().ns) * 1e-9 : 0.0;
}

double rtire_tyre_time(const rtire_tyre* tyre) {
  return Live(tyre) && tyre->tire.configured() ? tyre->tire.time_s() : 0.0;
}

rtire_status rtire_tyre_reset(rtire_tyre* tyre) {
  if (!Live(tyre)) return RTIRE_NULL_ARGUMENT;
  if (!tyre->tire.configured()) return RTIRE_NOT_CONFIGURED;
  tyre->tire.Reset();
  return RTIRE_OK;
}

rtire_step_result rtire_tyre_step(rtire_tyre* tyre, const rtire_wheel_input* in, rtire_output* out) {
  ProbeNew();
  if (tyre == nullptr || in == nullptr || out == nullptr) return RTIRE_STEP_BAD_ARGUMENT;
  rtire::WheelInput wheel;
  CopyWheelInput(*in, wheel);
  const rtire::StepStatus s = tyre->tire.Step(wheel);  // into the tyre's own output
  CopyStepOutput(Result(*tyre), *out);
  return ToC(s);
}

rtire_step_result rtire_tyre_step_slip(rtire_tyre* tyre, const rtire_slip_level_input* in,
                                       rtire_output* out) {
  if (tyre == nullptr || in == nullptr || out == nullptr) return RTIRE_STEP_BAD_ARGUMENT;
  rtire::SlipLevelInput slip;
  CopySlipLevelInput(*in, slip);
  const rtire::StepStatus s = tyre->tire.StepSlip(slip);  // into the tyre's own output
  CopyStepOutput(Result(*tyre), *out);
  return ToC(s);
}

rtire_status rtire_evaluate(const rtire_tyre* tyre, const rtire_slip_input* in, rtire_force_output* out) {
  if (!Live(tyre) || in == nullptr || out == nullptr) return RTIRE_NULL_ARGUMENT;
  if (!tyre->tire.configured()) return RTIRE_NOT_CONFIGURED;
  const rtire::Model& m = tyre->tire.model();
  rtire::SlipInput s;
  CopySlipInput(*in, s);  // the ISO slip, as every law takes it
  const rtire::Outputs what = LawExtras(*tyre) ? rtire::Outputs::kAll : rtire::Outputs::kWrench;
  CopyForceOutput(rtire::Evaluate(m, rtire::MakeSteadyState(s), what), *out);
  return RTIRE_OK;
}

size_t rtire_tyre_state_size(void) { return sizeof(StateBlob); }

rtire_status rtire_tyre_get_state(const rtire_tyre* tyre, void* buf, size_t buf_size) {
  if (!Live(tyre) || buf == nullptr) return RTIRE_NULL_ARGUMENT;
  if (!tyre->tire.configured()) return RTIRE_NOT_CONFIGURED;
  if (buf_size < sizeof(StateBlob)) return RTIRE_BUFFER_TOO_SMALL;
  StateBlob b;
  b.magic = kStateMagic;
  b.version = kStateVersion;
  b.size = sizeof(StateBlob);
  b.tag = tyre->tag;
  b.state = tyre->tire.state();
  b.checksum = Fnv1a64(&b, kChecksummed);
  std::memcpy(buf, &b, sizeof b);
  return RTIRE_OK;
}

rtire_status rtire_tyre_set_state(rtire_tyre* tyre, const void* buf, size_t buf_size) {
  if (!Live(tyre) || buf == nullptr) return RTIRE_NULL_ARGUMENT;
  if (!tyre->tire.configured()) return RTIRE_NOT_CONFIGURED;
  if (buf_size < sizeof(StateBlob)) return RTIRE_STATE_CORRUPT;  // truncated
  StateBlob b;
  std::memcpy(&b, buf, sizeof b);
  if (b.magic != kStateMagic) return RTIRE_STATE_CORRUPT;
  if (b.version != kStateVersion) return RTIRE_STATE_VERSION;
  if (b.size != sizeof(StateBlob)) return RTIRE_STATE_CORRUPT;
  if (b.checksum != Fnv1a64(&b, kChecksummed)) return RTIRE_STATE_CORRUPT;
  if (b.tag != tyre->tag) return RTIRE_STATE_MODEL;
  if (b.state.tick < 0) return RTIRE_STATE_CORRUPT;
  tyre->tire.Restore(b.state);
  return RTIRE_OK;
}

size_t rtire_road_storage_size(void) { return sizeof(rtire_road); }
size_t rtire_road_storage_align(void) { return alignof(rtire_road); }

rtire_status rtire_road_init_grid(void* storage, size_t storage_size, const rtire_grid* grid, rtire_road** out_road,
                                  rtire_error* error) {
  ProbeMalloc();
  rtire_road* road = nullptr;
  if (grid == nullptr) {
    if (out_road != nullptr) *out_road = nullptr;
    return Fail(error, RTIRE_NULL_ARGUMENT, "grid must not be NULL");
  }
  if (const rtire_status s = PlaceRoad(storage, storage_size, out_road, error, road); s != RTIRE_OK) return s;
  const char* bad_field = "";
  if (!GridFromC(*grid, road->grid, bad_field) || rtire::roads::PrepareGrid(road->grid) != rtire::Status::kOk) {
    // PrepareGrid's checks (increments > 0 and finite, friction >= 0, finite numbers) name no field.
    return Fail(error, RTIRE_INVALID_ARGUMENT, "grid description out of its domain", 0, 0,
                *bad_field != '\0' ? bad_field : "grid");
  }
  road->road = rtire::roads::MakeGridRoad(road->grid);
  road->magic = kLiveRoadMagic;
  *out_road = road;
  return Succeed(error);
}

rtire_status rtire_road_init_host(void* storage, size_t storage_size, rtire_host_road_fn fn, void* context,
                                  rtire_road** out_road, rtire_error* error) {
  ProbeMalloc();
  rtire_road* road = nullptr;
  if (fn == nullptr) {
    if (out_road != nullptr) *out_road = nullptr;
    return Fail(error, RTIRE_NULL_ARGUMENT, "fn must not be NULL");
  }
  if (const rtire_status s = PlaceRoad(storage, storage_size, out_road, error, road); s != RTIRE_OK) return s;
  static_assert(std::is_same_v<rtire_host_road_fn, rtire::roads::HostRoadFn>, "the host road is the core's");
  road->road = rtire::roads::MakeHostRoad(fn, context);
  road->magic = kLiveRoadMagic;
  *out_road = road;
  return Succeed(error);
}

rtire_status rtire_road_create_crg(const char* path, bool default_modifiers, rtire_road** out_road,
                                   rtire_error* error) {
  if (out_road != nullptr) *out_road = nullptr;
  if (path == nullptr || out_road == nullptr) return Fail(error, RTIRE_NULL_ARGUMENT, "path and out_road must not be NULL");
  auto* road = new (std::nothrow) rtire_road{};
  auto* file = new (std::nothrow) rtire::crg::CrgRoad{};
  if (road == nullptr || file == nullptr) {
    delete road;
    delete file;
    return Fail(error, RTIRE_OUT_OF_MEMORY, "cannot allocate the road");
  }
  char message[sizeof(rtire_error::message)];
  if (!file->LoadFileNoThrow(path, default_modifiers, message, sizeof message)) {
    delete road;
    delete file;
    return Fail(error, RTIRE_FILE_ERROR, message, 0, 0, path);
  }
  road->file = file;
  road->road = rtire::roads::MakeGridRoad(file->grid());
  road->heap = true;
  road->magic = kLiveRoadMagic;
  *out_road = road;
  return Succeed(error);
}

void rtire_road_destroy(rtire_road* road) {
  if (!LiveRoad(road) || !road->heap) return;
  road->magic = 0;
  delete road->file;
  delete road;
}

rtire_status rtire_road_query(const rtire_road* road, double x_m, double y_m, double* z_m, double normal_E[3],
                              double* mu_scale) {
  if (!LiveRoad(road) || z_m == nullptr || normal_E == nullptr || mu_scale == nullptr) return RTIRE_NULL_ARGUMENT;
  rtire::roads::RoadPoint p;
  const rtire::Status s = rtire::roads::QueryRoad(road->road, x_m, y_m, p);
  if (s != rtire::Status::kOk) return ToCStatus(s);
  *z_m = p.z_m;
  normal_E[0] = p.normal_E.x();
  normal_E[1] = p.normal_E.y();
  normal_E[2] = p.normal_E.z();
  *mu_scale = p.mu_scale;
  return RTIRE_OK;
}

rtire_status rtire_tyre_attach_road(rtire_tyre* tyre, const rtire_road* road) {
  if (!Live(tyre)) return RTIRE_NULL_ARGUMENT;
  if (!tyre->tire.configured()) return RTIRE_NOT_CONFIGURED;
  if (road == nullptr) {  // detach
    tyre->road.road = nullptr;
    tyre->road.own_ready = false;
    return RTIRE_OK;
  }
  if (!LiveRoad(road)) return RTIRE_INVALID_ARGUMENT;
  return ToCStatus(tyre->tire.AttachRoad(road->road, tyre->road));
}

rtire_step_result rtire_tyre_step_road(rtire_tyre* tyre, const rtire_wheel_input* in, rtire_output* out) {
  ProbeNew();
  if (tyre == nullptr || in == nullptr || out == nullptr) return RTIRE_STEP_BAD_ARGUMENT;
  rtire::WheelInput wheel;
  CopyWheelInput(*in, wheel);
  const rtire::StepStatus s = tyre->tire.Step(wheel, tyre->road);  // into the tyre's own output
  CopyStepOutput(Result(*tyre), *out);
  return ToC(s);
}

}  // extern "C"
