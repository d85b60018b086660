// Every project file shipped in models/*/ (found when the test runs, so a new model is
// checked without listing it) loads through the loader payload-cli uses and describes a
// problem the solver can take: a chain of at least one joint with finite, non-negative body
// masses and a positive total, a motor (τs > 0, ωm > 0) for every joint, endpoints of the
// chain's length, and every number finite.
#include "core/io/ProjectProblem.hpp"
#include "core/ocp/OcpSolver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

std::vector<fs::path> shippedProjects() {
  std::vector<fs::path> out;
  for (const auto& arm : fs::directory_iterator(fs::path(PAYLOAD_SOURCE_DIR) / "models")) {
    if (!arm.is_directory()) continue;
    for (const auto& file : fs::directory_iterator(arm.path()))
      if (file.is_regular_file() && file.path().extension() == ".json") out.push_back(file.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(ShippedModels, EveryProjectLoadsAndBuildsAProblem) {
  const std::vector<fs::path> projects = shippedProjects();
  // models/ holds the paper's two-link arm at least; an empty list means the glob is broken.
  ASSERT_FALSE(projects.empty()) << "no models/*/*.json under " << PAYLOAD_SOURCE_DIR;
  for (const fs::path& path : projects) {
    SCOPED_TRACE(path.string());
    payload::LoadedProblem loaded;
    try {
      loaded = payload::loadProblemFile(path.string());
    } catch (const std::exception& e) {
      ADD_FAILURE() << "does not load: " << e.what();
      continue;
    }
    const payload::OptimalControlProblem& p = loaded.problem;
    ASSERT_TRUE(p.model);
    const int n = p.model->dof();
    EXPECT_GE(n, 1);
    EXPECT_EQ(p.dof(), n);  // q0 has the chain's length
    EXPECT_EQ(p.qf.size(), n);
    ASSERT_EQ(static_cast<int>(p.model->bodies.size()), n);
    double total = 0.0;  // kg
    for (const payload::BodyInertia& body : p.model->bodies) {
      EXPECT_TRUE(std::isfinite(body.mass));
      EXPECT_GE(body.mass, 0.0);
      total += body.mass;
    }
    EXPECT_GT(total, 0.0);
    ASSERT_EQ(p.stallTorque.size(), n);
    ASSERT_EQ(p.noLoadSpeed.size(), n);
    for (int i = 0; i < n; ++i) {
      const std::string& joint = p.model->joints[static_cast<size_t>(i)].name;
      EXPECT_TRUE(std::isfinite(p.stallTorque(i)) && p.stallTorque(i) > 0.0) << joint << ": τs " << p.stallTorque(i);
      EXPECT_TRUE(std::isfinite(p.noLoadSpeed(i)) && p.noLoadSpeed(i) > 0.0) << joint << ": ωm " << p.noLoadSpeed(i);
    }
    // The solver's own check of every number (masses, inertias, placements, weights, ...).
    EXPECT_EQ(payload::nonFiniteValue(p), "");
  }
}

}  // namespace
