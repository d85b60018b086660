#pragma once

// Shared helpers of the window tests: the paper's project solved by core directly (the
// independent expectation), and waiting for the window's signals.

#include "app/MainWindow.hpp"
#include "core/io/Project.hpp"
#include "core/io/ProjectOptions.hpp"
#include "core/io/ProjectProblem.hpp"
#include "core/model/UrdfLoader.hpp"
#include "core/ocp/OcpSolver.hpp"
#include "core/ocp/OptimalControlProblem.hpp"

#include <QSignalSpy>
#include <QTest>

#include <memory>
#include <string>

namespace payload::test {

inline std::string sourcePath(const std::string& relative) {
  return std::string(PAYLOAD_SOURCE_DIR) + "/" + relative;
}

// The paper's case as payload-cli loads it: project file → URDF → problem.
inline OptimalControlProblem paperProblem(const std::vector<std::string>& overrides = {}) {
  return loadProblemFile(sourcePath("models/twolink/twolink.json"), overrides).problem;
}

inline OcpSolveOptions paperOptions() {
  return solveOptionsFrom(loadProjectFile(sourcePath("models/twolink/twolink.json")).solver);
}

// Waits (event loop running) until the window shows a converged solution; null on timeout.
inline widgets::ResultPtr waitForSolution(app::MainWindow& window, int timeoutMs = 20000) {
  QSignalSpy spy(&window, &app::MainWindow::solutionShown);
  if (!spy.wait(timeoutMs)) return nullptr;
  return spy.takeLast().at(0).value<widgets::ResultPtr>();
}

}  // namespace payload::test
