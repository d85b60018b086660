#pragma once

// The main window of payload-studio: the parameter panel, the plots, the arm view with its
// time scrubber, the run list; solving happens in SolverController's threads, never here.
// Public methods are what the menus call, so tests drive the same code paths.

#include "app/ProjectSession.hpp"
#include "core/model/UrdfLoader.hpp"
#include "widgets/PlotRun.hpp"
#include "widgets/SolverTypes.hpp"

#include <QMainWindow>
#include <QTimer>

#include <QRect>

#include <functional>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

class QDockWidget;
class QFileDialog;
class QLabel;
class QListWidget;
class QMenu;
class QProgressBar;
class QPushButton;
class QScrollArea;
class QComboBox;
class QSlider;
class QSplitter;
class QToolButton;

namespace payload {
struct MapCell;
}

namespace payload::widgets {
class ArmGeometry;
class ArmView;
class CostatePlot;
class JointAnglePlot;
class ParameterPanel;
class PayloadMapPanel;
struct MapRunInfo;
class PathPlot;
class ReplayRunner;
class SolverController;
class LimitRunner;
class SweepPanel;
class SwitchingPlot;
struct LimitRun;
struct SweepPoint;
class TimePlot;
class TorquePlot;
class VelocityPlot;
}  // namespace payload::widgets

namespace payload::app {

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  // Opens on the embedded default and solves it at once.
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // File operations (the menu actions call these after asking for a path). On failure the
  // error is shown in the window's error bar and the current session is kept. Opening over
  // a modified project first asks whether to save it (confirmUnsavedChanges); a cancel
  // returns false and keeps everything.
  bool openProject(const QString& path);
  // tipLink: where the arm's chain ends. Empty: the tree's only leaf, or, when the URDF has
  // several, the one the tip chooser returns (by default a TipLinkDialog; none: cancelled).
  bool openUrdf(const QString& path, bool askForMotors = true, const QString& tipLink = {});
  bool saveProjectTo(const QString& path);
  bool exportCsv(const QString& path);
  // plot: -1 = the whole window; else the index into plots(). Format from the suffix.
  bool exportPlots(const QString& path, int plot = -1);

  // Replaces the open project as opening a file does (Autosave's restore uses it).
  void adoptSession(ProjectSession session) { setSession(std::move(session)); }

  // Unsaved edits: the title's modified mark [*]. Set by any edit in the panel, cleared by a
  // save and by opening a project file (a project made from a URDF has no file: modified).
  bool isModified() const { return modified_; }
  void setModified(bool modified);
  enum class UnsavedAnswer { Save, Discard, Cancel };
  // Asked by confirmUnsavedChanges with the question's text. Default: PAYLOAD_UNSAVED_CHOICE
  // (save, discard or cancel) when set, else a Save / Discard / Cancel message box.
  using UnsavedPrompt = std::function<UnsavedAnswer(const QString& question)>;
  void setUnsavedPrompt(UnsavedPrompt prompt) { unsavedPrompt_ = std::move(prompt); }
  // True when the current project may be replaced: not modified, or saved, or discarded.
  // `before`: what waits for the answer, e.g. "quitting" (default: "opening another").
  bool confirmUnsavedChanges(const QString& before = {});
  // Chooses the tip among a URDF's leaves (suggested first); nullopt = cancelled.
  using TipChooser =
      std::function<std::optional<QString>(const std::vector<LeafLink>& leaves, const QString& urdf)>;
  void setTipChooser(TipChooser chooser) { tipChooser_ = std::move(chooser); }

  // The save dialog of File ▸ Export plots (PNG, SVG, PDF): its file name follows the chosen
  // filter ("plot.png" under PNG, "plot.svg" after choosing SVG). The caller owns it.
  QFileDialog* exportDialog(const QString& title, const QString& baseName);

  void solveNow();  // re-solve the panel's settings at once
  void findMaxPayload();
  void cancelSearch();
  void pinCurrentRun();
  void clearOverlays();
  void setLiveMaxPayload(bool on);
  // The trade-off explorer and the direct limit (MainWindowSweep.cpp): the limit runs in the
  // background and appears as a pinned run "direct limit mp=…".
  void computeDirectLimit();
  void cancelDirectLimit();
  widgets::SweepPanel* sweepPanel() const { return sweepPanel_; }
  QDockWidget* sweepDock() const { return sweepDock_; }
  bool directLimitRunning() const;
  // The payload-map dock (MainWindowMap.cpp): a click on a cell loads its task.
  widgets::PayloadMapPanel* mapPanel() const { return mapPanel_; }
  QDockWidget* mapDock() const { return mapDock_; }

