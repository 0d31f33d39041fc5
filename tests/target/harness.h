// A small assertion harness for the bare-metal target tests (googletest needs an OS). Output
// goes through a sink: semihosting on the target (target_main.cpp), stdout on a host. A program
// records its checks with TARGET_EXPECT and returns Finish(): 0 when every check passed.
// No allocation, no printf: numbers are formatted here.
#pragma once

#include <cstdint>

namespace rtire::target {

/// Where the harness writes text (NUL-terminated pieces). Set once by the program's main.
using TextSink = void (*)(const char* text);
void SetSink(TextSink sink) noexcept;

void Print(const char* text) noexcept;
void PrintUnsigned(std::uint64_t v) noexcept;
void PrintSigned(std::int64_t v) noexcept;
/// 16 hex digits (the bits of a double, say).
void PrintHex64(std::uint64_t v) noexcept;
/// A fixed-point decimal with `decimals` digits after the point (budgets, errors), no rounding
/// subtleties needed: the value is printed from v * 10^decimals truncated.
void PrintFixed(double v, int decimals) noexcept;

/// Records one check; prints the expression and location when it fails.
void Expect(bool ok, const char* what, const char* file, int line) noexcept;
#define TARGET_EXPECT(cond) ::rtire::target::Expect((cond), #cond, __FILE__, __LINE__)

/// Marks the program as skipped (reference data absent), with a reason.
void Skip(const char* reason) noexcept;

/// Checks run so far and failed so far.
std::uint32_t Checks() noexcept;
std::uint32_t Failures() noexcept;

/// Prints the summary line ("PASS name: N checks" or "FAIL name: F of N checks failed") and
/// returns the exit status: 0 pass, 1 fail, 77 skipped (ctest SKIP_RETURN_CODE).
int Finish(const char* name) noexcept;

/// The bits of a double.
std::uint64_t Bits(double v) noexcept;

}  // namespace rtire::target
