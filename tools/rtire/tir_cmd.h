// `rtire tir check FILE`: parse, load and validate a property file; list warnings.
#pragma once

namespace rtire::tools {
int RunTir(int argc, char** argv);
}
