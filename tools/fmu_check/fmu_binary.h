// fmu_check: an FMU's shared object, opened with dlopen, every FMI 2.0 function looked up.
#ifndef RTIRE_TOOLS_FMU_CHECK_FMU_BINARY_H
#define RTIRE_TOOLS_FMU_CHECK_FMU_BINARY_H

#include <string>
#include <vector>

#include "fmi2FunctionTypes.h"

namespace rtire::fmu_check {

// Every function of the FMI 2.0 C API: common, model exchange, co-simulation.
#define RTIRE_FMI2_FUNCTIONS(X)                                                               \
  X(GetTypesPlatform) X(GetVersion) X(SetDebugLogging) X(Instantiate) X(FreeInstance)          \
  X(SetupExperiment) X(EnterInitializationMode) X(ExitInitializationMode) X(Terminate)         \
  X(Reset) X(GetReal) X(GetInteger) X(GetBoolean) X(GetString) X(SetReal) X(SetInteger)        \
  X(SetBoolean) X(SetString) X(GetFMUstate) X(SetFMUstate) X(FreeFMUstate)                     \
  X(SerializedFMUstateSize) X(SerializeFMUstate) X(DeSerializeFMUstate)                        \
  X(GetDirectionalDerivative) X(EnterEventMode) X(NewDiscreteStates)                           \
  X(EnterContinuousTimeMode) X(CompletedIntegratorStep) X(SetTime) X(SetContinuousStates)      \
  X(GetDerivatives) X(GetEventIndicators) X(GetContinuousStates)                               \
  X(GetNominalsOfContinuousStates) X(SetRealInputDerivatives) X(GetRealOutputDerivatives)      \
  X(DoStep) X(CancelStep) X(GetStatus) X(GetRealStatus) X(GetIntegerStatus)                    \
  X(GetBooleanStatus) X(GetStringStatus)

/// The loaded binary: one typed pointer per function (nullptr if the symbol is missing).
struct Fmi2Api {
#define RTIRE_FMI2_MEMBER(name) fmi2##name##TYPE* name = nullptr;
  RTIRE_FMI2_FUNCTIONS(RTIRE_FMI2_MEMBER)
#undef RTIRE_FMI2_MEMBER
  void* handle = nullptr;
  std::size_t function_count = 0;  ///< how many functions the API has
};

/// dlopens `path` (RTLD_NOW | RTLD_LOCAL) and looks every function up. False with `error` if
/// the file does not load; `missing` lists the functions that did not resolve.
bool LoadFmi2Binary(const std::string& path, Fmi2Api& api, std::vector<std::string>& missing,
                    std::string& error);
void UnloadFmi2Binary(Fmi2Api& api);

}  // namespace rtire::fmu_check

#endif  // RTIRE_TOOLS_FMU_CHECK_FMU_BINARY_H
