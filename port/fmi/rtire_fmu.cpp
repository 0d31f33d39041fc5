// rtire_tyre: rtire as an FMI 2.0 co-simulation FMU (docs/fmu.md). It wraps only the C ABI
// (rtire/rtire.h): the variables of variables.def map onto an rtire_wheel_input and the
// rtire_output of the last fixed step.
//
// Memory: every byte comes from the host's allocateMemory. fmi2Instantiate takes the instance
// and the FMU-state slots; fmi2ExitInitializationMode takes the tyre's storage and, for the
// duration of the call, the property text and the parse scratch. After it nothing allocates:
// fmi2GetFMUstate and fmi2DeSerializeFMUstate use the slots taken at instantiation.
// Errors: every failing call returns fmi2Error and logs why (always, whatever the logging
// settings); nothing aborts or throws.
#include <cerrno>
#include <cmath>
#include <cstdarg>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <new>

#include "fmi2Functions.h"
#include "fmi_guid.h"
#include "rtire/fnv1a.h"
#include "rtire/rtire.h"

namespace {

constexpr std::uint64_t kInstanceMagic = 0x72746972'65464D55ull;  // "rtireFMU"
constexpr std::uint32_t kStateMagic = 0x46535452u;                // "RTSF"
constexpr std::uint32_t kStateVersion = 1;
constexpr std::size_t kTirCapacity = 1024;    ///< bytes of the tir parameter, NUL included
constexpr std::size_t kPathCapacity = 4096;   ///< bytes of a resolved file path, NUL included
constexpr std::size_t kNameCapacity = 128;    ///< bytes of the instance name kept for logging
constexpr std::size_t kStateSlots = 8;        ///< FMU states one instance can hold at once
constexpr long kMaxTirBytes = 4L << 20;       ///< property files above 4 MiB are refused
constexpr double kStepTolerance_s = 1e-12;    ///< |h - n dt| allowed for a communication step h
constexpr double kMaxStepsPerCall = 1e9;      ///< fixed steps one fmi2DoStep may take

// The allocation probe: a test build of this FMU only (RTIRE_ALLOC_PROBE, target
// rtire_fmu_alloc_probe when RTIRE_ALLOC_PROBES is on). Each fmi2DoStep makes one operator new and
// one operator delete: the statically linked libstdc++'s, which call malloc and free, so
// fmu_check --binary shows that its interposed allocator sees a heap call made inside the FMU.
// The volatile pointer keeps the pair from being elided.
#if defined(RTIRE_ALLOC_PROBE)
void ProbeNew() noexcept {
  char* volatile p = new (std::nothrow) char[16];
  delete[] p;
}
#else
constexpr void ProbeNew() noexcept {}
#endif

enum class Phase { kInstantiated, kInitialization, kStepping, kTerminated, kError };
enum : unsigned {
  kInInstantiated = 1u << 0,
  kInInitialization = 1u << 1,
  kInStepping = 1u << 2,
  kInTerminated = 1u << 3,
  kInError = 1u << 4,
  kInAny = 0x1fu
};
unsigned Bit(Phase p) { return 1u << static_cast<unsigned>(p); }

// Log categories (modelDescription.xml <LogCategories>), as bits of Instance::log_mask.
enum : unsigned { kLogError = 1u << 0, kLogWarning = 1u << 1, kLogEvents = 1u << 2, kLogAll = 7u };
struct Category {
  const char* name;
  unsigned bit;
};
constexpr Category kCategories[] = {
    {"logStatusError", kLogError}, {"logStatusWarning", kLogWarning}, {"logEvents", kLogEvents}};

/// Causality as written in variables.def (lower case: the table's tokens).
enum class Causality { parameter, input, output };

/// One FMU instance. Variables are plain fields named in variables.def.
struct Instance {
  std::uint64_t magic = 0;
  // host
  fmi2CallbackLogger logger = nullptr;
  fmi2CallbackAllocateMemory allocate = nullptr;
  fmi2CallbackFreeMemory release = nullptr;
  fmi2ComponentEnvironment env = nullptr;
  char name[kNameCapacity] = {};
  char resource_dir[kPathCapacity] = {};  ///< decoded fmuResourceLocation, "" if none
  bool logging_on = false;
  unsigned log_mask = kLogAll;
  Phase phase = Phase::kInstantiated;
  // parameters
  char tir[kTirCapacity] = {};
  fmi2Real fixed_step_s = 0;
  fmi2Boolean transient = fmi2True;
  fmi2Integer shape = 0;
  fmi2Real road_mu = 1;
  fmi2Integer side = 0;  ///< RTIRE_SIDE_* (the state blob's tag covers it)
  char road_file[kTirCapacity] = {};  ///< "" none, else the OpenCRG file (ResolveFile)
  char contact[kTirCapacity] = {};    ///< "point" or "envelope"
  char rigid_ring[kTirCapacity] = {}; ///< "as_model", "off" or "on" (the state blob's tag covers the ring)
  // inputs (most live in `in` directly)
  rtire_wheel_input in{};
  fmi2Real road_height_m = 0;
  fmi2Boolean road_given = fmi2False;
  // outputs (most live in `out` directly)
  rtire_output out{};
  fmi2Integer health = 0;
  fmi2Boolean rejected = fmi2False;
  // time: start plus whole fixed steps, never summed
  fmi2Real start_time_s = 0;
  std::int64_t steps = 0;
  // the tyre, in memory from allocateMemory (tyre_block is the raw block, tyre inside it)
  void* tyre_block = nullptr;
  rtire_tyre* tyre = nullptr;
  rtire_road* road = nullptr;  ///< road_file's (rtire_road_create_crg), attached to the tyre
  // FMU-state slots: kStateSlots for the host plus one scratch slot (the initial outputs)
  unsigned char* slots = nullptr;
  std::size_t slot_bytes = 0;
  bool slot_used[kStateSlots] = {};
};

/// A saved FMU state: this header, then the tyre's C ABI state blob. Serialized as its bytes.
struct SavedHeader {
  std::uint32_t magic;
  std::uint32_t version;
  std::uint64_t size;      ///< bytes of header and blob
  std::uint64_t checksum;  ///< FNV-1a of every byte after this field
  // the parameters the state belongs to (the blob's own tag covers tir and fixed_step)
  fmi2Integer shape;
  fmi2Boolean transient;
  fmi2Real road_mu;
  // time, inputs, outputs
  fmi2Real start_time_s;
  std::int64_t steps;
  rtire_wheel_input in;
  fmi2Real road_height_m;
  fmi2Boolean road_given;
  fmi2Integer health;
  fmi2Boolean rejected;
  std::int32_t reserved;
  rtire_output out;
};
constexpr std::size_t kBlobOffset = (sizeof(SavedHeader) + 15u) & ~std::size_t{15u};

// ---- logging --------------------------------------------------------------------------------

void VLog(const Instance& s, fmi2Status status, unsigned category, const char* fmt,
          va_list args) {
  if (s.logger == nullptr) return;
  const bool always = status >= fmi2Error;
  if (!always && (!s.logging_on || (s.log_mask & category) == 0u)) return;
  char text[1024];
  std::vsnprintf(text, sizeof text, fmt, args);
  // The logger's message is a printf format: double every '%' so paths print as they are.
  char escaped[2 * sizeof text];
  std::size_t j = 0;
  for (std::size_t i = 0; text[i] != '\0' && j + 2 < sizeof escaped; ++i) {
    if (text[i] == '%') escaped[j++] = '%';
    escaped[j++] = text[i];
  }
  escaped[j] = '\0';
  const char* name = "logEvents";
  if (category == kLogError) name = "logStatusError";
  if (category == kLogWarning) name = "logStatusWarning";
  s.logger(s.env, s.name, status, name, escaped);
}

__attribute__((format(printf, 2, 3))) fmi2Status Fail(const Instance& s, const char* fmt, ...) {
  va_list args;
  va_start(args, fmt);
  VLog(s, fmi2Error, kLogError, fmt, args);
  va_end(args);
  return fmi2Error;
}

__attribute__((format(printf, 3, 4))) void Log(const Instance& s, unsigned category,
                                               const char* fmt, ...) {
  va_list args;
  va_start(args, fmt);
  VLog(s, category == kLogWarning ? fmi2Warning : fmi2OK, category, fmt, args);
  va_end(args);
}

const char* PhaseName(Phase p) {
  switch (p) {
    case Phase::kInstantiated: return "instantiated";
    case Phase::kInitialization: return "initialization mode";
    case Phase::kStepping: return "step mode";
    case Phase::kTerminated: return "terminated";
    case Phase::kError: return "error (after a failed initialisation)";
  }
  return "unknown";
}

/// The instance behind c, or nullptr if c is not one of ours.
Instance* From(fmi2Component c) {
  Instance* s = static_cast<Instance*>(c);
  return (s != nullptr && s->magic == kInstanceMagic) ? s : nullptr;
}

/// True if s is in one of the phases of `mask`; else logs why `fn` is refused.
bool InPhase(const Instance& s, const char* fn, unsigned mask) {
  if ((Bit(s.phase) & mask) != 0u) return true;
  Fail(s, "%s: not allowed in %s", fn, PhaseName(s.phase));
  return false;
}

void CopyText(char* dst, std::size_t capacity, const char* src) {
  std::snprintf(dst, capacity, "%s", src != nullptr ? src : "");
}

// ---- variables (variables.def) ---------------------------------------------------------------

void SetStart(fmi2Real& v, double start) { v = start; }
void SetStart(fmi2Integer& v, int start) { v = start; }
void SetStart(fmi2Boolean& v, bool start) { v = start ? fmi2True : fmi2False; }
void SetStart(char (&v)[kTirCapacity], const char* start) { CopyText(v, kTirCapacity, start); }

/// Every variable to its start value, outputs to zero.
void SetStartValues(Instance& s) {
  s.in = rtire_wheel_input{};
  s.out = rtire_output{};
#define RTIRE_FMI_VAR(vr, type, causality, variability, initial, name, unit, start, desc, field) \
  SetStart(s.field, start);
#include "variables.def"
#undef RTIRE_FMI_VAR
}

template <typename T>
struct VarRef {
  T* value;
  Causality causality;
  const char* name;
};

// The FMI types of variables.def, as tags: fmi2Integer and fmi2Boolean are both int.
enum class FmiType { Real, Integer, Boolean, String };
template <FmiType> struct FmiValue;
template <> struct FmiValue<FmiType::Real> { using type = fmi2Real; };
template <> struct FmiValue<FmiType::Integer> { using type = fmi2Integer; };
template <> struct FmiValue<FmiType::Boolean> { using type = fmi2Boolean; };
template <> struct FmiValue<FmiType::String> { using type = char[kTirCapacity]; };

/// The variable of type K with value reference vr, or {nullptr, output, ""} if there is none
/// (one switch over every variable; a reference of another type breaks out of it).
template <FmiType K>
VarRef<typename FmiValue<K>::type> Find(Instance& s, fmi2ValueReference vr) {
  switch (vr) {
#define RTIRE_FMI_VAR(ref, type, causality, variability, initial, name, unit, start, desc, field) \
  case ref:                                                                                      \
    if constexpr (K == FmiType::type) return {&s.field, Causality::causality, name};             \
    break;
#include "variables.def"
#undef RTIRE_FMI_VAR
    default: break;
  }
  return {nullptr, Causality::output, ""};
}
constexpr auto FindReal = Find<FmiType::Real>;
constexpr auto FindInteger = Find<FmiType::Integer>;
constexpr auto FindBoolean = Find<FmiType::Boolean>;
constexpr auto FindString = Find<FmiType::String>;

template <typename T>
using Finder = VarRef<T> (*)(Instance&, fmi2ValueReference);

/// May `name` (of `causality`) be set now? Parameters are fixed: only before
/// fmi2ExitInitializationMode. Inputs: in every phase but error. Outputs: never.
bool Settable(const Instance& s, const char* fn, Causality causality, const char* name) {
  if (causality == Causality::output) {
    Fail(s, "%s: %s is an output", fn, name);
    return false;
  }
  const unsigned mask = causality == Causality::parameter
                            ? (kInInstantiated | kInInitialization)
                            : (kInInstantiated | kInInitialization | kInStepping);
  if ((Bit(s.phase) & mask) != 0u) return true;
  Fail(s, "%s: %s %s cannot be set in %s", fn, causality == Causality::parameter
                                                   ? "fixed parameter" : "input",
       name, PhaseName(s.phase));
  return false;
}

template <typename T>
fmi2Status GetValues(fmi2Component c, const char* fn, Finder<T> find,
                     const fmi2ValueReference vr[], std::size_t nvr, T value[]) {
  Instance* s = From(c);
  if (s == nullptr) return fmi2Error;
  if (nvr > 0 && (vr == nullptr || value == nullptr)) return Fail(*s, "%s: NULL array", fn);
  for (std::size_t i = 0; i < nvr; ++i) {
    const VarRef<T> ref = find(*s, vr[i]);
    if (ref.value == nullptr) return Fail(*s, "%s: no such value reference %u", fn, vr[i]);
    value[i] = *ref.value;
  }
  return fmi2OK;
}

template <typename T>
fmi2Status SetValues(fmi2Component c, const char* fn, Finder<T> find,
                     const fmi2ValueReference vr[], std::size_t nvr, const T value[]) {
  Instance* s = From(c);
  if (s == nullptr) return fmi2Error;
  if (nvr > 0 && (vr == nullptr || value == nullptr)) return Fail(*s, "%s: NULL array", fn);
  for (std::size_t i = 0; i < nvr; ++i) {
    const VarRef<T> ref = find(*s, vr[i]);
    if (ref.value == nullptr) return Fail(*s, "%s: no such value reference %u", fn, vr[i]);
    if (!Settable(*s, fn, ref.causality, ref.name)) return fmi2Error;
    *ref.value = value[i];
  }
  return fmi2OK;
}

// ---- files and resources --------------------------------------------------------------------

int HexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

/// A file URI (file:///p, file:/p, file://localhost/p, percent escapes) or a plain path to a
/// path. False if it does not fit or is not a local file.
bool UriToPath(const char* uri, char* path, std::size_t capacity) {
  const char* p = uri;
  if (std::strncmp(p, "file://localhost/", 17) == 0) {
    p += 16;
  } else if (std::strncmp(p, "file:///", 8) == 0) {
    p += 7;
  } else if (std::strncmp(p, "file:/", 6) == 0) {
    p += 5;
  } else if (std::strncmp(p, "file:", 5) == 0) {
    return false;
  }
  std::size_t j = 0;
  for (; *p != '\0'; ++p) {
    char c = *p;
    if (c == '%' && HexValue(p[1]) >= 0 && HexValue(p[2]) >= 0) {
      c = static_cast<char>(HexValue(p[1]) * 16 + HexValue(p[2]));
      p += 2;
    }
    if (j + 1 >= capacity) return false;
    path[j++] = c;
  }
  while (j > 1 && path[j - 1] == '/') --j;  // no trailing slash: paths are joined with one
  path[j] = '\0';
  return true;
}

/// A file name inside resources/: no directory part going up, not absolute, not empty.
bool SafeResourceName(const char* name) {
  if (name[0] == '\0' || name[0] == '/') return false;
  return std::strstr(name, "..") == nullptr;
}

/// The path a file parameter (`what`: tir, road_file) names: builtin:NAME is
/// resources/NAME`ext`, resources:FILE is resources/FILE, a file URI is decoded, anything else is
/// a path.
bool ResolveFile(const Instance& s, const char* what, const char* spec, const char* ext,
                 char (&path)[kPathCapacity]) {
  const char* builtin = "builtin:";
  const char* resources = "resources:";
  const bool is_builtin = std::strncmp(spec, builtin, std::strlen(builtin)) == 0;
  const bool is_resource = std::strncmp(spec, resources, std::strlen(resources)) == 0;
  if (is_builtin || is_resource) {
    const char* name = spec + std::strlen(is_builtin ? builtin : resources);
    if (!SafeResourceName(name) || (is_builtin && std::strchr(name, '/') != nullptr)) {
      Fail(s, "%s '%s': not a file name inside resources/", what, spec);
      return false;
    }
    if (s.resource_dir[0] == '\0') {
      Fail(s, "%s '%s': the host gave no fmuResourceLocation (file URI)", what, spec);
      return false;
    }
    const int n = std::snprintf(path, kPathCapacity, "%s/%s%s", s.resource_dir, name, is_builtin ? ext : "");
    if (n < 0 || static_cast<std::size_t>(n) >= kPathCapacity) {
      Fail(s, "%s '%s': the path is longer than %zu bytes", what, spec, kPathCapacity - 1);
      return false;
    }
    return true;
  }
  if (!UriToPath(spec, path, kPathCapacity)) {
    Fail(s, "%s '%s': not a path or a local file URI", what, spec);
    return false;
  }
  return true;
}

bool ResolveTir(const Instance& s, char (&path)[kPathCapacity]) { return ResolveFile(s, "tir", s.tir, ".tir", path); }

/// The contact parameter's C ABI value; false for a name it does not know.
bool ContactFromName(const char* name, std::int32_t& out) {
  if (std::strcmp(name, "point") == 0) return out = RTIRE_CONTACT_POINT, true;
  if (std::strcmp(name, "envelope") == 0) return out = RTIRE_CONTACT_ENVELOPE, true;
  return false;
}

/// The rigid_ring parameter's C ABI value; false for a name it does not know.
bool RingFromName(const char* name, std::int32_t& out) {
  if (std::strcmp(name, "as_model") == 0) return out = RTIRE_RING_AS_MODEL, true;
  if (std::strcmp(name, "off") == 0) return out = RTIRE_RING_OFF, true;
  if (std::strcmp(name, "on") == 0) return out = RTIRE_RING_ON, true;
  return false;
}

/// Reads the file into memory from allocateMemory (*text, *len); the caller frees it.
bool ReadTir(const Instance& s, const char* path, char** text, std::size_t* len) {
  std::FILE* f = std::fopen(path, "rb");
  if (f == nullptr) {
    Fail(s, "tir '%s': cannot open '%s': %s", s.tir, path, std::strerror(errno));
    return false;
  }
  long size = -1;
  if (std::fseek(f, 0, SEEK_END) == 0) size = std::ftell(f);
  if (size < 0 || size > kMaxTirBytes || std::fseek(f, 0, SEEK_SET) != 0) {
    std::fclose(f);
    Fail(s, "tir '%s': '%s' is not a readable file of at most %ld bytes", s.tir, path,
         kMaxTirBytes);
    return false;
  }
  const std::size_t bytes = static_cast<std::size_t>(size);
  char* buf = static_cast<char*>(s.allocate(bytes + 1, 1));
  if (buf == nullptr) {
    std::fclose(f);
    Fail(s, "tir '%s': allocateMemory(%zu) failed", s.tir, bytes + 1);
    return false;
  }
  const std::size_t got = std::fread(buf, 1, bytes, f);
  std::fclose(f);
  if (got != bytes) {
    s.release(buf);
    Fail(s, "tir '%s': short read of '%s'", s.tir, path);
    return false;
  }
  *text = buf;
  *len = bytes;
  return true;
}

// ---- the tyre -------------------------------------------------------------------------------

void FreeTyre(Instance& s) {
  rtire_road_destroy(s.road);  // after the tyre is gone nothing steps on it; NULL: nothing
  s.road = nullptr;
  if (s.tyre_block != nullptr) s.release(s.tyre_block);
  s.tyre_block = nullptr;
  s.tyre = nullptr;
}

/// Parameters outside their domain: logged with the parameter's name.
bool CheckParameters(const Instance& s) {
  const double mu_max = rtire_config_default().wheel_limits.mu_max;
  if (!(std::isfinite(s.fixed_step_s) && s.fixed_step_s > 0.0 && s.fixed_step_s <= 1.0)) {
    Fail(s, "parameter fixed_step = %.17g s: must be in (0, 1] s", s.fixed_step_s);
    return false;
  }
  if (s.shape != RTIRE_SHAPE_DISC && s.shape != RTIRE_SHAPE_TOROIDAL) {
    Fail(s, "parameter shape = %d: must be 0 (disc) or 1 (toroidal)", s.shape);
    return false;
  }
  if (s.side != RTIRE_SIDE_AS_FILE && s.side != RTIRE_SIDE_LEFT && s.side != RTIRE_SIDE_RIGHT) {
    Fail(s, "parameter side = %d: must be 0 (as the file), 1 (left) or 2 (right)", s.side);
    return false;
  }
  if (!(std::isfinite(s.road_mu) && s.road_mu >= 0.0 && s.road_mu <= mu_max)) {
    Fail(s, "parameter road_mu = %.17g: must be in [0, %g]", s.road_mu, mu_max);
    return false;
  }
  std::int32_t contact = 0;
  if (!ContactFromName(s.contact, contact)) {
    Fail(s, "parameter contact = '%s': must be point or envelope", s.contact);
    return false;
  }
  std::int32_t ring = 0;
  if (!RingFromName(s.rigid_ring, ring)) {
    Fail(s, "parameter rigid_ring = '%s': must be as_model, off or on", s.rigid_ring);
    return false;
  }
  return true;
}

/// Loads road_file (rtire_road_create_crg: the C ABI's heap, not allocateMemory, for the file's
/// heights) and attaches the tyre to it with the contact parameter's method.
bool InitRoad(Instance& s) {
  char path[kPathCapacity];
  if (!ResolveFile(s, "road_file", s.road_file, ".crg", path)) return false;
  rtire_error error{};
  const rtire_status status = rtire_road_create_crg(path, false, &s.road, &error);
  if (status != RTIRE_OK) {
    Fail(s, "road_file '%s' (file '%s'): %s [%s]", s.road_file, path, error.message, rtire_status_name(status));
    return false;
  }
  const rtire_status attached = rtire_tyre_attach_road(s.tyre, s.road);
  if (attached != RTIRE_OK) {
    Fail(s, "road_file '%s': the tyre cannot take the road with contact %s [%s]", s.road_file, s.contact,
         rtire_status_name(attached));
    return false;
  }
  Log(s, kLogEvents, "road_file '%s' (file '%s'), contact %s", s.road_file, path, s.contact);
  return true;
}

/// Parses and configures the tyre in memory from allocateMemory. The property text and the
/// parse scratch are freed before returning.
bool InitTyre(Instance& s) {
  if (!CheckParameters(s)) return false;
  char path[kPathCapacity];
  if (!ResolveTir(s, path)) return false;
  char* text = nullptr;
  std::size_t text_len = 0;
  if (!ReadTir(s, path, &text, &text_len)) return false;

  const std::size_t storage_size = rtire_tyre_storage_size();
  const std::size_t align = rtire_tyre_storage_align();
  const std::size_t workspace_size = rtire_parse_workspace_size();
  s.tyre_block = s.allocate(storage_size + align, 1);
  void* workspace = s.allocate(workspace_size, 1);
  if (s.tyre_block == nullptr || workspace == nullptr) {
    s.release(text);
    if (workspace != nullptr) s.release(workspace);
    FreeTyre(s);
    Fail(s, "allocateMemory(%zu + %zu bytes) failed", storage_size + align, workspace_size);
    return false;
  }
  const std::uintptr_t raw = reinterpret_cast<std::uintptr_t>(s.tyre_block);
  void* storage = reinterpret_cast<void*>((raw + align - 1) / align * align);

  rtire_config config = rtire_config_default();
  config.shape = s.shape;
  config.transient = s.transient != fmi2False ? 1 : 0;
  config.road_mu_scale = s.road_mu;
  config.side = s.side;
  (void)ContactFromName(s.contact, config.contact);  // CheckParameters accepted it
  (void)RingFromName(s.rigid_ring, config.ring);     // likewise
  rtire_error error{};
  const rtire_status status =
      rtire_tyre_init(storage, storage_size, text, text_len, &config, s.fixed_step_s, workspace,
                      workspace_size, &s.tyre, &error);
  s.release(workspace);
  s.release(text);
  if (status != RTIRE_OK) {
    FreeTyre(s);
    // The file as the user named it, and where it resolved to when that differs.
    const bool same = std::strcmp(s.tir, path) == 0;
    const bool ring_set = std::strcmp(s.rigid_ring, "as_model") != 0;
    Fail(s, "tir '%s'%s%s%s%s%s: line %d, column %d, key '%s': %s [%s]", s.tir,
         same ? "" : " (file '", same ? "" : path, same ? "" : "')", ring_set ? " with rigid_ring " : "",
         ring_set ? s.rigid_ring : "", error.line, error.column, error.key, error.message, rtire_status_name(status));
    return false;
  }
  Log(s, kLogEvents, "tir '%s' (file '%s'): law %s, fixed step %.17g s, rigid_ring %s", s.tir, path,
      rtire_tyre_model_name(s.tyre), rtire_tyre_dt(s.tyre), s.rigid_ring);
  return s.road_file[0] == '\0' || InitRoad(s);
}

/// The wheel input of the current input variables (the road sample's point from pos).
void PrepareInput(Instance& s) {
  s.in.road_given = s.road_given != fmi2False ? 1 : 0;
  s.in.road_point_E_m[0] = s.in.centre_pos_E_m[0];
  s.in.road_point_E_m[1] = s.in.centre_pos_E_m[1];
  s.in.road_point_E_m[2] = s.road_height_m;
}

/// Runs n fixed steps with the inputs held; outputs are the last step's, health every step's.
rtire_step_result StepN(Instance& s, std::int64_t n) {
  PrepareInput(s);
  std::uint32_t health = 0;
  rtire_step_result result = RTIRE_STEP_ACCEPTED;
  for (std::int64_t i = 0; i < n; ++i) {
    result = s.road != nullptr ? rtire_tyre_step_road(s.tyre, &s.in, &s.out) : rtire_tyre_step(s.tyre, &s.in, &s.out);
    health |= s.out.health;
  }
  s.health = static_cast<fmi2Integer>(health);
  s.rejected = result == RTIRE_STEP_REJECTED_HELD ? fmi2True : fmi2False;
  return result;
}

// ---- FMU states -----------------------------------------------------------------------------

constexpr std::size_t kChecksummed = offsetof(SavedHeader, checksum) + sizeof(std::uint64_t);

std::uint64_t StateChecksum(const unsigned char* state, std::size_t size) {
  return rtire::Fnv1a64(state + kChecksummed, size - kChecksummed);
}

unsigned char* Slot(const Instance& s, std::size_t i) { return s.slots + i * s.slot_bytes; }

/// The slot index of a state pointer from this instance, or kStateSlots if it is not one.
std::size_t SlotIndex(const Instance& s, const void* state) {
  for (std::size_t i = 0; i < kStateSlots; ++i) {
    if (state == Slot(s, i) && s.slot_used[i]) return i;
  }
  return kStateSlots;
}

std::size_t FreeSlot(const Instance& s) {
  for (std::size_t i = 0; i < kStateSlots; ++i) {
    if (!s.slot_used[i]) return i;
  }
  return kStateSlots;
}

/// Writes the instance's state into `state` (slot_bytes long).
rtire_status SaveState(const Instance& s, unsigned char* state) {
  SavedHeader h;
  std::memset(&h, 0, sizeof h);  // padding too: the checksum covers every byte
  h.magic = kStateMagic;
  h.version = kStateVersion;
  h.size = s.slot_bytes;
  h.shape = s.shape;
  h.transient = s.transient;
  h.road_mu = s.road_mu;
  h.start_time_s = s.start_time_s;
  h.steps = s.steps;
  h.in = s.in;
  h.road_height_m = s.road_height_m;
  h.road_given = s.road_given;
  h.health = s.health;
  h.rejected = s.rejected;
  h.out = s.out;
  std::memset(state, 0, s.slot_bytes);
  std::memcpy(state, &h, sizeof h);
  const rtire_status st =
      rtire_tyre_get_state(s.tyre, state + kBlobOffset, s.slot_bytes - kBlobOffset);
  h.checksum = StateChecksum(state, s.slot_bytes);
  std::memcpy(state + offsetof(SavedHeader, checksum), &h.checksum, sizeof h.checksum);
  return st;
}

/// Checks a state's header (magic, version, size, checksum, parameters); logs what is wrong.
bool CheckState(const Instance& s, const char* fn, const unsigned char* state, std::size_t size) {
  SavedHeader h;
  if (size != s.slot_bytes) {
    Fail(s, "%s: a state of %zu bytes; this FMU's are %zu", fn, size, s.slot_bytes);
    return false;
  }
  std::memcpy(&h, state, sizeof h);
  if (h.magic != kStateMagic || h.version != kStateVersion || h.size != s.slot_bytes) {
    Fail(s, "%s: not an rtire_tyre FMU state of version %u", fn, kStateVersion);
    return false;
  }
  if (h.checksum != StateChecksum(state, size)) {
    Fail(s, "%s: the state's checksum is wrong (corrupted)", fn);
    return false;
  }
  if (h.shape != s.shape || h.transient != s.transient ||
      std::memcmp(&h.road_mu, &s.road_mu, sizeof h.road_mu) != 0) {
    Fail(s, "%s: the state belongs to other parameters (shape, transient or road_mu)", fn);
    return false;
  }
  return true;
}

/// Restores a checked state: the tyre first (it refuses another tyre's blob), then the rest.
fmi2Status RestoreState(Instance& s, const char* fn, const unsigned char* state) {
  const rtire_status st =
      rtire_tyre_set_state(s.tyre, state + kBlobOffset, s.slot_bytes - kBlobOffset);
  if (st != RTIRE_OK) {
    return Fail(s, "%s: the tyre refused the state: %s", fn, rtire_status_name(st));
  }
  SavedHeader h;
  std::memcpy(&h, state, sizeof h);
  s.start_time_s = h.start_time_s;
  s.steps = h.steps;
  s.in = h.in;
  s.road_height_m = h.road_height_m;
  s.road_given = h.road_given;
  s.health = h.health;
  s.rejected = h.rejected;
  s.out = h.out;
  return fmi2OK;
}

/// The outputs after initialisation: those of one fixed step from the start state with the
/// current inputs; the tyre's state is restored afterwards, so time stays at the start.
fmi2Status InitialOutputs(Instance& s) {
  unsigned char* scratch = Slot(s, kStateSlots);
  if (SaveState(s, scratch) != RTIRE_OK) return Fail(s, "cannot save the start state");
  StepN(s, 1);
  const fmi2Integer health = s.health;
  const fmi2Boolean rejected = s.rejected;
  const rtire_output out = s.out;
  if (RestoreState(s, "fmi2ExitInitializationMode", scratch) != fmi2OK) return fmi2Error;
  s.out = out;
  s.health = health;
  s.rejected = rejected;
  return fmi2OK;
}

fmi2Status ModelExchangeOnly(fmi2Component c, const char* fn) {
  Instance* s = From(c);
  if (s == nullptr) return fmi2Error;
  return Fail(*s, "%s: model exchange is not supported: rtire_tyre is a co-simulation FMU", fn);
}

}  // namespace

