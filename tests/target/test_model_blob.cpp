// A pre-parsed model on the target: the committed blob of harty_car
// (tests/target/models/harty_car_<real>.c, written by `rtire tir export-model --format c` and
// checked against today's export by the host test ModelBlob.CommittedTargetArrayIsTodaysExport)
// loads with LoadModelBlob and replays both golden logs of harty_car bit for bit, as the model
// parsed from the property file does (target_replay_harty_car). A corrupted or truncated copy is
// rejected with its status and leaves the Model untouched.
#include <cstddef>
#include <cstring>

#include "blobs.h"
#include "harness.h"
#include "replay.h"
#include "rtire/law_load.h"
#include "rtire/model_blob.h"

extern "C" {
extern const unsigned char rtire_model_harty_car[];
extern const std::size_t rtire_model_harty_car_size;
}

namespace rtire::target {
namespace {

ReplayWorkspace g_ws;  // the Document inside stays unused: nothing is parsed
unsigned char g_copy[4096];

void ReplayWithBlobModel(const Blob& log) {
  ReplayResult r;
  const bool ok = Replay(std::string_view(log.data, log.size), BuiltinTyreText, g_ws, r);
  Print(log.name);
  Print(" with the blob's model: ");
  if (!ok) Print(r.error != nullptr ? r.error : "error");
  PrintUnsigned(r.rows);
  Print(" rows, ");
  PrintUnsigned(r.mismatches);
  Print(" differ\n");
  TARGET_EXPECT(ok);
  TARGET_EXPECT(r.rows >= 400);
  TARGET_EXPECT(r.mismatches == 0);
}

// Loads the first n bytes of g_copy into a copy of the good model: expects `want`, untouched.
void ExpectRejected(std::size_t n, BlobStatus want) {
  Model m = g_ws.model;
  const BlobStatus got = LoadModelBlob(g_copy, n, m);
  TARGET_EXPECT(got == want);
  TARGET_EXPECT(std::memcmp(&m, &g_ws.model, sizeof m) == 0);
}

void CorruptCopiesAreRejected() {
  const std::size_t n = rtire_model_harty_car_size;
  TARGET_EXPECT(n <= sizeof g_copy);
  if (n > sizeof g_copy) return;
  std::memcpy(g_copy, rtire_model_harty_car, n);
  ExpectRejected(n - 1, BlobStatus::kTruncated);
  ExpectRejected(10, BlobStatus::kTruncated);
  g_copy[n / 2] ^= 0x01;  // a payload bit
  ExpectRejected(n, BlobStatus::kBadChecksum);
  g_copy[n / 2] ^= 0x01;
  g_copy[0] ^= 0x20;  // the magic
  ExpectRejected(n, BlobStatus::kBadMagic);
  g_copy[0] ^= 0x20;
  Model m;
  TARGET_EXPECT(LoadModelBlob(g_copy, n, m) == BlobStatus::kOk);
}

}  // namespace

int TargetTest() noexcept {
  LoadError err;
  const BlobStatus s = LoadModelBlob(rtire_model_harty_car, rtire_model_harty_car_size, g_ws.model, err);
  Print("harty_car blob: ");
  PrintUnsigned(rtire_model_harty_car_size);
  Print(" bytes: ");
  Print(ToString(s));
  Print("\n");
  TARGET_EXPECT(s == BlobStatus::kOk);
  if (s != BlobStatus::kOk) return Finish("model_blob");
  TARGET_EXPECT(g_ws.model.kind == KindOf<harty::Params>());
  g_ws.model_given = true;
  std::size_t logs = 0;
  for (std::size_t i = 0; i < kBlobCount; ++i) {
    const std::string_view name = kBlobs[i].name;
    if (name.size() > 4 && name.substr(name.size() - 4) == ".log") {
      ReplayWithBlobModel(kBlobs[i]);
      ++logs;
    }
  }
  TARGET_EXPECT(logs == 2);
  CorruptCopiesAreRejected();
  return Finish("model_blob");
}

}  // namespace rtire::target
