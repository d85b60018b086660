#pragma once

// The payload map (a dock of the main window): the grid (an x–z range of the arm's plane for
// planar arms; for spatial ones the plane section by origin, two axes and extents, as
// `payload-cli map` takes them), cells per side, whether the goal or the start moves, the
// inverse-kinematics branch and optionally the direct limit; Run computes it in the background
// (PayloadMapRunner) with progress and Cancel, the plot fills cell by cell; a click on a cell
// emits cellChosen with that cell's configuration; Export CSV writes the map as
// `payload-cli map --csv` does.

#include "widgets/PayloadMapRunner.hpp"

#include <QWidget>

#include <functional>
#include <memory>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace payload::widgets {

class PayloadMapPlot;

// q (rad, m) in the project file's units: deg for revolute joints, m for prismatic ones.
std::vector<double> projectUnits(const RobotModel& model, const Eigen::VectorXd& q);

class PayloadMapPanel : public QWidget {
  Q_OBJECT
 public:
  // Supplies the window's current project and arm when Run is pressed (false + why: refused).
  using ProjectSource = std::function<bool(Project&, std::shared_ptr<const RobotModel>&, QString*)>;

  explicit PayloadMapPanel(QWidget* parent = nullptr);
  void setProjectSource(ProjectSource source) { source_ = std::move(source); }

  // Another project is open: a running map is cancelled, the map cleared, the grid controls
  // set for this arm (planar: the square around the shoulder holding the whole reach; spatial:
  // ±0.3 m in x and z about the start's payload point).
  void setArm(std::shared_ptr<const RobotModel> model, const Project& project);
  // The window's settings changed: a running map of another task (anything but the moving
  // endpoint and the payload mp differs) is cancelled.
  void taskChanged(const Project& project);

  // What the controls hold (tests set them through these too). Ranges in m.
  void setPlanarRange(double x0, double x1, double z0, double z1);
  void setSection(const Eigen::Vector3d& origin, const Eigen::Vector3d& u, const Eigen::Vector3d& v, double a0,
                  double a1, double b0, double b1);
  void setCells(int nx, int nz);
  void setVary(MapVary vary);
  void setBranch(MapBranch branch);
  void setLimitEnabled(bool on);
  void setThreads(int threads);  // 0: all cores
  void setContourLevel(double mp);  // kg

  bool run();  // false (and a message in statusText) if refused
  void cancel();
  bool running() const { return runner_->running(); }
  void chooseCell(int index);  // as a click on that cell
  // The map so far as `payload-cli map --csv` writes it, atomically; false + *error if not.
  bool exportCsv(const QString& path, QString* error = nullptr);

  PayloadMapPlot* plot() const { return plot_; }
  QPushButton* runButton() const { return run_; }
  QPushButton* cancelButton() const { return cancel_; }
  QProgressBar* progressBar() const { return progress_; }
  QString statusText() const;
  bool planar() const { return planar_; }
  MapRunInfoPtr runInfo() const { return info_; }
  MapCellsPtr cells() const { return cells_; }
  // Cells finished so far, by cell index (null where not yet).
  const std::vector<MapCellResultPtr>& results() const { return results_; }

 signals:
  // A cell was clicked that has a configuration: the map's run and the cell (mp_max: kg, NaN
  // when its search has not ended with one).
  void cellChosen(payload::widgets::MapRunInfoPtr run, const payload::MapCell& cell, double mpMax);
  void mapFinished(bool cancelled);

 private:
  void onCells(const MapCellsPtr& cells);
  void onCell(const MapCellResultPtr& result);
  void onFinished(bool cancelled, int done, double seconds);
  void exportClicked();
  bool buildGrid(const Project& project, const RobotModel& model, MapGrid* grid, QString* why) const;

  ProjectSource source_;
  PayloadMapRunner* runner_;
  std::shared_ptr<const RobotModel> model_;
  bool planar_ = true;
  bool twoLink_ = true;
  bool discard_ = false;   // results of a run cancelled by a new project: dropped
  std::string runKey_;     // the task of the running (or last) map
  MapRunInfoPtr info_;
  MapCellsPtr cells_;
  std::vector<MapCellResultPtr> results_;
  int done_ = 0;  // non-null entries of results_
  QString cancelReason_;

  QGroupBox* planarBox_;
  QDoubleSpinBox *x0_, *x1_, *z0_, *z1_;
  QGroupBox* sectionBox_;
  QDoubleSpinBox* origin_[3];
  QDoubleSpinBox* u_[3];
  QDoubleSpinBox* v_[3];
  QDoubleSpinBox *a0_, *a1_, *b0_, *b1_;
  QSpinBox* nx_;
  QSpinBox* nz_;
  QComboBox* vary_;
  QComboBox* branch_;
  QCheckBox* limit_;
  QSpinBox* threads_;
  QDoubleSpinBox* contour_;
  QPushButton* run_;
  QPushButton* cancel_;
  QPushButton* export_;
  QProgressBar* progress_;
  QLabel* status_;
  PayloadMapPlot* plot_;
};

}  // namespace payload::widgets

Q_DECLARE_METATYPE(payload::MapCell)
