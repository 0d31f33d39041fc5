// rtire tir export-model: a property file's model blob, as bytes or as a C/C++ array.
#include "rtire/export_model_cmd.h"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <vector>

#include "rtire/blob_c_source.h"
#include "rtire/cli_parse.h"
#include "rtire/law_load.h"
#include "rtire/model_blob.h"
#include "rtire/tyre_source.h"

namespace rtire::tools {
namespace {

constexpr const char* kHelp =
    "usage: rtire tir export-model FILE|builtin:NAME -o OUT [--format bin|c] [--name SYMBOL]\n"
    "                              [--model NAME]\n"
    "Parses and loads the property file and writes its model blob (rtire/model_blob.h): the\n"
    "loaded Model as checked, versioned bytes that a target reads with rtire::LoadModelBlob,\n"
    "without the property file parser. The blob is only valid for a build with the same Real\n"
    "(this tool's: see the header's real_size) and the same Model layout; loading checks both.\n"
    "  -o, --output OUT  the file to write\n"
    "  --format bin      raw bytes (default)\n"
    "  --format c        a C/C++ source: an 8-byte aligned const unsigned char SYMBOL[] and\n"
    "                    const size_t SYMBOL_size, with C linkage\n"
    "  --name SYMBOL     the array's name (default rtire_model_<file stem>)\n"
    "  --model NAME      the law, if the file does not say (harty, mf, linear, ...)\n";

/// The input as the generated source names it: builtin:NAME as is, a path by its file name (so
/// that the output does not depend on where the file lies).
std::string SourceName(const std::string& input) {
  if (input.rfind("builtin:", 0) == 0) return input;
  const std::size_t slash = input.find_last_of('/');
  return slash == std::string::npos ? input : input.substr(slash + 1);
}

bool WriteFile(const std::string& path, const void* data, std::size_t size) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
  f.close();
  return static_cast<bool>(f);
}

}  // namespace

bool IsCIdentifier(const std::string& s) {
  if (s.empty() || (s[0] >= '0' && s[0] <= '9')) return false;
  for (const char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
    if (!ok) return false;
  }
  return true;
}

std::string DefaultBlobSymbol(const std::string& input) {
  std::string stem = SourceName(input);
  if (stem.rfind("builtin:", 0) == 0) stem = stem.substr(8);
  const std::size_t dot = stem.find_last_of('.');
  if (dot != std::string::npos && dot > 0) stem = stem.substr(0, dot);
  for (char& c : stem) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
    if (!ok) c = '_';
  }
  return "rtire_model_" + stem;
}

int RunExportModel(int argc, char** argv) {
  std::string input, output, format = "bin", symbol, model_name;
  CLI::App app{kHelp, "rtire tir export-model"};
  app.add_option("FILE", input, "property file or builtin:NAME")->required();
  app.add_option("-o,--output", output, "the file to write")->required();
  app.add_option("--format", format, "bin or c")->capture_default_str()->check(CLI::IsMember({"bin", "c"}));
  app.add_option("--name", symbol, "the C array's name");
  app.add_option("--model", model_name, "the law, if the file does not say");
  if (const int status = ParseCommandLine(app, "rtire tir export-model", argc, argv); status >= 0) return status;
  if (symbol.empty()) symbol = DefaultBlobSymbol(input);
  if (!IsCIdentifier(symbol)) {
    std::cerr << "rtire tir export-model: --name " << symbol << ": not a C identifier\n";
    return 2;
  }
  LoadedTyre t;
  if (!LoadCommandTyre("rtire tir export-model", input, model_name, t)) return 2;
  std::vector<unsigned char> blob(ModelBlobSize(t.model.kind));
  std::size_t written = 0;
  const BlobStatus s = WriteModelBlob(t.model, blob.data(), blob.size(), written);
  if (s != BlobStatus::kOk) {
    std::cerr << "rtire tir export-model: " << input << ": cannot write the blob: " << ToString(s) << "\n";
    return 2;
  }
  bool ok = false;
  if (format == "c") {
    const std::string text = FormatBlobAsC(blob.data(), written, symbol, SourceName(input));
    ok = WriteFile(output, text.data(), text.size());
  } else {
    ok = WriteFile(output, blob.data(), written);
  }
  if (!ok) {
    std::cerr << "rtire tir export-model: cannot write " << output << "\n";
    return 2;
  }
  std::cout << output << ": " << ModelName(t.model.kind) << " model blob, " << written
            << " bytes (sizeof(Real) " << sizeof(Real) << ")\n";
  return 0;
}

}  // namespace rtire::tools
