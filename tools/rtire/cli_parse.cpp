#include "rtire/cli_parse.h"

#include <iostream>
#include <vector>

namespace rtire::tools {

int ParseCommandLine(CLI::App& app, const std::string& command, int argc, char** argv) {
  std::vector<const char*> args = {command.c_str()};
  for (int i = 0; i < argc; ++i) args.push_back(argv[i]);
  try {
    app.parse(static_cast<int>(args.size()), args.data());
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::ParseError& e) {
    std::cerr << command << ": " << e.what() << " (see " << command << " --help)\n";
    return 2;
  }
  return -1;
}

}  // namespace rtire::tools
