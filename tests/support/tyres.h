// Test-side loading of property files into models (may allocate).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "rtire/model.h"
#include "rtire/tir.h"

namespace rtire::test {

struct LoadedTyre {
  std::string text;                     ///< file contents (the Document views into it)
  std::unique_ptr<tir::Document> doc;   ///< large: kept on the heap in tests
  tir::ParseError parse{};
  LoadError load{};
  Status status = Status::kOk;
  Model model{};
};

/// Parses and loads `path`; status != kOk on any failure (see parse/load for details).
std::unique_ptr<LoadedTyre> LoadTyreFile(const std::string& path, ModelKind kind = ModelKind::kNone);
/// Same from text.
std::unique_ptr<LoadedTyre> LoadTyreText(std::string text, ModelKind kind = ModelKind::kNone);

/// The paths of the .tir files in `dir`, sorted (empty if it cannot be read).
std::vector<std::string> TirFiles(const std::string& dir);

/// The project's own property files, data/tyres/*.tir (every law; no shared data needed).
inline std::vector<std::string> ShippedTyreFiles() {
  return TirFiles(std::string(RTIRE_SOURCE_DIR) + "/data/tyres");
}

}  // namespace rtire::test
