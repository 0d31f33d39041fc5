// Fuzz target: the replay-log reader (tools/replay/replay_log.h CheckLog over replay/log_format.h) on any text. Contract:
// no crash, no sanitizer finding; on success the rows compared are counted and the mismatches
// are at most the rows; on failure an error message. The target's resolver gives only built-in
// tyres ("tyre builtin:NAME"), so it never opens a file, and loads each of them once: the .tir
// parser and the loaders are fuzz_tir's subject, and re-parsing a built-in tyre on every input
// would spend most of this target's time there.
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "fuzz_common.h"
#include "replay/replay_log.h"
#include "rtire/tyre_source.h"

namespace {

const rtire::Model* BuiltinOnly(const std::string& spec, std::string& error) {
  static std::map<std::string, std::unique_ptr<rtire::tools::LoadedTyre>> loaded;
  const auto found = loaded.find(spec);
  if (found != loaded.end()) return &found->second->model;
  if (spec.rfind("builtin:", 0) != 0) {
    error = "the fuzz target reads built-in tyres only: " + spec;
    return nullptr;
  }
  auto tyre = std::make_unique<rtire::tools::LoadedTyre>();
  if (!rtire::tools::LoadTyre(spec, rtire::ModelKind::kNone, *tyre, error)) return nullptr;
  return &loaded.emplace(spec, std::move(tyre)).first->second->model;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rtire;
  const std::string text(reinterpret_cast<const char*>(data), size);
  tools::ReplayCheck r;
  std::string error;
  if (tools::CheckLog(text, BuiltinOnly, r, error)) {
    fuzz::Check(r.mismatches <= r.rows, "more mismatches than rows");
    fuzz::Check((r.mismatches == 0) == r.first.empty(), "a mismatch without its description");
  } else {
    fuzz::Check(!error.empty(), "CheckLog failed without a message");
  }
  return 0;
}