  // The window on its screen: a size that fits the screen's available area (the one saved
  // for a screen of this size when there is one, else 1500×940 or less), moved inside it.
  // fittedGeometry is the rule: `wanted` shrunk to `available` and moved into it.
  static QRect fittedGeometry(const QRect& wanted, const QRect& available);
  void fitToScreen();
  // View ▸ Presentation mode: larger fonts and thicker lines (a projector); remembered.
  void setPresentationMode(bool on);
  bool presentationMode() const { return presentation_; }
  static constexpr double kPresentationFontScale = 1.4;
  static constexpr double kPresentationLineScale = 2.0;
  // Playback of the motion (the Play button, Space).
  void togglePlayback();
  bool playing() const;
  QToolButton* playButton() const { return playButton_; }
  // The label of a run as the run list and plots name it: formulation, tf, payload and the
  // project keys that differ from the project as opened, e.g.
  // "exact · tf 1.00 s · mp 4.00 kg · weights.W2=0.05".
  QString runLabel(const Project& project, double mp) const;
  // The three figures of the maximum-payload box, once computed (null before and while
  // recomputing after a change).
  widgets::TruthPtr payloadTruth() const { return truth_; }
  QLabel* solveStatusLabel() const { return solveStatus_; }
  QLabel* limitsStatusLabel() const { return limitsStatus_; }
  QPushButton* limitCancelButton() const { return limitCancel_; }
  QProgressBar* limitProgressBar() const { return limitProgress_; }
  // Overlays on the plots: pinned runs, then the (thinned) accepted payloads of the search.
  int searchOverlayCount() const { return static_cast<int>(searchRuns_.size()); }
  int pinnedCount() const { return static_cast<int>(pinned_.size()); }
  static constexpr int kSearchOverlaysShown = 6;

  // For tests and the benchmark.
  widgets::ParameterPanel* panel() const { return panel_; }
  widgets::SolverController* controller() const { return controller_; }
  widgets::TorquePlot* torquePlot() const { return torque_; }
  widgets::VelocityPlot* velocityPlot() const { return velocity_; }
  widgets::PathPlot* pathPlot() const { return path_; }
  widgets::SwitchingPlot* switchingPlot() const { return switching_; }
  widgets::JointAnglePlot* anglePlot() const { return angles_; }
  widgets::ArmView* armView() const { return armView_; }
  widgets::ReplayRunner* replayRunner() const { return replay_; }
  QSlider* timeScrubber() const { return scrubber_; }
  std::vector<widgets::TimePlot*> plots() const;
  widgets::ResultPtr currentResult() const { return shown_; }
  widgets::TrajectoryPtr currentTrajectory() const { return shownTrajectory_; }
  const Project& currentProject() const { return project_; }
  const ProjectSession& session() const { return session_; }
  QString statusText() const;
  QString errorText() const;
  // Whether the motion on screen stays inside the URDF's limits (core's limitViolations over
  // the plotted samples), e.g. "Motion leaves joint q2's range by 12.3°"; empty: no solution.
  QString limitsText() const;
  bool isStale() const { return stale_; }
  QListWidget* runList() const { return runList_; }
  int solutionsShown() const { return solutionsShown_; }

 signals:
  void solutionShown(payload::widgets::ResultPtr result);  // a converged solution is on screen
  void solveFailed(payload::widgets::ResultPtr result);
  void searchFinished(payload::widgets::SearchKind kind, payload::widgets::SearchResultPtr result);
  void directLimitFinished(bool ok, double mpLimit);
  void payloadTruthShown(payload::widgets::TruthPtr truth);  // the box's three figures are on screen  // kg;
                                                             // the overlay is on the plots when ok
  void projectSaved(const QString& path);                    // after a successful save
  void sessionChanged();                                     // another project (file, URDF, recovery) is open

 protected:
  void closeEvent(QCloseEvent* event) override;
  void showEvent(QShowEvent* event) override;
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void buildUi();
  void buildMenus();
  void setSession(ProjectSession session);
  void onParametersChanged(bool dragging);
  void requestSolve(bool debounce, bool cold);
  void onSolved(quint64 id, widgets::ResultPtr result, widgets::TrajectoryPtr trajectory);
  void onProgress(const widgets::SolveProgress& progress);
  void onSearchAccepted(quint64 id, widgets::SearchKind kind, widgets::ResultPtr result,
                        widgets::TrajectoryPtr trajectory);
  void onSearchTried(quint64 id, widgets::SearchKind kind, double mp, bool accepted);
  void onSearchFinished(quint64 id, widgets::SearchKind kind, widgets::SearchResultPtr result);
  void startLiveSearch();
  void refreshPlots();
  void addRunItem(const QString& label, const QColor& colour);
  void setTime(double t);
  void showError(const QString& text);
  void clearError();
  void addRecent(const QString& path);
  void updateRecentMenu();
  void updateTitle();
  void showLimitViolations();
  std::optional<OptimalControlProblem> currentProblem(QString* why);
  void buildSweepUi(QMenu* run);
  void loadSweepRun(const std::shared_ptr<const widgets::SweepPoint>& point);
  void buildMapUi();
  void loadMapCell(const std::shared_ptr<const widgets::MapRunInfo>& run, const MapCell& cell, double mpMax);
  void onDirectLimit(const std::shared_ptr<const widgets::LimitRun>& run);
  // `known`: the search of the project's formulation for the current settings, when one is done.
  void requestTruth(widgets::SearchResultPtr known = nullptr);
  void onTruth(quint64 id, widgets::TruthPtr truth);
  void showLimitMotion();
  void clearSearchOverlays();
  void rebuildRunList();
  QString geometryKey() const;  // QSettings key of the geometry saved for this screen's size

