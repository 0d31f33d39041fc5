// Test-side loading of property files into models (may allocate).
#pragma once

#include <memory>
#include <string>

#include "rtire/models.h"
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

}  // namespace rtire::test
