// rtire eval: one CSV row in, one CSV row of ISO-W forces and moments out. See docs/eval.md.
#include "rtire/eval_cmd.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "rtire/builtin_tyres.h"
#include "rtire/csv_io.h"
#include "rtire/model.h"
#include "rtire/text_file.h"
#include "rtire/tyre_source.h"

namespace rtire::tools {
namespace {

constexpr const char* kHelp =
    "usage: rtire eval [--tir FILE|builtin:NAME] [--model NAME] [--in FILE] [--out FILE] [--extras]\n"
    "                  [--use-mode N] [--kappa iso|running]\n"
    "\n"
    "Steady-state evaluation of a tyre force law, one CSV row per operating point.\n"
    "Input columns (any order; missing ones take the default; unknown ones are an error):\n"
    "  fz_n          vertical load, N (>= 0)                          (or pen_m)\n"
    "  pen_m         penetration, m (> 0 in contact); load from the model's vertical law\n"
    "  pen_rate_mps  penetration rate, m/s, positive compressing       default 0\n"
    "  kappa         longitudinal slip (-), ISO -V_sx/|V_x|: > 0 gives F_x > 0, -1 locked\n"
    "                running forward (see --kappa)                        default 0\n"
    "  alpha_rad     slip angle, rad, ISO: alpha > 0 gives F_y < 0       default 0\n"
    "  gamma_rad     inclination, rad, > 0 top leaning to -y (right)     default 0\n"
    "  phit_1pm      turn slip, 1/m                                      default 0\n"
    "  vx_mps        longitudinal speed, m/s; its sign is the running direction  default 10\n"
    "  omega_radps   wheel spin, rad/s (optional)\n"
    "  p_pa          inflation pressure, Pa (0: the model's nominal)     default 0\n"
    "  mu_road       road friction scale (-)                             default 1\n"
    "  kappa_t, alpha_t_rad  transient (lagged) slips                    default = kinematic\n"
    "Output: fx_n,fy_n,fz_n,mx_nm,my_nm,mz_nm (ISO-W at the contact point, N and N m),\n"
    "then flags ('ok' or health names joined by '|'); with --extras the derived quantities\n"
    "re_m,rl_m,rho_m,contact_length_m,contact_width_m,trail_m,mzr_nm,mu_x,mu_y,cx_npm,cy_npm,\n"
    "cz_npm,kxk_n,kya_nprad,sigma_x_m,sigma_y_m. Numbers round-trip exactly.\n"
    "--use-mode N: MFeval's use-mode digits for Magic Formula tyres (hundreds: 1 limits and\n"
    "low-speed model on, 2 off; tens: 1 alpha/gamma as TNO, 2 alpha*/gamma* as the book; units:\n"
    "1 no turn slip, 2 turn slip). Default 111.\n"
    "--kappa iso|running: the convention of the kappa and kappa_t columns. iso (default): the ISO\n"
    "slip -V_sx/|V_x| every law takes. running: the running-direction slip -V_sx/V_x of ADAMS and\n"
    "MFeval reference tables (> 0 driving, -1 locked, in either direction); negated for vx < 0.\n"
    "Default tyre: builtin:" "harty_tg2" "; built-in tyres: ";

enum Column {
  kFz, kPen, kPenRate, kKappa, kAlpha, kGamma, kPhit, kVx, kOmega, kP, kMu, kKappaT, kAlphaT, kColumnCount
};
constexpr const char* kColumnNames[kColumnCount] = {
    "fz_n", "pen_m", "pen_rate_mps", "kappa", "alpha_rad", "gamma_rad", "phit_1pm",
    "vx_mps", "omega_radps", "p_pa", "mu_road", "kappa_t", "alpha_t_rad"};
constexpr double kDefaultVx_mps = 10.0;

struct Options {
  std::string tir = std::string("builtin:") + kDefaultTyre;
  std::string model, in, out;
  int use_mode = 0;            ///< 0: not given
  std::string kappa = "iso";   ///< the kappa columns' convention: "iso" or "running"
  bool extras = false;
};

std::string Where(const std::string& file, int line, int col) {
  return file + ":" + std::to_string(line) + ":" + std::to_string(col) + ": error: ";
}

// CLI11 (Debian libcli11-dev, header-only); its own help is off: --help prints kHelp (RunEval).
bool ParseArgs(int argc, char** argv, Options& o, std::string& err) {
  CLI::App app{"rtire eval", "rtire eval"};
  app.set_help_flag();
  app.allow_extras(false);
  app.add_option("--tir", o.tir);
  app.add_option("--model", o.model);
  app.add_option("--in", o.in);
  app.add_option("--out", o.out);
  app.add_option("--use-mode", o.use_mode)
      ->check(CLI::IsMember({111, 112, 121, 122, 211, 212, 221, 222}));
  app.add_option("--kappa", o.kappa)->check(CLI::IsMember({"running", "iso"}));
  app.add_flag("--extras", o.extras);
  std::vector<std::string> args(argv, argv + argc);
  std::reverse(args.begin(), args.end());  // CLI11's vector form takes the arguments last first
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    err = std::string("rtire eval: ") + e.what() + " (see rtire eval --help)";
    return false;
  }
  return true;
}

void AppendRow(std::string& out, const ForceOutput& f, bool extras) {
  const double v[] = {f.Fx_N, f.Fy_N, f.Fz_N, f.Mx_Nm, f.My_Nm, f.Mz_Nm};
  for (const double x : v) out += FormatExact(x) + ",";
  char flags[160];
  FormatHealth(f.health, flags, sizeof flags);
  out += flags[0] != '\0' ? flags : "ok";
  if (extras) {
    const ModelExtras& e = f.extras;
    const double x[] = {e.Re_m, e.Rl_m, e.rho_m, e.contact_length_m, e.contact_width_m,
                        e.trail_m, e.Mzr_Nm, e.mu_x, e.mu_y, e.Cx_Npm, e.Cy_Npm, e.Cz_Npm,
                        e.Kxk_N, e.Kya_Nprad, e.sigma_x_m, e.sigma_y_m};
    for (const double y : x) out += "," + FormatExact(y);
  }
  out += "\n";
}

}  // namespace