// ---- the FMI 2.0 functions ------------------------------------------------------------------

extern "C" {

const char* fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char* fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[]) {
  Instance* s = From(c);
  if (s == nullptr) return fmi2Error;
  s->logging_on = loggingOn != fmi2False;
  if (nCategories == 0) {
    s->log_mask = kLogAll;
    return fmi2OK;
  }
  if (categories == nullptr) return Fail(*s, "fmi2SetDebugLogging: NULL categories");
  unsigned mask = 0;
  for (std::size_t i = 0; i < nCategories; ++i) {
    unsigned bit = 0;
    for (const Category& k : kCategories) {
      if (categories[i] != nullptr && std::strcmp(categories[i], k.name) == 0) bit = k.bit;
    }
    if (bit == 0) {
      return Fail(*s, "fmi2SetDebugLogging: no log category '%s'",
                  categories[i] != nullptr ? categories[i] : "(null)");
    }
    mask |= bit;
  }
  s->log_mask = mask;
  return fmi2OK;
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation,
                              const fmi2CallbackFunctions* functions, fmi2Boolean visible,
                              fmi2Boolean loggingOn) {
  (void)visible;
  if (functions == nullptr || functions->allocateMemory == nullptr ||
      functions->freeMemory == nullptr) {
    return nullptr;  // nowhere to allocate from, nobody to tell
  }
  Instance probe;  // logs the refusals below through the host's logger
  probe.logger = functions->logger;
  probe.env = functions->componentEnvironment;
  CopyText(probe.name, kNameCapacity, instanceName);
  if (fmuType != fmi2CoSimulation) {
    Fail(probe, "fmi2Instantiate: model exchange is not supported: rtire_tyre is a "
                "co-simulation FMU");
    return nullptr;
  }
  if (fmuGUID == nullptr || std::strcmp(fmuGUID, RTIRE_FMI_GUID) != 0) {
    Fail(probe, "fmi2Instantiate: GUID %s is not this FMU's %s", fmuGUID ? fmuGUID : "(null)",
         RTIRE_FMI_GUID);
    return nullptr;
  }
  char resource_dir[kPathCapacity] = "";
  if (fmuResourceLocation != nullptr && fmuResourceLocation[0] != '\0' &&
      !UriToPath(fmuResourceLocation, resource_dir, kPathCapacity)) {
    Fail(probe, "fmi2Instantiate: fmuResourceLocation '%s' is not a local file URI",
         fmuResourceLocation);
    return nullptr;
  }
  void* mem = functions->allocateMemory(1, sizeof(Instance));
  if (mem == nullptr) {
    Fail(probe, "fmi2Instantiate: allocateMemory(%zu) failed", sizeof(Instance));
    return nullptr;
  }
  Instance* s = new (mem) Instance;
  s->logger = functions->logger;
  s->allocate = functions->allocateMemory;
  s->release = functions->freeMemory;
  s->env = functions->componentEnvironment;
  CopyText(s->name, kNameCapacity, instanceName);
  CopyText(s->resource_dir, kPathCapacity, resource_dir);
  s->logging_on = loggingOn != fmi2False;
  s->slot_bytes = (kBlobOffset + rtire_tyre_state_size() + 15u) & ~std::size_t{15u};
  s->slots = static_cast<unsigned char*>(functions->allocateMemory(kStateSlots + 1, s->slot_bytes));
  if (s->slots == nullptr) {
    Fail(*s, "fmi2Instantiate: allocateMemory(%zu x %zu) failed", kStateSlots + 1, s->slot_bytes);
    functions->freeMemory(mem);
    return nullptr;
  }
  SetStartValues(*s);
  s->magic = kInstanceMagic;
  Log(*s, kLogEvents, "instantiated (resources '%s')", s->resource_dir);
  return s;
}

