// fmu_check: the FMI 2.0 model-description rules (FMI 2.0.3 section 2.2.7, the table of
// causality x variability and the rules for initial and start).
#include "model_description.h"

#include <tinyxml2.h>

#include <algorithm>
#include <map>
#include <set>

namespace rtire::fmu_check {
namespace {

std::string Attr(const tinyxml2::XMLElement* e, const char* name, const char* fallback = "") {
  const char* v = e->Attribute(name);
  return v != nullptr ? v : fallback;
}

bool BoolAttr(const tinyxml2::XMLElement* e, const char* name) {
  return Attr(e, name, "false") == "true";
}

std::vector<int> Indices(const tinyxml2::XMLElement* parent) {
  std::vector<int> out;
  if (parent == nullptr) return out;
  for (const tinyxml2::XMLElement* u = parent->FirstChildElement("Unknown"); u != nullptr;
       u = u->NextSiblingElement("Unknown")) {
    out.push_back(u->IntAttribute("index", 0));
  }
  return out;
}

/// FMI 2.0 table: which initial values a (causality, variability) pair allows, the first
/// being the default; "" means initial must be absent. No entry: the pair is illegal.
const std::map<std::pair<std::string, std::string>, std::vector<std::string>>& LegalTable() {
  static const std::map<std::pair<std::string, std::string>, std::vector<std::string>> table = {
      {{"output", "constant"}, {"exact"}},
      {{"local", "constant"}, {"exact"}},
      {{"parameter", "fixed"}, {"exact"}},
      {{"parameter", "tunable"}, {"exact"}},
      {{"calculatedParameter", "fixed"}, {"calculated", "approx"}},
      {{"calculatedParameter", "tunable"}, {"calculated", "approx"}},
      {{"local", "fixed"}, {"calculated", "approx"}},
      {{"local", "tunable"}, {"calculated", "approx"}},
      {{"input", "discrete"}, {""}},
      {{"input", "continuous"}, {""}},
      {{"output", "discrete"}, {"calculated", "exact", "approx"}},
      {{"output", "continuous"}, {"calculated", "exact", "approx"}},
      {{"local", "discrete"}, {"calculated", "exact", "approx"}},
      {{"local", "continuous"}, {"calculated", "exact", "approx"}},
      {{"independent", "continuous"}, {""}},
  };
  return table;
}

}  // namespace

const Variable* ModelDescription::Find(const std::string& name) const {
  for (const Variable& v : variables) {
    if (v.name == name) return &v;
  }
  return nullptr;
}

bool ReadModelDescription(const std::string& path, ModelDescription& out, std::string& error) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) {
    error = path + ": not well-formed XML: " + (doc.ErrorStr() != nullptr ? doc.ErrorStr() : "");
    return false;
  }
  const tinyxml2::XMLElement* root = doc.FirstChildElement("fmiModelDescription");
  if (root == nullptr) {
    error = path + ": no <fmiModelDescription> root element";
    return false;
  }
  out = ModelDescription{};
  out.fmi_version = Attr(root, "fmiVersion");
  out.guid = Attr(root, "guid");
  out.has_model_exchange = root->FirstChildElement("ModelExchange") != nullptr;
  if (const tinyxml2::XMLElement* cs = root->FirstChildElement("CoSimulation")) {
    out.has_co_simulation = true;
    out.model_identifier = Attr(cs, "modelIdentifier");
    out.can_get_and_set_fmu_state = BoolAttr(cs, "canGetAndSetFMUstate");
    out.can_serialize_fmu_state = BoolAttr(cs, "canSerializeFMUstate");
  }
  if (const tinyxml2::XMLElement* ud = root->FirstChildElement("UnitDefinitions")) {
    for (const tinyxml2::XMLElement* u = ud->FirstChildElement("Unit"); u != nullptr;
         u = u->NextSiblingElement("Unit")) {
      out.units.push_back(Attr(u, "name"));
    }
  }
  int index = 0;
  if (const tinyxml2::XMLElement* mv = root->FirstChildElement("ModelVariables")) {
    for (const tinyxml2::XMLElement* sv = mv->FirstChildElement("ScalarVariable"); sv != nullptr;
         sv = sv->NextSiblingElement("ScalarVariable")) {
      Variable v;
      v.index = ++index;
      v.name = Attr(sv, "name");
      v.value_reference = sv->UnsignedAttribute("valueReference", 0xffffffffu);
      v.causality = Attr(sv, "causality", "local");
      v.variability = Attr(sv, "variability", "continuous");
      v.initial = Attr(sv, "initial");
      if (const tinyxml2::XMLElement* t = sv->FirstChildElement()) {
        v.type = t->Name();
        if (const char* start = t->Attribute("start")) v.start = start;
        v.unit = Attr(t, "unit");
      }
      out.variables.push_back(v);
    }
  }
  if (const tinyxml2::XMLElement* ms = root->FirstChildElement("ModelStructure")) {
    out.outputs = Indices(ms->FirstChildElement("Outputs"));
    out.initial_unknowns = Indices(ms->FirstChildElement("InitialUnknowns"));
  }
  return true;
}

