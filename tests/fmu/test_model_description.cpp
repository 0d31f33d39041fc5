// fmu_check's FMI 2.0 model-description rules (tools/fmu_check/model_description.cpp) catch each
// broken rule: a small valid description passes, and each single break of it is reported.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "model_description.h"

namespace {

using rtire::fmu_check::CheckModelDescription;
using rtire::fmu_check::ModelDescription;
using rtire::fmu_check::ReadModelDescription;

// A parameter, an input and an output: legal as written.
const char* const kValid = R"(<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="m" guid="{1}">
  <CoSimulation modelIdentifier="m" canGetAndSetFMUstate="true" canSerializeFMUstate="true"/>
  <UnitDefinitions><Unit name="m"><BaseUnit m="1"/></Unit></UnitDefinitions>
  <ModelVariables>
    <ScalarVariable name="p" valueReference="0" causality="parameter" variability="fixed" initial="exact"><Real start="1"/></ScalarVariable>
    <ScalarVariable name="u" valueReference="1" causality="input" variability="continuous"><Real unit="m" start="0"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="3"/></Outputs>
    <InitialUnknowns><Unknown index="3"/></InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
)";

std::vector<std::string> Problems(const std::string& xml) {
  // One file per process and call: ctest runs these cases in parallel processes.
  static int calls = 0;
  const std::string path = ::testing::TempDir() + "/fmu_md_test_" + std::to_string(::getpid()) + "_" +
                           std::to_string(++calls) + ".xml";
  std::ofstream(path) << xml;
  ModelDescription md;
  std::string error;
  const bool read = ReadModelDescription(path, md, error);
  std::remove(path.c_str());
  if (!read) return {"unreadable: " + error};
  return CheckModelDescription(md);
}

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

bool Mentions(const std::vector<std::string>& problems, const std::string& text) {
  for (const std::string& p : problems) {
    if (p.find(text) != std::string::npos) return true;
  }
  return false;
}

TEST(FmuModelDescription, TheValidDescriptionPasses) {
  EXPECT_TRUE(Problems(kValid).empty());
}

struct Break {
  const char* what;
  const char* from;
  const char* to;
  const char* expect;  ///< a substring of the problem reported
};

class FmuModelDescriptionBreak : public ::testing::TestWithParam<Break> {};

TEST_P(FmuModelDescriptionBreak, IsReported) {
  const Break& b = GetParam();
  const std::vector<std::string> problems = Problems(Replace(kValid, b.from, b.to));
  EXPECT_TRUE(Mentions(problems, b.expect)) << b.what << ": got " << problems.size()
                                             << " problems, none mentions '" << b.expect << "'";
}

INSTANTIATE_TEST_SUITE_P(
    EachRule, FmuModelDescriptionBreak,
    ::testing::Values(
        Break{"repeated value reference", "valueReference=\"1\"", "valueReference=\"0\"",
              "repeated for type Real"},
        Break{"input without start", "<Real unit=\"m\" start=\"0\"/>", "<Real unit=\"m\"/>",
              "start value is required"},
        Break{"calculated output with start", "<Real unit=\"m\"/>", "<Real unit=\"m\" start=\"1\"/>",
              "start value is not allowed"},
        Break{"input with initial", "causality=\"input\" variability=\"continuous\"",
              "causality=\"input\" variability=\"continuous\" initial=\"exact\"",
              "initial must be absent"},
        Break{"parameter continuous", "variability=\"fixed\"", "variability=\"continuous\"",
              "not a legal combination"},
        Break{"parameter calculated", "initial=\"exact\"", "initial=\"calculated\"",
              "not allowed for parameter/fixed"},
        Break{"output not in Outputs", "<Outputs><Unknown index=\"3\"/></Outputs>",
              "<Outputs></Outputs>", "ModelStructure/Outputs"},
        Break{"input listed as output", "<Outputs><Unknown index=\"3\"/></Outputs>",
              "<Outputs><Unknown index=\"2\"/><Unknown index=\"3\"/></Outputs>",
              "ModelStructure/Outputs"},
        Break{"unknown unit", "<Real unit=\"m\"/>", "<Real unit=\"furlong\"/>",
              "not in <UnitDefinitions>"},
        Break{"Integer continuous", "<Real unit=\"m\"/>", "<Integer/>",
              "only Real variables can be continuous"},
        Break{"wrong FMI version", "fmiVersion=\"2.0\"", "fmiVersion=\"3.0\"", "fmiVersion"}));

}  // namespace
