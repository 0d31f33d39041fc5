// rtire tir check FILE: parse, load, validate; print warnings; for the Magic Formula also the
// coefficient check in the spirit of MFeval's (mf::CheckCoefficients). rtire tir export-model:
// export_model_cmd.cpp.
#include "rtire/tir_cmd.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "rtire/export_model_cmd.h"
#include "rtire/models.h"
#include "rtire/tyre_source.h"

namespace rtire::tools {
namespace {

// Runs the MF coefficient check; prints the findings. True if every check passed.
bool CheckMf(const std::string& name, const mf::Params& p) {
  static mf::CheckReport report;  // fixed capacity, no heap
  report = mf::CheckReport{};
  const Status s = mf::CheckCoefficients(p, report);
  for (std::size_t i = 0; i < report.count; ++i) {
    const mf::Finding& f = report.findings[i];
    char buf[384];
    std::snprintf(buf, sizeof buf,
                  "%s: check failed: %s (worst %.6g at Fz %.6g N, kappa %.4g, alpha %.4g rad, "
                  "gamma %.4g rad, p %.6g Pa; fails at %u of %u samples: %s)",
                  name.c_str(), mf::CheckName(f.check), static_cast<double>(f.worst),
                  static_cast<double>(f.Fz_N), static_cast<double>(f.kappa),
                  static_cast<double>(f.alpha_rad), static_cast<double>(f.gamma_rad),
                  static_cast<double>(f.p_pa), f.failures, f.checked, mf::CheckDomain(f.check));
    std::cout << buf << "\n";
  }
  std::cout << name << ": coefficient check: " << (s == Status::kOk ? "passed" : "FAILED") << " ("
            << report.points << " operating points: loads x pressures x cambers)\n";
  return s == Status::kOk;
}

constexpr const char* kUsage =
    "usage: rtire tir check FILE|builtin:NAME [--model NAME]\n"
    "       rtire tir export-model FILE|builtin:NAME -o OUT [--format bin|c] [--name SYMBOL]\n"
    "check: parses and validates a property file; prints warnings (unknown keys and\n"
    "blocks, suspicious values); for Magic Formula files also runs the coefficient\n"
    "check (shape factors, curvatures, stiffnesses over a grid of loads, slips,\n"
    "cambers and pressures). Exits 1 on a failed check, 2 on any error.\n"
    "export-model: writes the loaded model as a blob for a target (--help for more).\n";

}  // namespace

int RunTir(int argc, char** argv) {
  if (argc >= 1 && std::strcmp(argv[0], "export-model") == 0) return RunExportModel(argc - 1, argv + 1);
  if (argc < 1 || std::strcmp(argv[0], "check") != 0) {
    const bool help = argc >= 1 && (std::strcmp(argv[0], "--help") == 0 || std::strcmp(argv[0], "-h") == 0);
    if (!help && argc >= 1) std::cerr << "rtire tir: unknown subcommand '" << argv[0] << "'\n";
    (help ? std::cout : std::cerr) << kUsage;
    return help ? 0 : 2;
  }
  std::string name, model_name;
  CLI::App app("rtire tir check", "rtire tir check");
  app.add_option("FILE", name)->required();
  app.add_option("--model", model_name);
  std::vector<std::string> args(argv + 1, argv + argc);
  std::reverse(args.begin(), args.end());  // CLI11 takes the arguments last first
  try {
    app.parse(args);
  } catch (const CLI::CallForHelp&) {
    std::cout << kUsage;
    return 0;
  } catch (const CLI::ParseError& e) {
    std::cerr << "rtire tir check: " << e.what() << "\n" << kUsage;
    return 2;
  }
  ModelKind kind = ModelKind::kNone;
  if (!model_name.empty()) {
    kind = ModelFromName(model_name);
    if (kind == ModelKind::kNone) {
      std::cerr << "rtire tir check: unknown model '" << model_name << "'\n";
      return 2;
    }
  }
  LoadedTyre t;
  std::string err;
  if (!LoadTyre(name, kind, t, err)) {
    std::cerr << err << "\n";
    // An MF file that fails validation is still read for the coefficient check.
    if (t.doc != nullptr && (kind == ModelKind::kMagicFormula ||
                             (kind == ModelKind::kNone && DetectModel(*t.doc) == ModelKind::kMagicFormula))) {
      static mf::Params p;
      LoadError le;
      mf::LoadOptions opt;
      opt.validate = false;
      if (mf::Load(*t.doc, p, le, opt) == Status::kOk) (void)CheckMf(name, p);
    }
    return 2;
  }
  std::cout << FormatWarnings(t);
  bool ok = true;
  if (t.model.kind == ModelKind::kMagicFormula) ok = CheckMf(name, t.model.mf);
  std::cout << name << ": " << (ok ? "ok" : "FAILED") << ": model " << ModelName(t.model.kind)
            << ", " << t.doc->entry_count() << " entries, "
            << t.doc->warning_count() + t.doc->dropped_warning_count() << " warnings\n";
  return ok ? 0 : 1;
}

}  // namespace rtire::tools
