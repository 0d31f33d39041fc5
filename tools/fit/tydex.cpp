#include "fit/tydex.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "fit/units.h"
#include "rtire/csv_io.h"

namespace rtire::fit {
namespace {

constexpr std::size_t kNameEnd = 10, kDescEnd = 40, kUnitEnd = 50;

std::string Trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

std::string Field(const std::string& line, std::size_t begin, std::size_t end) {
  if (begin >= line.size()) return "";
  return Trim(line.substr(begin, std::min(end, line.size()) - begin));
}

std::vector<std::string> Tokens(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string t; in >> t;) out.push_back(t);
  return out;
}

bool Fail(DataError& err, const std::string& file, int line, const std::string& channel, const std::string& msg) {
  err = DataError{file, line, channel, msg};
  return false;
}

// One fixed-width item line (constant, channel or header entry).
bool ParseItem(const std::string& line, int line_no, bool channel, const std::string& file, TydexItem& out,
               DataError& err) {
  out.name = Field(line, 0, kNameEnd);
  out.line = line_no;
  if (out.name.empty()) return Fail(err, file, line_no, "", "item line without a name in columns 1-10");
  if (line.size() <= kUnitEnd)
    return Fail(err, file, line_no, out.name, "truncated line: nothing after the unit field (column 50)");
  out.description = Field(line, kNameEnd, kDescEnd);
  out.unit = Field(line, kDescEnd, kUnitEnd);
  out.value = Trim(line.substr(kUnitEnd));
  if (!channel) return true;
  const std::vector<std::string> t = Tokens(out.value);
  double* dst[3] = {&out.factor, &out.meas_offset, &out.phys_offset};
  for (std::size_t i = 0; i < t.size() && i < 3; ++i)
    if (!tools::ParseCsvNumber(t[i], *dst[i]) || !std::isfinite(*dst[i]))
      return Fail(err, file, line_no, out.name, "factor/offset '" + t[i] + "' is not a finite number");
  if (t.empty()) return Fail(err, file, line_no, out.name, "channel without a conversion factor");
  return true;
}

enum class Block { kNone, kHeader, kComments, kConstants, kChannels, kData, kEnd };

bool BlockOf(const std::string& s, Block& b) {
  static const struct { const char* name; Block block; } kBlocks[] = {
      {"**HEADER", Block::kHeader},       {"**COMMENTS", Block::kComments}, {"**CONSTANTS", Block::kConstants},
      {"**MEASURCHANNELS", Block::kChannels}, {"**MEASURDATA", Block::kData}, {"**END", Block::kEnd}};
  for (const auto& k : kBlocks)
    if (s == k.name) {
      b = k.block;
      return true;
    }
  return false;
}

std::string Pad(const std::string& s, std::size_t width) {
  std::string o = s.substr(0, width);
  o.resize(width, ' ');
  return o;
}

// How one TYDEX channel maps onto a Sample.
struct ChannelMap {
  const char* names[2];
  Dimension dim;
  double Sample::*field;
  std::uint16_t bit;  ///< Channel bit, 0 for inputs
};
const ChannelMap kChannelMaps[] = {
    {{"RUNTIME", "RUNTIME"}, Dimension::kTime, &Sample::t_s, 0},
    {{"FZW", "FZ"}, Dimension::kForce, &Sample::Fz_N, 0},
    {{"LONGSLIP", "LONGSLIP"}, Dimension::kSlip, &Sample::kappa, 0},
    {{"SLIPANGL", "SLIPANGL"}, Dimension::kAngle, &Sample::alpha_rad, 0},
    {{"INCLANGL", "INCLANGL"}, Dimension::kAngle, &Sample::gamma_rad, 0},
    {{"LONGVEL", "LONGVEL"}, Dimension::kSpeed, &Sample::vx_mps, 0},
    {{"INFLPRES", "INFLPRES"}, Dimension::kPressure, &Sample::p_pa, 0},
    {{"FX", "FXW"}, Dimension::kForce, &Sample::Fx_N, kFx},
    {{"FYW", "FY"}, Dimension::kForce, &Sample::Fy_N, kFy},
    {{"MXW", "MX"}, Dimension::kMoment, &Sample::Mx_Nm, kMx},
    {{"MYW", "MY"}, Dimension::kMoment, &Sample::My_Nm, kMy},
    {{"MZW", "MZ"}, Dimension::kMoment, &Sample::Mz_Nm, kMz},
};
constexpr const char* kRequired[] = {"FZW", "LONGSLIP", "SLIPANGL", "LONGVEL"};

const ChannelMap* MapOf(const std::string& name) {
  for (const ChannelMap& m : kChannelMaps)
    if (name == m.names[0] || name == m.names[1]) return &m;
  return nullptr;
}

// The constants that give prerequisites: value in SI or false with err.
bool ConstantSi(const TydexItem& c, Dimension d, const std::string& file, double& si, DataError& err) {
  double v = 0, factor = 1;
  if (!tools::ParseCsvNumber(c.value, v) || !std::isfinite(v))
    return Fail(err, file, c.line, c.name, "value '" + c.value + "' is not a finite number");
  if (!UnitFactor(c.unit, d, factor))
    return Fail(err, file, c.line, c.name, "unknown " + std::string(DimensionName(d)) + " unit '" + c.unit + "'");
  si = v * factor;
  return true;
}

bool ApplyConstants(const TydexFile& f, const std::string& file, Prerequisites& pre, DataError& err) {
  const TydexItem *width = nullptr, *aspect = nullptr, *rim = nullptr;
  double width_m = 0, aspect_1 = 0, rim_d_m = 0;
  for (const TydexItem& c : f.constants) {
    const std::string where = file + ":" + std::to_string(c.line) + " " + c.name;
    double v = 0;
    if (c.name == "FZW") {
      if (!ConstantSi(c, Dimension::kForce, file, v, err)) return false;
      if (!pre.FNOMIN.known()) pre.FNOMIN = {v, "TYDEX constant FZW (" + where + ")"};
    } else if (c.name == "INFLPRES") {
      if (!ConstantSi(c, Dimension::kPressure, file, v, err)) return false;
      if (!pre.NOMPRES.known()) pre.NOMPRES = {v, "TYDEX constant INFLPRES (" + where + ")"};
    } else if (c.name == "NOMWIDTH") {
      if (!ConstantSi(c, Dimension::kLength, file, width_m, err)) return false;
      width = &c;
    } else if (c.name == "ASPRATIO") {
      if (!ConstantSi(c, Dimension::kRatio, file, aspect_1, err)) return false;
      aspect = &c;
    } else if (c.name == "RIMDIAME") {
      if (!ConstantSi(c, Dimension::kLength, file, rim_d_m, err)) return false;
      rim = &c;
    }
  }
  if (width && !pre.WIDTH.known()) pre.WIDTH = {width_m, "TYDEX constant NOMWIDTH (" + file + ")"};
  if (aspect && !pre.ASPECT_RATIO.known()) pre.ASPECT_RATIO = {aspect_1, "TYDEX constant ASPRATIO (" + file + ")"};
  if (rim && !pre.RIM_RADIUS.known()) pre.RIM_RADIUS = {rim_d_m / 2, "TYDEX constant RIMDIAME / 2 (" + file + ")"};
  if (width && aspect && rim && !pre.UNLOADED_RADIUS.known())
    pre.UNLOADED_RADIUS = {rim_d_m / 2 + width_m * aspect_1,
                           "RIMDIAME / 2 + NOMWIDTH x ASPRATIO (TYDEX constants, " + file + ")"};
  return true;
}

}  // namespace