void fmi2FreeInstance(fmi2Component c) {
  Instance* s = From(c);
  if (s == nullptr) return;
  FreeTyre(*s);
  const fmi2CallbackFreeMemory release = s->release;
  release(s->slots);
  s->magic = 0;
  release(s);
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined,
                               fmi2Real stopTime) {
  (void)toleranceDefined;
  (void)tolerance;  // no error-controlled integrator inside: the step is fixed
  (void)stopTimeDefined;
  (void)stopTime;
  Instance* s = From(c);
  if (s == nullptr) return fmi2Error;
  if (!InPhase(*s, "fmi2SetupExperiment", kInInstantiated)) return fmi2Error;
  if (!std::isfinite(startTime)) return Fail(*s, "fmi2SetupExperiment: start time not finite");
  s->start_time_s = startTime;
  return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
  Instance* s = From(c);
  if (s == nullptr) return fmi2Error;
  if (!InPhase(*s, "fmi2EnterInitializationMode", kInInstantiated)) return fmi2Error;
  s->phase = Phase::kInitialization;
  return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
  Instance* s = From(c);
  if (s == nullptr) return fmi2Error;
  if (!InPhase(*s, "fmi2ExitInitializationMode", kInInitialization)) return fmi2Error;
  if (!InitTyre(*s)) {
    s->phase = Phase::kError;
    return fmi2Error;
  }
  s->steps = 0;
  if (InitialOutputs(*s) != fmi2OK) {
    FreeTyre(*s);
    s->phase = Phase::kError;
    return fmi2Error;
  }
  s->phase = Phase::kStepping;
  return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component c) {
  Instance* s = From(c);
  if (s == nullptr) return fmi2Error;
  if (!InPhase(*s, "fmi2Terminate", kInStepping)) return fmi2Error;
  s->phase = Phase::kTerminated;
  return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c) {
  Instance* s = From(c);
  if (s == nullptr) return fmi2Error;
  FreeTyre(*s);
  SetStartValues(*s);
  s->start_time_s = 0;
  s->steps = 0;
  s->phase = Phase::kInstantiated;
  return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       fmi2Real value[]) {
  return GetValues(c, "fmi2GetReal", FindReal, vr, nvr, value);
}
fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Integer value[]) {
  return GetValues(c, "fmi2GetInteger", FindInteger, vr, nvr, value);
}
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Boolean value[]) {
  return GetValues(c, "fmi2GetBoolean", FindBoolean, vr, nvr, value);
}
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         fmi2String value[]) {
  Instance* s = From(c);
  if (s == nullptr) return fmi2Error;
  if (nvr > 0 && (vr == nullptr || value == nullptr)) return Fail(*s, "fmi2GetString: NULL array");
  for (std::size_t i = 0; i < nvr; ++i) {
    const VarRef<char[kTirCapacity]> ref = FindString(*s, vr[i]);
    if (ref.value == nullptr) return Fail(*s, "fmi2GetString: no such value reference %u", vr[i]);
    value[i] = *ref.value;
  }
  return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       const fmi2Real value[]) {
  return SetValues(c, "fmi2SetReal", FindReal, vr, nvr, value);
}
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Integer value[]) {
  return SetValues(c, "fmi2SetInteger", FindInteger, vr, nvr, value);
}
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Boolean value[]) {
  Instance* s = From(c);
  if (s == nullptr) return fmi2Error;
  if (nvr > 0 && (vr == nullptr || value == nullptr)) return Fail(*s, "fmi2SetBoolean: NULL array");
  for (std::size_t i = 0; i < nvr; ++i) {
    const VarRef<fmi2Boolean> ref = FindBoolean(*s, vr[i]);
    if (ref.value == nullptr) return Fail(*s, "fmi2SetBoolean: no such value reference %u", vr[i]);
    if (!Settable(*s, "fmi2SetBoolean", ref.causality, ref.name)) return fmi2Error;
    *ref.value = value[i] != fmi2False ? fmi2True : fmi2False;
  }
  return fmi2OK;
}
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         const fmi2String value[]) {
  Instance* s = From(c);
  if (s == nullptr) return fmi2Error;
  if (nvr > 0 && (vr == nullptr || value == nullptr)) return Fail(*s, "fmi2SetString: NULL array");
  for (std::size_t i = 0; i < nvr; ++i) {
    const VarRef<char[kTirCapacity]> ref = FindString(*s, vr[i]);
    if (ref.value == nullptr) return Fail(*s, "fmi2SetString: no such value reference %u", vr[i]);
    if (!Settable(*s, "fmi2SetString", ref.causality, ref.name)) return fmi2Error;
    if (value[i] == nullptr) return Fail(*s, "fmi2SetString: NULL value for %s", ref.name);
    if (std::strlen(value[i]) >= kTirCapacity) {
      return Fail(*s, "fmi2SetString: %s is longer than %zu bytes", ref.name, kTirCapacity - 1);
    }
    CopyText(*ref.value, kTirCapacity, value[i]);
  }
  return fmi2OK;
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* FMUstate) {
  Instance* s = From(c);
  if (s == nullptr) return fmi2Error;
  if (!InPhase(*s, "fmi2GetFMUstate", kInStepping | kInTerminated)) return fmi2Error;
  if (FMUstate == nullptr) return Fail(*s, "fmi2GetFMUstate: NULL pointer");
  std::size_t i = kStateSlots;
  if (*FMUstate != nullptr) {
    i = SlotIndex(*s, *FMUstate);
    if (i == kStateSlots) return Fail(*s, "fmi2GetFMUstate: not a state of this instance");
  } else {
    i = FreeSlot(*s);
    if (i == kStateSlots) {
      return Fail(*s, "fmi2GetFMUstate: all %zu FMU-state slots are in use; free one with "
                  "fmi2FreeFMUstate", kStateSlots);
    }
  }
  const rtire_status st = SaveState(*s, Slot(*s, i));
  if (st != RTIRE_OK) return Fail(*s, "fmi2GetFMUstate: %s", rtire_status_name(st));
  s->slot_used[i] = true;
  *FMUstate = Slot(*s, i);
  return fmi2OK;
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate FMUstate) {
  Instance* s = From(c);
  if (s == nullptr) return fmi2Error;
  if (!InPhase(*s, "fmi2SetFMUstate", kInStepping | kInTerminated)) return fmi2Error;
  const std::size_t i = SlotIndex(*s, FMUstate);
  if (i == kStateSlots) return Fail(*s, "fmi2SetFMUstate: not a state of this instance");
  if (!CheckState(*s, "fmi2SetFMUstate", Slot(*s, i), s->slot_bytes)) return fmi2Error;
  if (RestoreState(*s, "fmi2SetFMUstate", Slot(*s, i)) != fmi2OK) return fmi2Error;
  s->phase = Phase::kStepping;
  return fmi2OK;
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* FMUstate) {
  Instance* s = From(c);
  if (s == nullptr) return fmi2Error;
  if (FMUstate == nullptr || *FMUstate == nullptr) return fmi2OK;
  const std::size_t i = SlotIndex(*s, *FMUstate);
  if (i == kStateSlots) return Fail(*s, "fmi2FreeFMUstate: not a state of this instance");
  s->slot_used[i] = false;
  *FMUstate = nullptr;
  return fmi2OK;
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate FMUstate, size_t* size) {
  Instance* s = From(c);
  if (s == nullptr) return fmi2Error;
  if (size == nullptr) return Fail(*s, "fmi2SerializedFMUstateSize: NULL size");
  if (SlotIndex(*s, FMUstate) == kStateSlots) {
    return Fail(*s, "fmi2SerializedFMUstateSize: not a state of this instance");
  }
  *size = s->slot_bytes;
  return fmi2OK;
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate FMUstate,
                                 fmi2Byte serializedState[], size_t size) {
  Instance* s = From(c);
  if (s == nullptr) return fmi2Error;
  const std::size_t i = SlotIndex(*s, FMUstate);
  if (i == kStateSlots) return Fail(*s, "fmi2SerializeFMUstate: not a state of this instance");
  if (serializedState == nullptr || size < s->slot_bytes) {
    return Fail(*s, "fmi2SerializeFMUstate: a buffer of %zu bytes; %zu needed", size,
                s->slot_bytes);
  }
  std::memcpy(serializedState, Slot(*s, i), s->slot_bytes);
  return fmi2OK;
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[],
                                   size_t size, fmi2FMUstate* FMUstate) {
  Instance* s = From(c);
  if (s == nullptr) return fmi2Error;
  if (serializedState == nullptr || FMUstate == nullptr) {
    return Fail(*s, "fmi2DeSerializeFMUstate: NULL argument");
  }
  const unsigned char* bytes = reinterpret_cast<const unsigned char*>(serializedState);
  if (!CheckState(*s, "fmi2DeSerializeFMUstate", bytes, size)) return fmi2Error;
  std::size_t i = *FMUstate != nullptr ? SlotIndex(*s, *FMUstate) : kStateSlots;
  if (i == kStateSlots) i = FreeSlot(*s);
  if (i == kStateSlots) {
    return Fail(*s, "fmi2DeSerializeFMUstate: all %zu FMU-state slots are in use; free one "
                "with fmi2FreeFMUstate", kStateSlots);
  }
  std::memcpy(Slot(*s, i), bytes, s->slot_bytes);
  s->slot_used[i] = true;
  *FMUstate = Slot(*s, i);
  return fmi2OK;
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vUnknown_ref[],
                                        size_t nUnknown, const fmi2ValueReference vKnown_ref[],
                                        size_t nKnown, const fmi2Real dvKnown[],
                                        fmi2Real dvUnknown[]) {
  (void)vUnknown_ref, (void)nUnknown, (void)vKnown_ref, (void)nKnown, (void)dvKnown,
      (void)dvUnknown;
  Instance* s = From(c);
  if (s == nullptr) return fmi2Error;
  return Fail(*s, "fmi2GetDirectionalDerivative: not provided (providesDirectionalDerivative "
              "is false)");
}

