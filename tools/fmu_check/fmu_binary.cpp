#include "fmu_binary.h"

#include <dlfcn.h>

namespace rtire::fmu_check {

bool LoadFmi2Binary(const std::string& path, Fmi2Api& api, std::vector<std::string>& missing,
                    std::string& error) {
  api = Fmi2Api{};
  api.handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (api.handle == nullptr) {
    const char* why = dlerror();
    error = path + ": " + (why != nullptr ? why : "dlopen failed");
    return false;
  }
  // dlsym gives a void*; POSIX guarantees it converts to a function pointer.
#define RTIRE_FMI2_LOOKUP(name)                                                     \
  ++api.function_count;                                                             \
  api.name = reinterpret_cast<fmi2##name##TYPE*>(dlsym(api.handle, "fmi2" #name)); \
  if (api.name == nullptr) missing.push_back("fmi2" #name);
  RTIRE_FMI2_FUNCTIONS(RTIRE_FMI2_LOOKUP)
#undef RTIRE_FMI2_LOOKUP
  return true;
}

void UnloadFmi2Binary(Fmi2Api& api) {
  if (api.handle != nullptr) dlclose(api.handle);
  api = Fmi2Api{};
}

}  // namespace rtire::fmu_check
