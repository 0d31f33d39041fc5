// rtire fit: the command line of fit::RunFitCommand (tools/fit/fit_run.h). docs/fit.md.
#include "rtire/fit_cmd.h"

#include <iostream>

#include "fit/fit_run.h"
#include "rtire/cli_parse.h"
#include "rtire/tyre_source.h"

namespace rtire::tools {

int RunFit(int argc, char** argv) {
  fit::RunOptions o;
  CLI::App app{
      "rtire fit: a tyre property file from measured data. Reads TYDEX 1.3 files (or CSV with\n"
      "--csv sae|iso), sorts the points into pure lateral, pure longitudinal and combined sweeps per\n"
      "load, camber and pressure, fits the model stage by stage with Ceres (the law rtire runs),\n"
      "writes OUT.tir and, with --report, fit.md, fit.html and one SVG overlay per bin. Exit 0 ok,\n"
      "1 a stage did not converge, 2 bad use or bad data. docs/fit.md.\n"
      "Templates: a .tir path or " + BuiltinList(),
      "rtire fit"};
  app.add_option("--model", o.model, "mf61, mf62, mf52, fiala, linear or harty")->capture_default_str();
  app.add_option("--data", o.data, "measurement files (TYDEX, or CSV with --csv)")->required()->expected(1, -1);
  app.add_option("--csv", o.csv, "the data are CSV: sae (TTC names and signs) or iso (rtire's names, SI)")
      ->check(CLI::IsMember({"sae", "iso"}));
  app.add_option("--template", o.template_tir, "starting values and unfitted sections from this property file");
  app.add_option("--stages", o.stages, "stages to run, comma separated (mf: fx0,fy0,mz0,fx,fy,mz,mx,my)")
      ->delimiter(',');
  app.add_option("--fix", o.fix, "parameter keys held at their start, comma separated")->delimiter(',');
  app.add_option("--skip-seconds", o.skip_seconds, "drop the first S seconds of each file (warm-up)")
      ->check(CLI::Range(0.0, 1e6));
  app.add_flag("--robust", o.robust, "Huber loss (outliers weigh less)");
  app.add_option("--max-iterations", o.max_iterations, "iterations per pass of a stage")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  app.add_option("-o,--out", o.out_tir, "the property file to write")->required();
  app.add_option("--report", o.report_dir, "directory for fit.md, fit.html and the SVGs");
  if (const int status = ParseCommandLine(app, "rtire fit", argc, argv); status >= 0) return status;
  return fit::RunFitCommand(o, std::cout, std::cerr);
}

}  // namespace rtire::tools
