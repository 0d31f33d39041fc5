// rtire replay: record | check | list. Exit codes: 0 ok, 1 mismatch, 2 usage or I/O error.
#include "rtire/replay_cmd.h"

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "rtire/replay_log.h"
#include "rtire/text_file.h"
#include "rtire/tyre_source.h"

namespace rtire::tools {
namespace {

constexpr const char* kHelp =
    "usage: rtire replay record --scenario NAME [--tir FILE|builtin:NAME] [--dt-ns N] [--out LOG]\n"
    "       rtire replay check LOG\n"
    "       rtire replay list\n"
    "\n"
    "record  runs a built-in runtime scenario and writes the replay log (every input and output\n"
    "        of every step, doubles as exact hex floats) to LOG or stdout.\n"
    "check   re-runs the inputs of LOG through a fresh Tire and compares every output bit for\n"
    "        bit; exit 0 if identical, 1 on the first differing row (reported), 2 on errors.\n"
    "list    prints the scenario names.\n"
    "Default tyre builtin:harty_car, default dt 1000000 ns (1 kHz).\n";

}  // namespace

int RunReplay(int argc, char** argv) {
  if (argc < 1) {
    std::cerr << kHelp;
    return 2;
  }
  const std::string sub = argv[0];
  if (sub == "--help" || sub == "-h") {
    std::cout << kHelp;
    return 0;
  }
  if (sub == "list") {
    for (const std::string& n : ReplayScenarioNames()) std::cout << n << "\n";
    return 0;
  }
  if (sub == "record") {
    std::string scenario, tyre = "builtin:harty_car", out;
    long long dt_ns = 1'000'000;
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      const bool has_value = i + 1 < argc;
      if (a == "--scenario" && has_value) scenario = argv[++i];
      else if (a == "--tir" && has_value) tyre = argv[++i];
      else if (a == "--out" && has_value) out = argv[++i];
      else if (a == "--dt-ns" && has_value) dt_ns = std::strtoll(argv[++i], nullptr, 10);
      else {
        std::cerr << "rtire replay record: unknown or incomplete option '" << a << "'\n" << kHelp;
        return 2;
      }
    }
    if (scenario.empty() || dt_ns <= 0) {
      std::cerr << "rtire replay record: --scenario is required and --dt-ns must be > 0\n";
      return 2;
    }
    ReplayRecording rec;
    std::string text, error;
    if (!RecordScenario(scenario, tyre, Dt{dt_ns}, rec, error) || !FormatLog(rec, text, error)) {
      std::cerr << "rtire replay record: " << error << "\n";
      return 2;
    }
    if (out.empty()) {
      std::cout << text;
      return 0;
    }
    std::ofstream f(out, std::ios::binary);
    f << text;
    if (!f) {
      std::cerr << "rtire replay record: cannot write " << out << "\n";
      return 2;
    }
    return 0;
  }
  if (sub == "check") {
    if (argc != 2) {
      std::cerr << "rtire replay check: expected one LOG file\n";
      return 2;
    }
    std::string text, error;
    if (!ReadTextFile(argv[1], text, error)) {
      std::cerr << "rtire replay check: " << error << "\n";
      return 2;
    }
    ReplayCheck r;
    if (!CheckLog(text, r, error)) {
      std::cerr << argv[1] << ": error: " << error << "\n";
      return 2;
    }
    if (r.mismatches > 0) {
      std::cout << argv[1] << ": " << r.mismatches << " of " << r.rows << " rows differ; first: " << r.first << "\n";
      return 1;
    }
    std::cout << argv[1] << ": " << r.rows << " rows identical\n";
    return 0;
  }
  std::cerr << "rtire replay: unknown subcommand '" << sub << "'\n" << kHelp;
  return 2;
}

}  // namespace rtire::tools
