// rtire tir check FILE: parse, load, validate; print warnings and the loaded model.
#include "rtire/tir_cmd.h"

#include <cstring>
#include <iostream>
#include <string>

#include "rtire/models.h"
#include "rtire/tyre_source.h"

namespace rtire::tools {

int RunTir(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[0], "check") != 0) {
    std::cerr << "usage: rtire tir check FILE|builtin:NAME [--model NAME]\n"
                 "Parses and validates a property file; prints warnings (unknown keys and\n"
                 "blocks, suspicious values) and exits non-zero on any error.\n";
    return argc >= 1 && std::strcmp(argv[0], "--help") == 0 ? 0 : 2;
  }
  ModelKind kind = ModelKind::kNone;
  if (argc >= 4 && std::strcmp(argv[2], "--model") == 0) kind = ModelFromName(argv[3]);
  LoadedTyre t;
  std::string err;
  if (!LoadTyre(argv[1], kind, t, err)) {
    std::cerr << err << "\n";
    return 2;
  }
  std::cout << FormatWarnings(t);
  std::cout << argv[1] << ": ok: model " << ModelName(t.model.kind) << ", "
            << t.doc->entry_count() << " entries, " << t.doc->warning_count() << " warnings\n";
  return 0;
}

}  // namespace rtire::tools
