#pragma once

// The payload map's background work: core's mapCells (inverse kinematics of every cell) and
// runPayloadMap (one cold maximum-payload search per reachable cell, optionally the direct
// limit after it) in a QThread of its own, cancellable through core's cancel flag. The cells
// reach the UI thread by queued calls as immutable shared pointers, each as it ends; the UI
// thread never solves.

#include "core/io/Project.hpp"
#include "core/ocp/PayloadMap.hpp"

#include <QObject>
#include <QString>

#include <atomic>
#include <memory>
#include <string>
#include <vector>

class QThread;

namespace payload::widgets {

struct MapSpec {
  Project project;  // the window's project, edits applied: its task, weights and formulation
  std::shared_ptr<const RobotModel> model;
  MapGrid grid;
  MapVary vary = MapVary::Goal;
  MapBranch branch = MapBranch::Nearest;
  bool limit = false;  // also mp_limit per cell (core/direct, as `payload-cli map --limit`)
  int threads = 0;     // searches at once; 0: all cores
};

// What a run was started with, shared by all its cells (immutable).
struct MapRunInfo {
  MapSpec spec;
  OptimalControlProblem problem;  // of spec.project
};
using MapRunInfoPtr = std::shared_ptr<const MapRunInfo>;
using MapCellsPtr = std::shared_ptr<const std::vector<MapCell>>;

// One finished cell (unreachable ones included).
struct MapCellResult {
  MapCell cell;
  MapCellOutcome outcome;
  bool hasLimit = false;    // a direct limit was computed for the cell
  double mpLimit = 0.0;     // kg
  std::string limitStatus;  // core/direct's status
  // The CSV line of the cell (mapCsvFields, the limit's two columns with a limit run).
  std::vector<std::string> csvFields;
};
using MapCellResultPtr = std::shared_ptr<const MapCellResult>;

class PayloadMapRunner : public QObject {
  Q_OBJECT
 public:
  explicit PayloadMapRunner(QObject* parent = nullptr);
  ~PayloadMapRunner() override;  // cancels and joins a running map

  // Checks the project and grid here (fast; *error says what is wrong) and starts the map in
  // the background. False if one is running.
  bool start(const MapSpec& spec, QString* error);
  void cancel();
  bool running() const { return thread_ != nullptr; }
  MapRunInfoPtr info() const { return info_; }
  QString lastError() const { return lastError_; }  // why the last map failed; empty otherwise

 signals:
  // The cells' positions and configurations (inverse kinematics), before any search.
  void cellsReady(payload::widgets::MapCellsPtr cells);
  void cellFinished(payload::widgets::MapCellResultPtr cell);
  // cancelled is also true when the map failed; lastError() then says why.
  void finished(bool cancelled, int done, double seconds);

 private:
  QThread* thread_ = nullptr;
  std::shared_ptr<std::atomic<bool>> cancel_;
  MapRunInfoPtr info_;
  QString lastError_;
};

}  // namespace payload::widgets

Q_DECLARE_METATYPE(payload::widgets::MapCellsPtr)
Q_DECLARE_METATYPE(payload::widgets::MapCellResultPtr)
