#include "tyres.h"

#include <dirent.h>

#include <algorithm>

#include "csv.h"
#include "rtire/law_load.h"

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

std::vector<std::string> TirFiles(const std::string& dir) {
  std::vector<std::string> out;
  if (DIR* d = opendir(dir.c_str())) {
    while (const dirent* e = readdir(d)) {
      const std::string n = e->d_name;
      if (n.size() > 4 && n.compare(n.size() - 4, 4, ".tir") == 0) out.push_back(dir + "/" + n);
    }
    closedir(d);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace rtire::test
