// The names of the costate formulations and solver methods (core/ocp/Formulation.hpp): the
// spellings users type in project files and flags, stated here independently of the table,
// each printed and parsed back, and anything else refused.
#include "core/io/Project.hpp"
#include "core/ocp/Formulation.hpp"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

namespace {

using payload::CostateFormulation;
using payload::SolverMethod;

// The documented names (docs/project-format.md: solver.costates, solver.method).
const std::vector<std::pair<CostateFormulation, std::string>> kFormulations = {
    {CostateFormulation::Paper, "paper"}, {CostateFormulation::Exact, "exact"}};
const std::vector<std::pair<SolverMethod, std::string>> kMethods = {
    {SolverMethod::Collocation, "collocation"}, {SolverMethod::Shooting, "shooting"}};

TEST(Formulation, EveryCostateFormulationRoundTripsThroughItsName) {
  ASSERT_EQ(payload::kCostateFormulationNames.size(), kFormulations.size())
      << "an enumerator was added: list it and its name in this test and the docs";
  for (const auto& [value, name] : kFormulations) {
    EXPECT_EQ(payload::toString(value), name);
    ASSERT_TRUE(payload::parseCostateFormulation(name).has_value()) << name;
    EXPECT_EQ(*payload::parseCostateFormulation(name), value) << name;
  }
}

TEST(Formulation, EverySolverMethodRoundTripsThroughItsName) {
  ASSERT_EQ(payload::kSolverMethodNames.size(), kMethods.size())
      << "an enumerator was added: list it and its name in this test and the docs";
  for (const auto& [value, name] : kMethods) {
    EXPECT_EQ(payload::toString(value), name);
    ASSERT_TRUE(payload::parseSolverMethod(name).has_value()) << name;
    EXPECT_EQ(*payload::parseSolverMethod(name), value) << name;
  }
}

TEST(Formulation, UnknownNamesAreRefused) {
  for (const char* name : {"", "Paper", "EXACT", " exact", "paper ", "approximate", "collocation"})
    EXPECT_FALSE(payload::parseCostateFormulation(name).has_value()) << '"' << name << '"';
  for (const char* name : {"", "Shooting", "multiple shooting", "collocation\n", "paper"})
    EXPECT_FALSE(payload::parseSolverMethod(name).has_value()) << '"' << name << '"';
}

// The project file reads and writes the same names, and its message lists every name.
TEST(Formulation, ProjectFilesUseTheSameNames) {
  const std::string minimal = R"({"schema": 1, "model": {"urdf": "arm.urdf"},
                                  "task": {"q0": [60, -120], "qf": [120, -60]}})";
  for (const auto& [formulation, fname] : kFormulations) {
    for (const auto& [method, mname] : kMethods) {
      const payload::Project p = payload::loadProjectString(
          minimal, "", {"solver.costates=\"" + fname + "\"", "solver.method=\"" + mname + "\""}, "p.json");
      EXPECT_EQ(p.solver.costates, formulation);
      EXPECT_EQ(p.solver.solve.method, method);
      const payload::Project again = payload::loadProjectString(payload::projectToJson(p), "", {}, "again.json");
      EXPECT_EQ(again.solver.costates, formulation) << fname;
      EXPECT_EQ(again.solver.solve.method, method) << mname;
    }
  }
  try {
    (void)payload::loadProjectString(minimal, "", {"solver.costates=\"approximate\""}, "p.json");
    ADD_FAILURE() << "an unknown formulation was accepted";
  } catch (const payload::ProjectError& e) {
    EXPECT_NE(std::string(e.what()).find(R"(solver.costates: must be "paper" or "exact", got "approximate")"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
