// The committed golden logs replay bit for bit on the target: the double build (Cortex-M7,
// hardware double FPU) against the x86-64 goldens of tests/replay/golden/, the float build
// (Cortex-M4F) against the x86-64 float build's goldens of tests/replay/golden/float/. Every
// output of every row is compared to the last bit; a one-bit change in a log is caught.
#include "blobs.h"
#include "harness.h"
#include "replay.h"

namespace rtire::target {
namespace {

ReplayWorkspace g_ws;  // ~130 KiB: static, not on the 64 KiB stack
char g_copy[640 * 1024];  // a log copied to RAM to be corrupted

// A copy of `log` with the last hex digit of out.Fy_N of a row in the middle changed: the
// comparison must report exactly one row (it can fail).
void OneBitChangeIsCaught(const Blob& log) {
  TARGET_EXPECT(log.size < sizeof g_copy);
  if (log.size >= sizeof g_copy) return;
  for (std::size_t i = 0; i <= log.size; ++i) g_copy[i] = log.data[i];
  std::string_view text(g_copy, log.size);
  std::size_t pos = text.find("\nr ", text.size() / 2) + 1;
  for (int field = 0; field < 1 + 31 + 2; ++field) pos = text.find(' ', pos) + 1;  // to out.Fy_N
  const std::size_t p_exp = text.find('p', pos);
  char& digit = g_copy[p_exp - 1];
  digit = digit == '0' ? '1' : '0';
  ReplayResult r;
  TARGET_EXPECT(Replay(text, BuiltinTyreText, g_ws, r));
  TARGET_EXPECT(r.mismatches == 1);
  TARGET_EXPECT(r.first_column == 2);  // out.Fy_N
}

void ReplayOne(const Blob& log) {
  ReplayResult r;
  const bool ok = Replay(std::string_view(log.data, log.size), BuiltinTyreText, g_ws, r);
  Print(log.name);
  if (!ok) {
    Print(": error at line ");
    PrintUnsigned(r.error_line);
    Print(": ");
    Print(r.error != nullptr ? r.error : "?");
    Print("\n");
  } else {
    Print(": ");
    PrintUnsigned(r.rows);
    Print(" rows, ");
    PrintUnsigned(r.mismatches);
    Print(" differ");
    if (r.mismatches != 0) {
      Print("; first: row ");
      PrintUnsigned(r.first_row);
      Print(" output column ");
      PrintUnsigned(r.first_column);
      Print(" log ");
      PrintHex64(r.first_log_bits);
      Print(" run ");
      PrintHex64(r.first_run_bits);
    }
    Print("\n");
  }
  TARGET_EXPECT(ok);
  TARGET_EXPECT(r.rows >= 400);
  TARGET_EXPECT(r.mismatches == 0);
}

}  // namespace

int TargetTest() noexcept {
  std::size_t logs = 0;
  for (std::size_t i = 0; i < kBlobCount; ++i) {
    const std::string_view name = kBlobs[i].name;
    if (name.size() > 4 && name.substr(name.size() - 4) == ".log") {
      ReplayOne(kBlobs[i]);
      ++logs;
    }
  }
  TARGET_EXPECT(logs >= 2);
  if (logs != 0) OneBitChangeIsCaught(kBlobs[kBlobCount - 1]);
  return Finish("replay");
}

}  // namespace rtire::target