  ProjectSession session_;
  Project project_;  // session_.project with the panel's edits
  std::shared_ptr<const widgets::ArmGeometry> arm_;
  widgets::SolverController* controller_;

  widgets::ParameterPanel* panel_ = nullptr;
  widgets::PathPlot* path_ = nullptr;
  widgets::TorquePlot* torque_ = nullptr;
  widgets::VelocityPlot* velocity_ = nullptr;
  widgets::CostatePlot* costate_ = nullptr;
  widgets::SwitchingPlot* switching_ = nullptr;
  widgets::JointAnglePlot* angles_ = nullptr;
  widgets::ArmView* armView_ = nullptr;
  widgets::ReplayRunner* replay_ = nullptr;  // the open-loop replay check
  QSplitter* mainSplitter_ = nullptr;
  QScrollArea* panelScroll_ = nullptr;
  void fitPanelWidth();  // the panel's scroll area as wide as the panel's minimum (no clipping)
  QSplitter* plotSplitter_ = nullptr;
  QLabel* solveStatus_ = nullptr;
  QLabel* progressLabel_ = nullptr;
  QLabel* limitsStatus_ = nullptr;
  QLabel* errorBar_ = nullptr;
  QWidget* errorFrame_ = nullptr;
  QProgressBar* searchProgress_ = nullptr;
  QPushButton* cancelButton_ = nullptr;
  QProgressBar* limitProgress_ = nullptr;
  QPushButton* limitCancel_ = nullptr;
  widgets::TruthPtr truth_;  // the maximum-payload box's figures, of the project on screen
  bool presentation_ = false;
  bool fitted_ = false;  // fitToScreen ran at the first show
  QFont normalFont_;
  quint64 lastSolveId_ = 0;
  double requestedMp_ = 0.0;  // kg, of the newest solve asked for
  QListWidget* runList_ = nullptr;
  QSlider* scrubber_ = nullptr;
  QToolButton* playButton_ = nullptr;
  QComboBox* speed_ = nullptr;
  QLabel* timeLabel_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  widgets::SweepPanel* sweepPanel_ = nullptr;
  QDockWidget* sweepDock_ = nullptr;
  widgets::LimitRunner* limitRunner_ = nullptr;
  widgets::PayloadMapPanel* mapPanel_ = nullptr;
  QDockWidget* mapDock_ = nullptr;
  std::shared_ptr<const RobotModel> limitFor_;  // the arm of the direct limit last started

  widgets::ResultPtr shown_;  // last good solution on screen
  widgets::TrajectoryPtr shownTrajectory_;
  bool stale_ = false;
  int solutionsShown_ = 0;
  bool modified_ = false;
  QString emptyMessage_;  // what the plots say while there is no solution
  UnsavedPrompt unsavedPrompt_;
  TipChooser tipChooser_;

  struct Pinned {
    widgets::ResultPtr result;
    widgets::TrajectoryPtr trajectory;
    QString label;
    QColor colour;
    bool indirect = true;  // false: the direct limit (no PMP costates)
  };
  std::vector<Pinned> pinned_;
  std::vector<Pinned> searchAll_;   // accepted payloads of the explicit search
  std::vector<Pinned> searchRuns_;  // the ones drawn (thinned)
  int overlayCount_ = 0;

  QTimer liveTimer_;  // waits for the sliders to rest before the live maximum payload
  // Coalesces the plot refreshes of a search's accepted payloads: a fast search (small step)
  // accepts hundreds a second, and redrawing every overlay for each would freeze the window.
  QTimer searchPlotTimer_;
  bool liveMaxPayload_ = true;
  // The box's three figures wait for the live search of the same settings: it runs alone
  // (IPOPT solves one at a time in the process) and its result is the box's figure for the
  // project's formulation. problemGeneration_ counts the changes that restart the live search;
  // truthAfterLive_ is the generation whose live search will request the figures (−1: none).
  long long problemGeneration_ = 0;
  long long truthAfterLive_ = -1;
  double searchStep_ = 0.5, searchAccuracy_ = 0.01;  // kg, for the progress bar
  QTimer playTimer_;
  double playTime_ = 0.0;  // s
  qint64 lastPlayTick_ = 0;
};

}  // namespace payload::app
