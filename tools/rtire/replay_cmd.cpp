// rtire replay: record | check | list. Exit codes: 0 ok, 1 mismatch, 2 usage or I/O error.
#include "rtire/replay_cmd.h"

#include <cstdint>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "replay/replay_log.h"
#include "rtire/cli_parse.h"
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
    std::int64_t dt_ns = 1'000'000;
    CLI::App app{"rtire replay record: runs a built-in runtime scenario (rtire replay list) and writes its log",
                 "rtire replay record"};
    app.add_option("--scenario", scenario, "the scenario")->required();
    app.add_option("--tir", tyre, "tyre property file or builtin:NAME")->capture_default_str();
    app.add_option("--out", out, "the log file (default: stdout)");
    app.add_option("--dt-ns", dt_ns, "fixed step, ns")->capture_default_str()->check(CLI::PositiveNumber);
    if (const int status = ParseCommandLine(app, "rtire replay record", argc - 1, argv + 1); status >= 0) return status;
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
    std::string log;
    CLI::App app{"rtire replay check: re-runs a log's inputs through a fresh Tire and compares every output bit "
                 "for bit (exit 0 identical, 1 a row differs, 2 a malformed log)",
                 "rtire replay check"};
    app.add_option("LOG", log, "the replay log")->required();
    if (const int status = ParseCommandLine(app, "rtire replay check", argc - 1, argv + 1); status >= 0) return status;
    std::string text, error;
    if (!ReadTextFile(log, text, error)) {
      std::cerr << "rtire replay check: " << error << "\n";
      return 2;
    }
    ReplayCheck r;
    if (!CheckLog(text, r, error)) {
      std::cerr << log << ": error: " << error << "\n";
      return 2;
    }
    if (r.mismatches > 0) {
      std::cout << log << ": " << r.mismatches << " of " << r.rows << " rows differ; first: " << r.first << "\n";
      return 1;
    }
    std::cout << log << ": " << r.rows << " rows identical\n";
    return 0;
  }
  std::cerr << "rtire replay: unknown subcommand '" << sub << "'\n" << kHelp;
  return 2;
}

}  // namespace rtire::tools