bool ParseTydex(const std::string& text, const std::string& file, TydexFile& out, DataError& err) {
  out = TydexFile{};
  Block block = Block::kNone;
  int order = 0;  // blocks must come in the format's order
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string t = Trim(line);
    if (t.rfind("**", 0) == 0) {
      Block b{};
      if (!BlockOf(t, b)) return Fail(err, file, line_no, "", "unknown block '" + t + "'");
      if (static_cast<int>(b) <= order && b != Block::kComments)
        return Fail(err, file, line_no, "", "block " + t + " out of order or repeated");
      order = std::max(order, static_cast<int>(b));
      block = b;
      if (b == Block::kEnd) break;
      continue;
    }
    if (t.empty() || t[0] == '!') continue;
    switch (block) {
      case Block::kNone: return Fail(err, file, line_no, "", "text before **HEADER");
      case Block::kEnd: break;
      case Block::kComments: out.comments.push_back(line); break;
      case Block::kHeader:
      case Block::kConstants:
      case Block::kChannels: {
        TydexItem item;
        if (!ParseItem(line, line_no, block == Block::kChannels, file, item, err)) return false;
        (block == Block::kHeader ? out.header : block == Block::kConstants ? out.constants : out.channels)
            .push_back(item);
        break;
      }
      case Block::kData: {
        const std::vector<std::string> toks = Tokens(t);
        if (toks.size() != out.channels.size())
          return Fail(err, file, line_no, toks.size() < out.channels.size() ? out.channels[toks.size()].name : "",
                      "truncated or overlong line: " + std::to_string(toks.size()) + " values for " +
                          std::to_string(out.channels.size()) + " channels");
        std::vector<double> row(toks.size());
        for (std::size_t i = 0; i < toks.size(); ++i)
          if (!tools::ParseCsvNumber(toks[i], row[i]) || !std::isfinite(row[i]))
            return Fail(err, file, line_no, out.channels[i].name, "'" + toks[i] + "' is not a finite number");
        out.rows.push_back(std::move(row));
        out.row_lines.push_back(line_no);
        break;
      }
    }
  }
  if (order < static_cast<int>(Block::kData)) return Fail(err, file, line_no, "", "no **MEASURDATA block");
  if (block != Block::kEnd) return Fail(err, file, line_no, "", "file ends without **END (truncated?)");
  if (out.rows.empty()) return Fail(err, file, line_no, "", "no measured data");
  return true;
}

