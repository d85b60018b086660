#pragma once

// The trade-off explorer (a dock of the main window): choose a project key (a list of the
// useful ones, or any key typed in), a range with linear or log spacing and a count, the
// costate formulations; Run sweeps them in the background (core's ParameterSweep, see
// SweepRunner) with a progress bar and Cancel; the plot shows mp_max per formulation and
// the direct limit; a click on a point emits runChosen with that run (the project with the
// value applied, solved at its mp_max).

#include "widgets/SweepRunner.hpp"

#include <QWidget>

#include <functional>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace payload::widgets {

class SweepPlot;

class SweepPanel : public QWidget {
  Q_OBJECT
 public:
  // Supplies the window's current project and arm when Run is pressed (false + why: refused).
  using ProjectSource = std::function<bool(Project&, std::shared_ptr<const RobotModel>&, QString*)>;

  explicit SweepPanel(QWidget* parent = nullptr);
  void setProjectSource(ProjectSource source) { source_ = std::move(source); }

  // What the controls hold (tests set them through these too).
  void setKey(const QString& key);
  void setRange(double from, double to, int count, Spacing spacing);
  void setFormulations(bool paper, bool exact);
  void setLimitEnabled(bool on);
  void setThreads(int threads);  // 0: all cores

  bool run();  // false (and a message in statusText) if refused
  void cancel();
  bool running() const { return runner_->running(); }
  void choosePoint(int job);  // as a click on that point

  SweepPlot* plot() const { return plot_; }
  QPushButton* runButton() const { return run_; }
  QPushButton* cancelButton() const { return cancel_; }
  QProgressBar* progressBar() const { return progress_; }
  QString statusText() const;
  // Points finished so far, by job index (null where not yet).
  const std::vector<SweepPointPtr>& points() const { return points_; }

 signals:
  void runChosen(payload::widgets::SweepPointPtr point);
  void sweepFinished(bool cancelled);

 private:
  void onPoint(const SweepPointPtr& point);
  void onFinished(bool cancelled, int done, double seconds);

  ProjectSource source_;
  SweepRunner* runner_;
  QComboBox* key_;
  QDoubleSpinBox* from_;
  QDoubleSpinBox* to_;
  QSpinBox* count_;
  QComboBox* spacing_;
  QCheckBox* paper_;
  QCheckBox* exact_;
  QCheckBox* limit_;
  QSpinBox* threads_;
  QPushButton* run_;
  QPushButton* cancel_;
  QProgressBar* progress_;
  QLabel* status_;
  SweepPlot* plot_;
  std::vector<SweepPointPtr> points_;
  bool limitPerValue_ = false;
  QString key0_;
};

}  // namespace payload::widgets
