#include "rtire/law_load.h"
#include "rtire/tyre_source.h"

#include <iostream>

#include "rtire/builtin_tyres.h"
#include "rtire/text_file.h"

namespace rtire::tools {

std::string BuiltinList() {
  std::string s;
  for (std::size_t i = 0; i < kBuiltinTyreCount; ++i) {
    if (i != 0) s += ", ";
    s += std::string("builtin:") + kBuiltinTyres[i].name;
  }
  return s;
}

bool LoadTyre(const std::string& spec, ModelKind kind, LoadedTyre& out, std::string& error) {
  out.name = spec;
  const std::string prefix = "builtin:";
  if (spec.rfind(prefix, 0) == 0) {
    const BuiltinTyre* builtin = FindBuiltinTyre(std::string_view(spec).substr(prefix.size()));
    if (builtin != nullptr) {
      out.text = builtin->text;
    } else {
      error = spec + ": error: no such built-in tyre (have " + BuiltinList() + ")";
      return false;
    }
  } else if (!ReadTextFile(spec, out.text, error)) {
    return false;
  }
  out.doc = std::make_unique<tir::Document>();
  const tir::ParseError pe = out.doc->Parse(out.text);
  if (pe.status != Status::kOk) {
    error = spec + ":" + std::to_string(pe.line) + ":" + std::to_string(pe.column) + ": error: " +
            pe.message + (pe.key.empty() ? "" : " (" + std::string(pe.key) + ")");
    return false;
  }
  LoadError le;
  if (LoadModel(*out.doc, out.model, le, kind) != Status::kOk) {
    error = spec + ":" + std::to_string(le.line) + ": error: " +
            (le.key.empty() ? "" : std::string(le.key) + ": ") + le.message + " [" +
            ToString(le.status) + "]";
    return false;
  }
  return true;
}

bool LoadCommandTyre(const char* command, const std::string& spec, const std::string& model_name,
                     LoadedTyre& out) {
  ModelKind kind = ModelKind::kNone;
  if (!model_name.empty()) {
    kind = ModelFromName(model_name);
    if (kind == ModelKind::kNone) {
      std::cerr << command << ": unknown model '" << model_name << "'\n";
      return false;
    }
  }
  std::string err;
  if (!LoadTyre(spec, kind, out, err)) {
    std::cerr << err << "\n";
    return false;
  }
  std::cerr << FormatWarnings(out);
  return true;
}

std::string FormatWarnings(const LoadedTyre& t) {
  std::string s;
  for (std::size_t i = 0; i < t.doc->warning_count(); ++i) {
    const tir::Warning& w = t.doc->warning(i);
    s += t.name + ":" + std::to_string(w.line) + ": warning: " + std::string(w.key) + ": " +
         w.message + "\n";
  }
  if (t.doc->dropped_warning_count() > 0)
    s += t.name + ": warning: and " + std::to_string(t.doc->dropped_warning_count()) +
         " more warnings (the first " + std::to_string(t.doc->warning_count()) + " are shown)\n";
  return s;
}

}  // namespace rtire::tools
