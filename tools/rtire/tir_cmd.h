// `rtire tir check FILE`: parse, load and validate a property file; list warnings.
// `rtire tir export-model FILE -o OUT`: its model blob (export_model_cmd.h).
#pragma once

namespace rtire::tools {
int RunTir(int argc, char** argv);
}