// ---- model exchange: not supported ----------------------------------------------------------

fmi2Status fmi2EnterEventMode(fmi2Component c) {
  return ModelExchangeOnly(c, "fmi2EnterEventMode");
}
fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo* fmi2eventInfo) {
  (void)fmi2eventInfo;
  return ModelExchangeOnly(c, "fmi2NewDiscreteStates");
}
fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c) {
  return ModelExchangeOnly(c, "fmi2EnterContinuousTimeMode");
}
fmi2Status fmi2CompletedIntegratorStep(fmi2Component c,
                                       fmi2Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi2Boolean* enterEventMode,
                                       fmi2Boolean* terminateSimulation) {
  (void)noSetFMUStatePriorToCurrentPoint, (void)enterEventMode, (void)terminateSimulation;
  return ModelExchangeOnly(c, "fmi2CompletedIntegratorStep");
}
fmi2Status fmi2SetTime(fmi2Component c, fmi2Real time) {
  (void)time;
  return ModelExchangeOnly(c, "fmi2SetTime");
}
fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t nx) {
  (void)x, (void)nx;
  return ModelExchangeOnly(c, "fmi2SetContinuousStates");
}
fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real derivatives[], size_t nx) {
  (void)derivatives, (void)nx;
  return ModelExchangeOnly(c, "fmi2GetDerivatives");
}
fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real eventIndicators[], size_t ni) {
  (void)eventIndicators, (void)ni;
  return ModelExchangeOnly(c, "fmi2GetEventIndicators");
}
fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t nx) {
  (void)x, (void)nx;
  return ModelExchangeOnly(c, "fmi2GetContinuousStates");
}
fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real x_nominal[], size_t nx) {
  (void)x_nominal, (void)nx;
  return ModelExchangeOnly(c, "fmi2GetNominalsOfContinuousStates");
}