bool EvalCsv(const Model& model, const std::string& text, const std::string& in_name, bool extras,
             bool running_kappa, std::string& result, std::string& error) {
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  std::vector<int> map;  // input column -> Column
  bool have[kColumnCount] = {};
  result = "fx_n,fy_n,fz_n,mx_nm,my_nm,mz_nm,flags";
  if (extras)
    result += ",re_m,rl_m,rho_m,contact_length_m,contact_width_m,trail_m,mzr_nm,mu_x,mu_y,"
              "cx_npm,cy_npm,cz_npm,kxk_n,kya_nprad,sigma_x_m,sigma_y_m";
  result += "\n";
  bool header_done = false;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    const CsvRow row = SplitCsvLine(line, line_no);
    if (!header_done) {
      for (const CsvCell& c : row.cells) {
        int col = -1;
        for (int k = 0; k < kColumnCount; ++k)
          if (c.text == kColumnNames[k]) col = k;
        if (col < 0) {
          error = Where(in_name, line_no, c.column) + "unknown column '" + c.text + "'";
          return false;
        }
        if (have[col]) {
          error = Where(in_name, line_no, c.column) + "duplicate column '" + c.text + "'";
          return false;
        }
        have[col] = true;
        map.push_back(col);
      }
      if (have[kFz] == have[kPen]) {
        error = Where(in_name, line_no, 1) + "give exactly one of fz_n or pen_m";
        return false;
      }
      header_done = true;
      continue;
    }
    if (row.cells.size() != map.size()) {
      error = Where(in_name, line_no, 1) + "expected " + std::to_string(map.size()) +
              " values, found " + std::to_string(row.cells.size());
      return false;
    }
    double v[kColumnCount] = {};
    v[kVx] = kDefaultVx_mps;
    v[kMu] = 1.0;
    for (std::size_t i = 0; i < map.size(); ++i) {
      if (!ParseCsvNumber(row.cells[i].text, v[map[i]])) {
        error = Where(in_name, line_no, row.cells[i].column) + "malformed number '" +
                row.cells[i].text + "' in column " + kColumnNames[map[i]];
        return false;
      }
    }
    SlipInput s;
    s.kappa = v[kKappa];
    s.alpha_rad = v[kAlpha];
    s.gamma_rad = v[kGamma];
    s.phit_1pm = v[kPhit];
    s.vx_mps = v[kVx];
    s.omega_radps = v[kOmega];
    s.omega_given = have[kOmega];
    s.p_pa = v[kP];
    s.mu_road = v[kMu];
    s.pen_rate_mps = v[kPenRate];
    s = MakeSteadyState(s);
    if (have[kKappaT]) s.kappa_t = v[kKappaT];
    if (have[kAlphaT]) s.alpha_t_rad = v[kAlphaT];
    if (running_kappa && s.vx_mps < 0) {  // -V_sx/V_x to the ISO -V_sx/|V_x| every law takes
      s.kappa = -s.kappa;
      s.kappa_t = -s.kappa_t;
    }
    s.Fz_N = have[kFz] ? v[kFz] : VerticalForce(model, v[kPen], v[kPenRate], s);
    AppendRow(result, Evaluate(model, s), extras);
  }
  if (!header_done) {
    error = in_name + ":1:1: error: no header line";
    return false;
  }
  return true;
}

