// rtire: command-line entry point. Subcommands live in their own files.
#include <cstring>
#include <iostream>

#include "rtire/drive_cmd.h"
#include "rtire/eval_cmd.h"
#ifdef RTIRE_HAVE_FIT
#include "rtire/fit_cmd.h"
#endif
#include "rtire/replay_cmd.h"
#include "rtire/report_cmd.h"
#include "rtire/rig_cmd.h"
#include "rtire/road_cmd.h"
#include "rtire/tir_cmd.h"

namespace {

constexpr const char* kUsage =
    "usage: rtire <command> [options]\n"
    "commands:\n"
    "  eval     steady-state evaluation of a force law over a CSV of operating points\n"
    "  tir      property-file tools: rtire tir check FILE, rtire tir export-model FILE -o OUT\n"
    "  replay   runtime replay logs: rtire replay record|check|list\n"
    "  rig      virtual tyre test rig: the verification matrix, forward and reverse\n"
    "  report   a tyre's characteristics (stiffnesses, peaks, radii) as tables and plots\n"
    "  road     roads: check and evaluate OpenCRG files, the enveloping contact, generated roads\n"
    "  drive    a vehicle on rtire's tyres: step steer, ... (CSV, SVG, checks; replay)\n"
#ifdef RTIRE_HAVE_FIT
    "  fit      a property file from measured data (TYDEX, CSV): staged fits, report\n"
#endif
    "Run 'rtire <command> --help' for the options of a command.\n";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    std::cout << kUsage;
    return argc < 2 ? 2 : 0;
  }
  const char* cmd = argv[1];
  if (std::strcmp(cmd, "eval") == 0) return rtire::tools::RunEval(argc - 2, argv + 2);
  if (std::strcmp(cmd, "tir") == 0) return rtire::tools::RunTir(argc - 2, argv + 2);
  if (std::strcmp(cmd, "replay") == 0) return rtire::tools::RunReplay(argc - 2, argv + 2);
  if (std::strcmp(cmd, "rig") == 0) return rtire::tools::RunRig(argc - 2, argv + 2);
  if (std::strcmp(cmd, "report") == 0) return rtire::tools::RunReport(argc - 2, argv + 2);
  if (std::strcmp(cmd, "road") == 0) return rtire::tools::RunRoad(argc - 2, argv + 2);
  if (std::strcmp(cmd, "drive") == 0) return rtire::tools::RunDrive(argc - 1, argv + 1);
#ifdef RTIRE_HAVE_FIT
  if (std::strcmp(cmd, "fit") == 0) return rtire::tools::RunFit(argc - 2, argv + 2);
#endif
  std::cerr << "rtire: unknown command '" << cmd << "'\n" << kUsage;
  return 2;
}