// ---- co-simulation --------------------------------------------------------------------------

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[],
                                       size_t nvr, const fmi2Integer order[],
                                       const fmi2Real value[]) {
  (void)vr, (void)nvr, (void)order, (void)value;
  Instance* s = From(c);
  if (s == nullptr) return fmi2Error;
  return Fail(*s, "fmi2SetRealInputDerivatives: inputs are held constant over a step "
              "(canInterpolateInputs is false)");
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[],
                                        size_t nvr, const fmi2Integer order[],
                                        fmi2Real value[]) {
  (void)vr, (void)nvr, (void)order, (void)value;
  Instance* s = From(c);
  if (s == nullptr) return fmi2Error;
  return Fail(*s, "fmi2GetRealOutputDerivatives: not provided (maxOutputDerivativeOrder is 0)");
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint,
                      fmi2Real communicationStepSize,
                      fmi2Boolean noSetFMUStatePriorToCurrentPoint) {
  (void)currentCommunicationPoint;  // time is the FMU's own: start + whole fixed steps
  (void)noSetFMUStatePriorToCurrentPoint;
  ProbeNew();
  Instance* s = From(c);
  if (s == nullptr) return fmi2Error;
  if (!InPhase(*s, "fmi2DoStep", kInStepping)) return fmi2Error;
  const double h_s = communicationStepSize;
  const double dt_s = rtire_tyre_dt(s->tyre);
  const double n_real = h_s / dt_s;
  if (!(h_s > 0.0) || !(n_real < kMaxStepsPerCall)) {
    return Fail(*s, "fmi2DoStep: communication step %.17g s: must be > 0 and at most %g fixed "
                "steps", h_s, kMaxStepsPerCall);
  }
  const std::int64_t n = static_cast<std::int64_t>(n_real + 0.5);
  if (n < 1 || std::fabs(h_s - static_cast<double>(n) * dt_s) > kStepTolerance_s) {
    return Fail(*s, "fmi2DoStep: communication step %.17g s is not a whole number of "
                "fixed_step = %.17g s (within %g s)", h_s, dt_s, kStepTolerance_s);
  }
  const rtire_step_result result = StepN(*s, n);
  if (result != RTIRE_STEP_ACCEPTED && result != RTIRE_STEP_REJECTED_HELD) {
    return Fail(*s, "fmi2DoStep: %s", rtire_step_result_name(result));
  }
  s->steps += n;
  if (result == RTIRE_STEP_REJECTED_HELD) {
    Log(*s, kLogWarning, "fmi2DoStep at t = %.17g s: inputs rejected (health 0x%x), outputs held",
        currentCommunicationPoint, static_cast<unsigned>(s->health));
  }
  return fmi2OK;
}