std::string WriteTydex(const TydexFile& f) {
  std::string o = "**HEADER\n";
  auto item = [&](const TydexItem& it, const std::string& rest) {
    o += Pad(it.name, kNameEnd) + Pad(it.description, kDescEnd - kNameEnd) + Pad(it.unit, kUnitEnd - kDescEnd) + rest +
         "\n";
  };
  for (const TydexItem& h : f.header) item(h, h.value);
  o += "**COMMENTS\n";
  for (const std::string& c : f.comments) o += c + "\n";
  o += "**CONSTANTS\n";
  for (const TydexItem& c : f.constants) item(c, c.value);
  o += "**MEASURCHANNELS\n";
  for (const TydexItem& c : f.channels)
    item(c, tools::FormatExact(c.factor) + " " + tools::FormatExact(c.meas_offset) + " " +
                tools::FormatExact(c.phys_offset));
  o += "**MEASURDATA\n";
  for (const std::vector<double>& r : f.rows) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.10g", r[i]);
      o += (i ? " " : "") + std::string(buf);
    }
    o += "\n";
  }
  o += "**END\n";
  return o;
}

bool AppendTydexSamples(const TydexFile& f, const std::string& file, Dataset& data, DataError& err) {
  struct Bound {
    const ChannelMap* map;
    double factor;
  };
  std::vector<Bound> bound(f.channels.size(), Bound{nullptr, 1});
  std::uint16_t outputs = 0;
  for (std::size_t i = 0; i < f.channels.size(); ++i) {
    const TydexItem& c = f.channels[i];
    const ChannelMap* m = MapOf(c.name);
    if (!m) continue;  // other channels (WHROTSPD, temperatures, ...) are not used by the fit
    double factor = 1;
    if (!UnitFactor(c.unit, m->dim, factor))
      return Fail(err, file, c.line, c.name, "unknown " + std::string(DimensionName(m->dim)) + " unit '" + c.unit + "'");
    bound[i] = {m, factor};
    outputs = static_cast<std::uint16_t>(outputs | m->bit);
  }
  for (const char* req : kRequired) {
    const ChannelMap* m = MapOf(req);
    if (std::none_of(bound.begin(), bound.end(), [&](const Bound& b) { return b.map == m; }))
      return Fail(err, file, f.channels.empty() ? 0 : f.channels.back().line, req,
                  "missing channel (needed: FZW, LONGSLIP, SLIPANGL, LONGVEL)");
  }
  if (outputs == 0)
    return Fail(err, file, f.channels.empty() ? 0 : f.channels.back().line, "FX",
                "no force or moment channel (FX, FYW, MXW, MYW, MZW)");
  if (!ApplyConstants(f, file, data.prerequisites, err)) return false;
  double p_const_pa = 0;
  for (const TydexItem& c : f.constants)
    if (c.name == "INFLPRES" && !ConstantSi(c, Dimension::kPressure, file, p_const_pa, err)) return false;
  const int file_index = static_cast<int>(data.files.size());
  data.files.push_back(file);
  double t0 = 0;
  for (std::size_t r = 0; r < f.rows.size(); ++r) {
    Sample s;
    s.p_pa = p_const_pa;
    s.measured = outputs;
    s.file = file_index;
    s.line = f.row_lines[r];
    for (std::size_t i = 0; i < bound.size(); ++i) {
      if (!bound[i].map) continue;
      const TydexItem& c = f.channels[i];
      const double in_unit = c.factor * (f.rows[r][i] - c.meas_offset) + c.phys_offset;
      s.*(bound[i].map->field) = in_unit * bound[i].factor;
    }
    if (r == 0) t0 = s.t_s;
    s.t_s -= t0;
    std::string channel, why;
    if (!PlausibleSample(s, channel, why)) return Fail(err, file, s.line, channel, why);
    data.samples.push_back(s);
  }
  return true;
}

}  // namespace rtire::fit
