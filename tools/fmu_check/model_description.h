// fmu_check: reading and checking an FMI 2.0 modelDescription.xml (tinyxml2).
#ifndef RTIRE_TOOLS_FMU_CHECK_MODEL_DESCRIPTION_H
#define RTIRE_TOOLS_FMU_CHECK_MODEL_DESCRIPTION_H

#include <optional>
#include <string>
#include <vector>

namespace rtire::fmu_check {

/// One <ScalarVariable>, with the FMI 2.0 defaults filled in where an attribute is absent.
struct Variable {
  std::string name;
  unsigned value_reference = 0;
  std::string type;         ///< Real, Integer, Boolean, String, Enumeration
  std::string causality;    ///< default "local"
  std::string variability;  ///< default "continuous"
  std::string initial;      ///< "" when absent
  std::optional<std::string> start;
  std::string unit;         ///< Real's unit attribute, "" if none
  int index = 0;            ///< 1-based position in ModelVariables
};

struct ModelDescription {
  std::string fmi_version;
  std::string guid;
  std::string model_identifier;  ///< of <CoSimulation>
  bool has_co_simulation = false;
  bool has_model_exchange = false;
  bool can_get_and_set_fmu_state = false;
  bool can_serialize_fmu_state = false;
  std::vector<std::string> units;        ///< <UnitDefinitions> names
  std::vector<Variable> variables;
  std::vector<int> outputs;              ///< <ModelStructure><Outputs> indices
  std::vector<int> initial_unknowns;     ///< <ModelStructure><InitialUnknowns> indices

  /// The variable called `name`, or nullptr.
  const Variable* Find(const std::string& name) const;
};

/// Parses the file. False (and `error`) if it is not well-formed XML or not an
/// fmiModelDescription.
bool ReadModelDescription(const std::string& path, ModelDescription& out, std::string& error);

/// The FMI 2.0 rules the description breaks (empty: none): unique value references and names,
/// legal causality / variability / initial combinations, start values where required and only
/// there, units defined, every output listed in ModelStructure/Outputs and nothing else there.
std::vector<std::string> CheckModelDescription(const ModelDescription& md);

}  // namespace rtire::fmu_check

#endif  // RTIRE_TOOLS_FMU_CHECK_MODEL_DESCRIPTION_H