fmi2Status fmi2CancelStep(fmi2Component c) {
  Instance* s = From(c);
  if (s == nullptr) return fmi2Error;
  return Fail(*s, "fmi2CancelStep: fmi2DoStep never runs asynchronously");
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status* value) {
  (void)s, (void)value;
  return From(c) != nullptr ? fmi2Discard : fmi2Error;  // no asynchronous step to report on
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real* value) {
  Instance* inst = From(c);
  if (inst == nullptr || value == nullptr) return fmi2Error;
  if (s != fmi2LastSuccessfulTime) return fmi2Discard;
  const double dt_s = inst->tyre != nullptr ? rtire_tyre_dt(inst->tyre) : 0.0;
  *value = inst->start_time_s + static_cast<double>(inst->steps) * dt_s;
  return fmi2OK;
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer* value) {
  (void)s, (void)value;
  return From(c) != nullptr ? fmi2Discard : fmi2Error;
}

fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean* value) {
  if (From(c) == nullptr || value == nullptr) return fmi2Error;
  if (s != fmi2Terminated) return fmi2Discard;
  *value = fmi2False;  // the tyre never asks to end the simulation
  return fmi2OK;
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String* value) {
  (void)s, (void)value;
  return From(c) != nullptr ? fmi2Discard : fmi2Error;
}

}  // extern "C"
