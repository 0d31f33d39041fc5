#include "harness.h"

#include <cstring>

namespace rtire::target {
namespace {

// The program's single-threaded check counters (test code, not core).
TextSink g_sink = nullptr;
std::uint32_t g_checks = 0;
std::uint32_t g_failures = 0;
const char* g_skip_reason = nullptr;

}  // namespace

void SetSink(TextSink sink) noexcept { g_sink = sink; }

void Print(const char* text) noexcept {
  if (g_sink != nullptr) g_sink(text);
}

void PrintUnsigned(std::uint64_t v) noexcept {
  char buf[24];
  char* p = buf + sizeof buf;
  *--p = '\0';
  do {
    *--p = static_cast<char>('0' + v % 10);
    v /= 10;
  } while (v != 0);
  Print(p);
}

void PrintSigned(std::int64_t v) noexcept {
  if (v < 0) {
    Print("-");
    PrintUnsigned(static_cast<std::uint64_t>(-(v + 1)) + 1);
  } else {
    PrintUnsigned(static_cast<std::uint64_t>(v));
  }
}

void PrintHex64(std::uint64_t v) noexcept {
  char buf[17];
  for (int i = 15; i >= 0; --i) {
    buf[i] = "0123456789abcdef"[v & 0xF];
    v >>= 4;
  }
  buf[16] = '\0';
  Print(buf);
}

void PrintFixed(double v, int decimals) noexcept {
  if (!(v == v)) {
    Print("nan");
    return;
  }
  if (v < 0) {
    Print("-");
    v = -v;
  }
  if (v > 1e15) {
    Print("huge");
    return;
  }
  std::uint64_t scale = 1;
  for (int i = 0; i < decimals; ++i) scale *= 10;
  const std::uint64_t fixed = static_cast<std::uint64_t>(v * static_cast<double>(scale));
  PrintUnsigned(fixed / scale);
  if (decimals > 0) {
    Print(".");
    char buf[24];
    std::uint64_t frac = fixed % scale;
    for (int i = decimals - 1; i >= 0; --i) {
      buf[i] = static_cast<char>('0' + frac % 10);
      frac /= 10;
    }
    buf[decimals] = '\0';
    Print(buf);
  }
}

void Expect(bool ok, const char* what, const char* file, int line) noexcept {
  ++g_checks;
  if (ok) return;
  ++g_failures;
  Print("check failed: ");
  Print(what);
  Print(" at ");
  Print(file);
  Print(":");
  PrintUnsigned(static_cast<std::uint64_t>(line));
  Print("\n");
}

void Skip(const char* reason) noexcept { g_skip_reason = reason; }

std::uint32_t Checks() noexcept { return g_checks; }
std::uint32_t Failures() noexcept { return g_failures; }

int Finish(const char* name) noexcept {
  if (g_failures == 0 && g_skip_reason != nullptr) {
    Print("SKIP ");
    Print(name);
    Print(": ");
    Print(g_skip_reason);
    Print("\n");
    return 77;
  }
  Print(g_failures == 0 && g_checks > 0 ? "PASS " : "FAIL ");
  Print(name);
  Print(": ");
  if (g_failures != 0) {
    PrintUnsigned(g_failures);
    Print(" of ");
  }
  PrintUnsigned(g_checks);
  Print(g_failures != 0 ? " checks failed\n" : " checks\n");
  // A program that checked nothing has proven nothing.
  return g_failures == 0 && g_checks > 0 ? 0 : 1;
}

std::uint64_t Bits(double v) noexcept {
  std::uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

}  // namespace rtire::target
