#include "rtire/model_blob.h"

#include <cstring>
#include <new>
#include <type_traits>

#include "visit_law.h"
#include "rtire/fnv1a.h"

namespace rtire {
namespace {

static_assert(std::is_trivially_copyable_v<ModelBlobHeader>, "the header is copied as bytes");
static_assert(offsetof(ModelBlobHeader, checksum) == kModelBlobChecksummedHeader,
              "the checksum follows the 40 checked header bytes");

constexpr std::uint32_t ByteSwapped(std::uint32_t v) noexcept {
  return ((v & 0xffu) << 24) | ((v & 0xff00u) << 8) | ((v >> 8) & 0xff00u) | (v >> 24);
}

// The file's parameters of a law's Prepared, its Params: the payload (the law prepares them again
// on load). FileParamsOf<Prepared>::type is that Params.
template <class Prepared>
struct FileParamsOf;
#define RTIRE_LAW_FILE_PARAMS(Kind, ns) \
  template <>                           \
  struct FileParamsOf<ns::Prepared> {   \
    using type = ns::Params;            \
  };
RTIRE_LAW_LIST(RTIRE_LAW_FILE_PARAMS)
#undef RTIRE_LAW_FILE_PARAMS
template <class Prepared>
using FileParams = typename FileParamsOf<std::decay_t<Prepared>>::type;

// The layout hash of a law's Params, as a constant: computed by the compiler, never by the
// target (a call would be kilobytes of code).
template <class Params>
inline constexpr std::uint64_t kLayoutHash = ParamsLayoutHash(static_cast<const Params*>(nullptr));

}  // namespace

std::uint64_t ModelLayoutHash(ModelKind k) noexcept {
  Model probe;
  probe.kind = k;
  return VisitLaw<std::uint64_t>(probe, [](const auto& p) noexcept {
    return kLayoutHash<FileParams<decltype(p)>>;
  });
}

namespace {

/// sizeof the Params of law k; 0 for kNone or a value that names no law.
std::size_t PayloadSize(ModelKind k) noexcept {
  Model probe;
  probe.kind = k;
  return VisitLaw<std::size_t>(probe, [](const auto& p) noexcept { return sizeof(FileParams<decltype(p)>); });
}

std::uint64_t BlobChecksum(const ModelBlobHeader& h, const void* payload) noexcept {
  const std::uint64_t head = Fnv1a64(&h, kModelBlobChecksummedHeader);
  return Fnv1a64(payload, h.payload_size, head);
}

/// Copies the active law's Params of `m` to `out` with every padding byte 0: the padding of a
/// loaded Params holds whatever the loader's stack held, which would make the blob vary from
/// run to run.
#if defined(__has_builtin)
#if __has_builtin(__builtin_clear_padding)
#define RTIRE_HAVE_CLEAR_PADDING 1
#endif
#endif
#if defined(RTIRE_HAVE_CLEAR_PADDING)
constexpr bool kCanClearPadding = true;
bool CopyCanonicalPayload(const Model& m, unsigned char* out) noexcept {
  return VisitLaw<bool>(m, [out](const auto& p) noexcept {
    FileParams<decltype(p)> canonical = p;  // the Params part alone
    __builtin_clear_padding(&canonical);
    std::memcpy(out, &canonical, sizeof canonical);
    return true;
  });
}
#else
constexpr bool kCanClearPadding = false;
bool CopyCanonicalPayload(const Model&, unsigned char*) noexcept { return false; }
#endif

/// One law's member `p`, prepared from the Params in `payload`. Out of line, so that a load's
/// stack holds its own law's Params only (a target's start-up stack budget).
template <class Prepared>
[[gnu::noinline]] void PrepareFromPayload(Prepared& p, const unsigned char* payload) noexcept {
  using Params = FileParams<Prepared>;
  Params params;
  std::memcpy(static_cast<void*>(&params), payload, sizeof(Params));
  ::new (static_cast<void*>(&p)) Prepared();  // starts the member's lifetime
  static_cast<Params&>(p) = params;
  PrepareInPlace(p);
}

/// Makes the law of kind `k` the active member of `m`, prepared from the Params in `payload`.
void SetPayload(Model& m, ModelKind k, const unsigned char* payload) noexcept {
  m.kind = k;
  (void)VisitLaw<bool>(m, [payload](auto& p) noexcept {
    PrepareFromPayload(p, payload);
    return true;
  });
}

}  // namespace

const char* ToString(BlobStatus s) noexcept {
  switch (s) {
    case BlobStatus::kOk: return "ok";
    case BlobStatus::kTruncated: return "truncated";
    case BlobStatus::kTrailingBytes: return "trailing bytes after the payload";
    case BlobStatus::kBadMagic: return "not a model blob (bad magic)";
    case BlobStatus::kWrongByteOrder: return "written with the other byte order";
    case BlobStatus::kBadVersion: return "unsupported format version";
    case BlobStatus::kBadChecksum: return "checksum mismatch (corrupted)";
    case BlobStatus::kWrongRealSize: return "written by a build with another Real (double/float)";
    case BlobStatus::kWrongModelSize: return "payload size is not this build's for the law";
    case BlobStatus::kUnknownKind: return "unknown model kind";
    case BlobStatus::kInvalidParameter: return "invalid parameter";
    case BlobStatus::kBufferTooSmall: return "output buffer too small";
    case BlobStatus::kUnsupported: return "this compiler cannot write deterministic blobs";
    case BlobStatus::kWrongLayout: return "written by a build with another parameter layout";
  }
  return "unknown blob status";
}

std::size_t ModelBlobSize(ModelKind k) noexcept {
  const std::size_t payload = PayloadSize(k);
  return payload == 0 ? 0 : sizeof(ModelBlobHeader) + payload;
}

BlobStatus LoadModelBlob(const void* data, std::size_t size, Model& out, LoadError& err) noexcept {
  err = LoadError{};
  if (data == nullptr || size < sizeof(ModelBlobHeader)) return BlobStatus::kTruncated;
  const auto* bytes = static_cast<const unsigned char*>(data);
  ModelBlobHeader h;
  std::memcpy(&h, bytes, sizeof h);
  // The order: what the blob is (magic, byte order, version), whether it is whole (length,
  // checksum), then whether this build can use it. The checksum comes before the build checks so
  // that a corrupted size field reads as corruption, not as a foreign build.
  if (std::memcmp(h.magic, kModelBlobMagic, sizeof h.magic) != 0) return BlobStatus::kBadMagic;
  if (h.byte_order == ByteSwapped(kModelBlobByteOrder)) return BlobStatus::kWrongByteOrder;
  if (h.byte_order != kModelBlobByteOrder) return BlobStatus::kBadMagic;
  if (h.version != kModelBlobVersion || h.reserved != 0) return BlobStatus::kBadVersion;
  const std::size_t payload_bytes = size - sizeof(ModelBlobHeader);
  if (payload_bytes < h.payload_size) return BlobStatus::kTruncated;
  if (payload_bytes > h.payload_size) return BlobStatus::kTrailingBytes;
  const unsigned char* payload = bytes + sizeof(ModelBlobHeader);
  if (h.checksum != BlobChecksum(h, payload)) return BlobStatus::kBadChecksum;
  if (h.real_size != sizeof(Real)) return BlobStatus::kWrongRealSize;
  if (h.kind > 0xffu) return BlobStatus::kUnknownKind;
  const auto kind = static_cast<ModelKind>(h.kind);
  const std::size_t law_size = PayloadSize(kind);
  if (law_size == 0) return BlobStatus::kUnknownKind;
  if (h.layout_hash != ModelLayoutHash(kind)) return BlobStatus::kWrongLayout;
  if (h.payload_size != law_size) return BlobStatus::kWrongModelSize;
  Model m;
  SetPayload(m, kind, payload);
  if (ValidateModel(m, err) != Status::kOk) return BlobStatus::kInvalidParameter;
  out = m;
  return BlobStatus::kOk;
}

BlobStatus LoadModelBlob(const void* data, std::size_t size, Model& out) noexcept {
  LoadError err;
  return LoadModelBlob(data, size, out, err);
}

BlobStatus WriteModelBlob(const Model& m, void* out, std::size_t capacity,
                          std::size_t& written) noexcept {
  written = 0;
  if (!kCanClearPadding) return BlobStatus::kUnsupported;
  const std::size_t payload_size = PayloadSize(m.kind);
  if (payload_size == 0) return BlobStatus::kUnknownKind;
  LoadError err;
  if (ValidateModel(m, err) != Status::kOk) return BlobStatus::kInvalidParameter;
  const std::size_t total = sizeof(ModelBlobHeader) + payload_size;
  if (out == nullptr || capacity < total) return BlobStatus::kBufferTooSmall;
  auto* bytes = static_cast<unsigned char*>(out);
  unsigned char* payload = bytes + sizeof(ModelBlobHeader);
  if (!CopyCanonicalPayload(m, payload)) return BlobStatus::kUnsupported;
  ModelBlobHeader h;
  std::memset(&h, 0, sizeof h);
  std::memcpy(h.magic, kModelBlobMagic, sizeof h.magic);
  h.byte_order = kModelBlobByteOrder;
  h.version = kModelBlobVersion;
  h.real_size = sizeof(Real);
  h.kind = static_cast<std::uint32_t>(m.kind);
  h.layout_hash = ModelLayoutHash(m.kind);
  h.payload_size = static_cast<std::uint32_t>(payload_size);
  h.checksum = BlobChecksum(h, payload);
  std::memcpy(bytes, &h, sizeof h);
  written = total;
  return BlobStatus::kOk;
}

}  // namespace rtire
