#include "tyres.h"

#include "csv.h"

namespace rtire::test {

std::unique_ptr<LoadedTyre> LoadTyreText(std::string text, ModelKind kind) {
  auto t = std::make_unique<LoadedTyre>();
  t->text = std::move(text);
  t->doc = std::make_unique<tir::Document>();
  t->parse = t->doc->Parse(t->text);
  if (t->parse.status != Status::kOk) {
    t->status = t->parse.status;
    return t;
  }
  t->status = LoadModel(*t->doc, t->model, t->load, kind);
  return t;
}

std::unique_ptr<LoadedTyre> LoadTyreFile(const std::string& path, ModelKind kind) {
  std::string text = ReadText(path);
  if (text.empty()) {
    auto t = std::make_unique<LoadedTyre>();
    t->status = Status::kInvalidArgument;
    return t;
  }
  return LoadTyreText(std::move(text), kind);
}

}  // namespace rtire::test