int RunEval(int argc, char** argv) {
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      std::cout << kHelp << BuiltinList() << "\n";
      return 0;
    }
  }
  Options o;
  std::string err;
  if (!ParseArgs(argc, argv, o, err)) {
    std::cerr << err << "\n";
    return 2;
  }
  LoadedTyre tyre;
  if (!LoadCommandTyre("rtire eval", o.tir, o.model, tyre)) return 2;
  if (o.use_mode != 0) {
    if (tyre.model.kind != KindOf<mf::Params>() ||
        !mf::OptionsFromUseMode(o.use_mode, tyre.model.mf.options)) {
      std::cerr << "rtire eval: --use-mode takes MFeval's digits (111, 112, 121, 122, 211, 212, "
                   "221, 222) and applies to Magic Formula tyres only\n";
      return 2;
    }
  }

  const std::string in_name = o.in.empty() ? "<stdin>" : o.in;
  std::string text, read_error;
  const bool read_ok = o.in.empty() ? ReadTextStream(std::cin, in_name, text, read_error)
                                    : ReadTextFile(o.in, text, read_error);
  if (!read_ok) {
    std::cerr << read_error << "\n";
    return 2;
  }
  std::string result, error;
  if (!EvalCsv(tyre.model, text, in_name, o.extras, o.kappa == "running", result, error)) {
    std::cerr << error << "\n";
    return 2;
  }
  // Nothing is written until every row has been evaluated: no partial output on error.
  if (o.out.empty()) {
    std::cout << result;
    return std::cout.good() ? 0 : 1;
  }
  const std::string tmp = o.out + ".partial";
  {
    std::ofstream f(tmp, std::ios::binary);
    f << result;
    if (!f) {
      std::cerr << o.out << ": error: cannot write file\n";
      std::remove(tmp.c_str());
      return 2;
    }
  }
  if (std::rename(tmp.c_str(), o.out.c_str()) != 0) {
    std::cerr << o.out << ": error: cannot write file\n";
    std::remove(tmp.c_str());
    return 2;
  }
  return 0;
}

}  // namespace rtire::tools