std::vector<std::string> CheckModelDescription(const ModelDescription& md) {
  std::vector<std::string> bad;
  if (md.fmi_version != "2.0") bad.push_back("fmiVersion is '" + md.fmi_version + "', not 2.0");
  if (md.guid.empty()) bad.push_back("no guid");
  if (!md.has_co_simulation) bad.push_back("no <CoSimulation> element");
  if (md.variables.empty()) bad.push_back("no variables");

  std::set<std::pair<std::string, unsigned>> refs;
  std::set<std::string> names;
  const std::set<std::string> units(md.units.begin(), md.units.end());
  for (const Variable& v : md.variables) {
    const std::string who = "variable " + std::to_string(v.index) + " '" + v.name + "'";
    if (v.name.empty() || !names.insert(v.name).second)
      bad.push_back(who + ": name empty or repeated");
    if (v.value_reference == 0xffffffffu) bad.push_back(who + ": no valueReference");
    // FMI 2.0: value references are unique per base type (Enumeration counts as Integer).
    const std::string base = v.type == "Enumeration" ? "Integer" : v.type;
    if (!refs.insert({base, v.value_reference}).second) {
      bad.push_back(who + ": valueReference " + std::to_string(v.value_reference) +
                    " repeated for type " + base);
    }
    if (v.type != "Real" && v.type != "Integer" && v.type != "Boolean" && v.type != "String" &&
        v.type != "Enumeration") {
      bad.push_back(who + ": unknown type element <" + v.type + ">");
    }
    if (v.variability == "continuous" && v.type != "Real") {
      bad.push_back(who + ": only Real variables can be continuous");
    }
    const auto legal = LegalTable().find({v.causality, v.variability});
    if (legal == LegalTable().end()) {
      bad.push_back(who + ": causality " + v.causality + " with variability " + v.variability +
                    " is not a legal combination");
      continue;
    }
    const std::vector<std::string>& allowed = legal->second;
    if (std::find(allowed.begin(), allowed.end(), v.initial) == allowed.end() &&
        !v.initial.empty()) {
      bad.push_back(who + ": initial=\"" + v.initial + "\" not allowed for " + v.causality + "/" +
                    v.variability);
    }
    if (allowed.front().empty() && !v.initial.empty()) {
      bad.push_back(who + ": initial must be absent for " + v.causality + "/" + v.variability);
    }
    const std::string initial = v.initial.empty() ? allowed.front() : v.initial;
    const bool needs_start = initial == "exact" || initial == "approx" || v.causality == "input" ||
                             (v.causality == "parameter");
    const bool forbids_start = initial == "calculated" || v.causality == "independent";
    if (needs_start && !v.start) bad.push_back(who + ": a start value is required");
    if (forbids_start && v.start) bad.push_back(who + ": a start value is not allowed");
    if (!v.unit.empty() && units.count(v.unit) == 0) {
      bad.push_back(who + ": unit '" + v.unit + "' is not in <UnitDefinitions>");
    }
  }

  // ModelStructure: Outputs lists exactly the outputs, in order; InitialUnknowns the outputs
  // whose initial is approx or calculated (co-simulation, no states), in order.
  std::vector<int> want_outputs;
  std::vector<int> want_unknowns;
  for (const Variable& v : md.variables) {
    if (v.causality != "output") continue;
    want_outputs.push_back(v.index);
    if (v.initial.empty() || v.initial == "calculated" || v.initial == "approx") {
      want_unknowns.push_back(v.index);
    }
  }
  if (md.outputs != want_outputs) {
    bad.push_back("ModelStructure/Outputs does not list exactly the " +
                  std::to_string(want_outputs.size()) + " outputs in order");
  }
  if (md.initial_unknowns != want_unknowns) {
    bad.push_back("ModelStructure/InitialUnknowns does not list exactly the " +
                  std::to_string(want_unknowns.size()) + " calculated outputs in order");
  }
  return bad;
}

}  // namespace rtire::fmu_check
