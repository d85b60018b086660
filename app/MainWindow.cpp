#include "app/MainWindow.hpp"

#include "core/base/Version.hpp"
#include "core/bvp/BvpSolution.hpp"
#include "core/io/ProjectOptions.hpp"
#include "core/io/ProjectProblem.hpp"
#include "core/ocp/JointLimits.hpp"
#include "core/ocp/OptimalControlProblem.hpp"
#include "widgets/ArmGeometry.hpp"
#include "widgets/ArmView.hpp"
#include "widgets/CostatePlot.hpp"
#include "widgets/JointAnglePlot.hpp"
#include "widgets/ParameterPanel.hpp"
#include "widgets/PathPlot.hpp"
#include "widgets/PayloadMapPanel.hpp"
#include "widgets/ReplayRunner.hpp"
#include "widgets/SolverController.hpp"
#include "widgets/SwitchingPlot.hpp"
#include "widgets/TorquePlot.hpp"
#include "widgets/VelocityPlot.hpp"

#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QDateTime>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QMenuBar>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QSlider>
#include <QSplitter>
#include <QStatusBar>
#include <QStyle>
#include <QTextEdit>
#include <QToolButton>
#include <QVBoxLayout>

#include <QSignalBlocker>

#include <algorithm>
#include <cmath>

namespace payload::app {

using namespace payload::widgets;

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent), controller_(new SolverController(this)) {
  setWindowIcon(QIcon(QStringLiteral(":/icons/payload-studio.svg")));
  buildUi();
  buildMenus();
  connect(controller_, &SolverController::solved, this, &MainWindow::onSolved);
  connect(controller_, &SolverController::progress, this, &MainWindow::onProgress);
  connect(controller_, &SolverController::searchAccepted, this, &MainWindow::onSearchAccepted);
  connect(controller_, &SolverController::searchTried, this, &MainWindow::onSearchTried);
  connect(controller_, &SolverController::searchFinished, this, &MainWindow::onSearchFinished);
  connect(controller_, &SolverController::truthReady, this, &MainWindow::onTruth);
  liveTimer_.setSingleShot(true);
  liveTimer_.setInterval(300);  // ms of rest after the last change
  connect(&liveTimer_, &QTimer::timeout, this, &MainWindow::startLiveSearch);
  searchPlotTimer_.setSingleShot(true);
  searchPlotTimer_.setInterval(50);  // ms: at most 20 overlay redraws a second while searching
  connect(&searchPlotTimer_, &QTimer::timeout, this, &MainWindow::refreshPlots);
  playTimer_.setInterval(30);  // ms
  connect(&playTimer_, &QTimer::timeout, this, [this] {
    if (!shownTrajectory_) return;
    const qint64 now = QDateTime::currentMSecsSinceEpoch();
    playTime_ += (now - lastPlayTick_) / 1000.0 * speed_->currentData().toDouble();
    lastPlayTick_ = now;
    const double tf = shownTrajectory_->t(shownTrajectory_->t.size() - 1);
    if (playTime_ > tf) playTime_ = 0.0;  // loop
    scrubber_->setValue(static_cast<int>(std::lround(playTime_ / tf * scrubber_->maximum())));
  });

  QSettings settings;
  restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
  mainSplitter_->restoreState(settings.value(QStringLiteral("window/mainSplitter")).toByteArray());
  plotSplitter_->restoreState(settings.value(QStringLiteral("window/plotSplitter")).toByteArray());
  normalFont_ = QApplication::font();
  {
    QMenu* view = nullptr;
    for (QAction* a : menuBar()->actions())
      if (a->menu() && a->text().remove(QLatin1Char('&')) == tr("View")) view = a->menu();
    if (!view) view = menuBar()->addMenu(tr("&View"));
    view->addSeparator();
    QAction* presentation = view->addAction(tr("&Presentation mode (larger fonts, thicker lines)"));
    presentation->setObjectName(QStringLiteral("presentationAction"));
    presentation->setCheckable(true);
    presentation->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_P));
    connect(presentation, &QAction::toggled, this, &MainWindow::setPresentationMode);
    if (settings.value(QStringLiteral("view/presentation")).toBool()) presentation->setChecked(true);
  }
  fitToScreen();
  // Space plays and pauses wherever the focus is, except in a text field that takes spaces.
  qApp->installEventFilter(this);

  try {
    setSession(loadEmbeddedDefault());
  } catch (const std::exception& e) {
    showError(tr("The embedded default project did not load: %1").arg(QString::fromUtf8(e.what())));
  }
}

MainWindow::~MainWindow() = default;

void MainWindow::buildUi() {
  auto* central = new QWidget;
  auto* outer = new QVBoxLayout(central);
  outer->setContentsMargins(4, 4, 4, 4);

  errorFrame_ = new QWidget;
  errorFrame_->setStyleSheet(QStringLiteral("background: #fde2e2; border: 1px solid #d88;"));
  auto* errorLayout = new QHBoxLayout(errorFrame_);
  errorLayout->setContentsMargins(6, 3, 6, 3);
  errorBar_ = new QLabel;
  errorBar_->setObjectName(QStringLiteral("errorBar"));
  errorBar_->setWordWrap(true);
  errorBar_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  auto* dismiss = new QToolButton;
  dismiss->setText(QStringLiteral("✕"));
  dismiss->setToolTip(tr("Dismiss"));
  connect(dismiss, &QToolButton::clicked, this, &MainWindow::clearError);
  errorLayout->addWidget(errorBar_, 1);
  errorLayout->addWidget(dismiss);
  errorFrame_->hide();
  outer->addWidget(errorFrame_);

  mainSplitter_ = new QSplitter(Qt::Horizontal);
  mainSplitter_->setObjectName(QStringLiteral("mainSplitter"));

  // Left: parameters and the run list.
  auto* left = new QWidget;
  auto* leftLayout = new QVBoxLayout(left);
  leftLayout->setContentsMargins(0, 0, 0, 0);
  panel_ = new ParameterPanel;
  auto* scroll = new QScrollArea;
  scroll->setWidget(panel_);
  scroll->setWidgetResizable(true);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll->setMinimumWidth(300);
  panelScroll_ = scroll;
  leftLayout->addWidget(scroll, 1);
  auto* runsBox = new QWidget;
  auto* runsLayout = new QVBoxLayout(runsBox);
  runsLayout->setContentsMargins(0, 0, 0, 0);
  auto* runsHeader = new QHBoxLayout;
  auto* runsTitle = new QLabel(tr("<b>Runs</b> (overlays)"));
  runsTitle->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);  // never widens the panel
  runsTitle->setMinimumWidth(40);
  runsHeader->addWidget(runsTitle, 1);
  auto* pin = new QPushButton(tr("Pin current"));
  pin->setToolTip(tr("Keep the current run on the plots to compare with later ones (Ctrl+P)"));
  auto* clear = new QPushButton(tr("Clear"));
  clear->setToolTip(tr("Remove all overlays"));
  connect(pin, &QPushButton::clicked, this, &MainWindow::pinCurrentRun);
  connect(clear, &QPushButton::clicked, this, &MainWindow::clearOverlays);
  runsHeader->addWidget(pin);
  runsHeader->addWidget(clear);
  runsLayout->addLayout(runsHeader);
  runList_ = new QListWidget;
  runList_->setMaximumHeight(130);
  runsLayout->addWidget(runList_);
  leftLayout->addWidget(runsBox);
  mainSplitter_->addWidget(left);

  // Right: plots (with the arm view) above the time scrubber.
  auto* right = new QWidget;
  auto* rightLayout = new QVBoxLayout(right);
  rightLayout->setContentsMargins(0, 0, 0, 0);
  path_ = new PathPlot;
  torque_ = new TorquePlot;
  velocity_ = new VelocityPlot;
  costate_ = new CostatePlot;
  switching_ = new SwitchingPlot;
  angles_ = new JointAnglePlot;
  armView_ = new ArmView;
  plotSplitter_ = new QSplitter(Qt::Vertical);
  plotSplitter_->setObjectName(QStringLiteral("plotSplitter"));
  auto* topRow = new QSplitter(Qt::Horizontal);
  topRow->addWidget(armView_);
  topRow->addWidget(path_);
  topRow->addWidget(angles_);
  topRow->addWidget(torque_);
  auto* bottomRow = new QSplitter(Qt::Horizontal);
  bottomRow->addWidget(velocity_);
  bottomRow->addWidget(costate_);
  bottomRow->addWidget(switching_);
  plotSplitter_->addWidget(topRow);
  plotSplitter_->addWidget(bottomRow);
  rightLayout->addWidget(plotSplitter_, 1);

  auto* scrub = new QHBoxLayout;
  playButton_ = new QToolButton;
  playButton_->setObjectName(QStringLiteral("playButton"));
  // The style's own media icons: a "⏸" character is a missing-glyph box in many fonts.
  playButton_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  playButton_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
  playButton_->setText(tr("Play"));
  playButton_->setCheckable(true);
  playButton_->setToolTip(tr("Play / pause the motion (Space)"));
  connect(playButton_, &QToolButton::toggled, this, [this](bool on) {
    playButton_->setIcon(style()->standardIcon(on ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
    playButton_->setText(on ? tr("Pause") : tr("Play"));
    lastPlayTick_ = QDateTime::currentMSecsSinceEpoch();
    on ? playTimer_.start() : playTimer_.stop();
  });
  speed_ = new QComboBox;
  for (double s : {1.0, 0.5, 0.25, 0.1}) speed_->addItem(QStringLiteral("%1×").arg(s), s);
  speed_->setToolTip(tr("Playback speed (1× = real time)"));
  scrubber_ = new QSlider(Qt::Horizontal);
  scrubber_->setRange(0, 1000);
  scrubber_->setToolTip(tr("Time: moves the marker on every time plot and the arm"));
  timeLabel_ = new QLabel(QStringLiteral("t = 0.000 s"));
  timeLabel_->setMinimumWidth(90);
  connect(scrubber_, &QSlider::valueChanged, this, [this](int v) {
    const double tf =
        shownTrajectory_ ? shownTrajectory_->t(shownTrajectory_->t.size() - 1) : project_.task.tf;
    const double t = tf * v / scrubber_->maximum();
    if (!playTimer_.isActive()) playTime_ = t;
    setTime(t);
  });
  scrub->addWidget(playButton_);
  scrub->addWidget(speed_);
  scrub->addWidget(scrubber_, 1);
  scrub->addWidget(timeLabel_);
  rightLayout->addLayout(scrub);
  mainSplitter_->addWidget(right);
  mainSplitter_->setStretchFactor(1, 1);
  outer->addWidget(mainSplitter_, 1);
  setCentralWidget(central);

  // Synchronised time axes.
  for (TimePlot* a : plots())
    for (TimePlot* b : plots())
      if (a != b && a->isTimePlot() && b->isTimePlot())
        connect(a, &TimePlot::timeRangeChanged, b, &TimePlot::setTimeRange);

  solveStatus_ = new QLabel;
  solveStatus_->setObjectName(QStringLiteral("solveStatus"));
  progressLabel_ = new QLabel;
  limitsStatus_ = new QLabel;
  limitsStatus_->setObjectName(QStringLiteral("limitsStatus"));
  searchProgress_ = new QProgressBar;
  searchProgress_->setRange(0, 1000);
  searchProgress_->setMaximumWidth(220);
  searchProgress_->setFormat(tr("search %p%"));
  searchProgress_->hide();
  cancelButton_ = new QPushButton(tr("Cancel"));
  cancelButton_->setToolTip(tr("Stop the maximum-payload search (Esc)"));
  cancelButton_->hide();
  connect(cancelButton_, &QPushButton::clicked, this, &MainWindow::cancelSearch);
  limitProgress_ = new QProgressBar;
  limitProgress_->setObjectName(QStringLiteral("limitProgress"));
  limitProgress_->setMaximumWidth(260);
  limitProgress_->hide();
  limitCancel_ = new QPushButton(tr("Cancel limit"));
  limitCancel_->setObjectName(QStringLiteral("limitCancel"));
  limitCancel_->setToolTip(tr("Stop the direct limit (IPOPT stops at its next iteration)"));
  limitCancel_->hide();
  connect(limitCancel_, &QPushButton::clicked, this, &MainWindow::cancelDirectLimit);
  statusBar()->addWidget(solveStatus_, 1);
  statusBar()->addWidget(limitsStatus_);
  statusBar()->addPermanentWidget(progressLabel_);
  replay_ = new ReplayRunner(this);
  statusBar()->addPermanentWidget(replay_->label());
  connect(this, &MainWindow::solutionShown, replay_,
          [this](const ResultPtr& r) { replay_->request(r, shownTrajectory_); });
  connect(replay_, &ReplayRunner::replayed, velocity_, &VelocityPlot::setReplay);
  statusBar()->addPermanentWidget(searchProgress_);
  statusBar()->addPermanentWidget(cancelButton_);
  statusBar()->addPermanentWidget(limitProgress_);
  statusBar()->addPermanentWidget(limitCancel_);
  // The solve's line may be longer than the bar at 1280 px: it gives way (elided by its
  // width, the whole line in its tooltip) instead of pushing the others off.
  solveStatus_->setMinimumWidth(80);
  solveStatus_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);

  connect(panel_, &ParameterPanel::changed, this, &MainWindow::onParametersChanged);
  connect(panel_, &ParameterPanel::changed, this, [this] { setModified(true); });
  connect(panel_, &ParameterPanel::findMaxPayloadClicked, this, &MainWindow::findMaxPayload);
  connect(panel_, &ParameterPanel::limitMotionClicked, this, &MainWindow::showLimitMotion);
  resize(1500, 940);
}

void MainWindow::fitPanelWidth() {
  // Never narrower than the panel's own minimum: the horizontal scroll bar is off, so a
  // narrower viewport would cut the spin boxes off at the right.
  const int needed = panel_->minimumSizeHint().width() +
                     panelScroll_->verticalScrollBar()->sizeHint().width() + 2 * panelScroll_->frameWidth();
  panelScroll_->setMinimumWidth(std::max(300, needed));
}

QRect MainWindow::fittedGeometry(const QRect& wanted, const QRect& available) {
  const int w = std::min(wanted.width(), available.width());
  const int h = std::min(wanted.height(), available.height());
  const int x = std::clamp(wanted.x(), available.left(), available.left() + available.width() - w);
  const int y = std::clamp(wanted.y(), available.top(), available.top() + available.height() - h);
  return QRect(x, y, w, h);
}

QString MainWindow::geometryKey() const {
  const QScreen* s = screen() ? screen() : QGuiApplication::primaryScreen();
  const QSize size = s ? s->availableGeometry().size() : QSize();
  return QStringLiteral("window/geometry/%1x%2").arg(size.width()).arg(size.height());
}

void MainWindow::fitToScreen() {
  const QScreen* s = screen() ? screen() : QGuiApplication::primaryScreen();
  if (!s) return;
  const QRect available = s->availableGeometry();
  // The size saved on a screen of this size, else the default; either shrunk to fit.
  const QByteArray saved = QSettings().value(geometryKey()).toByteArray();
  if (saved.isEmpty() || !restoreGeometry(saved)) {
    resize(1500, 940);
    move(available.topLeft());
  }
  const QMargins frame(geometry().left() - frameGeometry().left(), geometry().top() - frameGeometry().top(),
                       frameGeometry().right() - geometry().right(),
                       frameGeometry().bottom() - geometry().bottom());
  const QRect fitted = fittedGeometry(frameGeometry(), available);
  setGeometry(fitted.marginsRemoved(frame));
}

void MainWindow::showEvent(QShowEvent* event) {
  QMainWindow::showEvent(event);
  if (fitted_) return;
  fitted_ = true;
  // Now the frame and the screen are known: keep the window inside that screen.
  const QScreen* s = screen();
  if (!s) return;
  const QRect frame = frameGeometry();
  const QRect fitted = fittedGeometry(frame, s->availableGeometry());
  if (fitted != frame)
    setGeometry(fitted.marginsRemoved(
        QMargins(geometry().left() - frame.left(), geometry().top() - frame.top(),
                 frame.right() - geometry().right(), frame.bottom() - geometry().bottom())));
}

void MainWindow::setPresentationMode(bool on) {
  presentation_ = on;
  QFont f = normalFont_;
  if (on) {
    if (f.pointSizeF() > 0)
      f.setPointSizeF(f.pointSizeF() * kPresentationFontScale);
    else
      f.setPixelSize(static_cast<int>(std::lround(f.pixelSize() * kPresentationFontScale)));
  }
  QApplication::setFont(f);
  for (TimePlot* p : plots())
    p->setPresentation(on ? kPresentationFontScale : 1.0, on ? kPresentationLineScale : 1.0);
  if (auto* a = findChild<QAction*>(QStringLiteral("presentationAction")); a && a->isChecked() != on) {
    const QSignalBlocker block(a);
    a->setChecked(on);
  }
  QSettings().setValue(QStringLiteral("view/presentation"), on);
  // Once the new fonts have reached the panel (posted events): its width, then the split.
  QTimer::singleShot(0, this, [this] {
    fitPanelWidth();
    // The larger fonts widen the panel's wish: the plots keep at least 70 % of the width.
    const QList<int> sizes = mainSplitter_->sizes();
    if (sizes.size() == 2 && sizes[0] + sizes[1] > 0) {
      const int total = sizes[0] + sizes[1];
      const int left =
          std::min(sizes[0], std::max(mainSplitter_->widget(0)->minimumSizeHint().width(), total * 3 / 10));
      mainSplitter_->setSizes({left, total - left});
    }
    if (isVisible() && screen()) {
      const QRect fitted = fittedGeometry(frameGeometry(), screen()->availableGeometry());
      if (fitted != frameGeometry()) resize(fitted.size());
    }
  });
}

void MainWindow::togglePlayback() { playButton_->toggle(); }
bool MainWindow::playing() const { return playButton_->isChecked(); }

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::KeyPress) {
    auto* key = static_cast<QKeyEvent*>(event);
    auto* widget = qobject_cast<QWidget*>(watched);
    if (key->key() == Qt::Key_Space && (key->modifiers() & ~Qt::KeypadModifier) == Qt::NoModifier && widget &&
        widget->window() == this) {
      // A text field keeps its spaces; a number field (spin box) has no use for them.
      auto* line = qobject_cast<QLineEdit*>(widget);
      const bool textField =
          (line && !line->isReadOnly() && !qobject_cast<QAbstractSpinBox*>(line->parentWidget())) ||
          qobject_cast<QTextEdit*>(widget) || qobject_cast<QPlainTextEdit*>(widget);
      if (!textField) {
        if (!key->isAutoRepeat()) togglePlayback();
        return true;
      }
    }
  }
  return QMainWindow::eventFilter(watched, event);
}

// The export menu's order (MainWindowFiles.cpp): new plots go at the end.
std::vector<TimePlot*> MainWindow::plots() const {
  return {path_, torque_, velocity_, costate_, switching_, angles_};
}

void MainWindow::setSession(ProjectSession session) {
  controller_->cancelSolve();
  controller_->cancelSearch();
  controller_->cancelTruth();
  truth_.reset();
  session_ = std::move(session);
  project_ = session_.project;
  arm_ = std::make_shared<const ArmGeometry>(session_.model);
  panel_->setProject(project_, *session_.model);
  fitPanelWidth();
  armView_->setArm(arm_, session_.visuals);
  shown_.reset();
  shownTrajectory_.reset();
  stale_ = false;
  emptyMessage_ = tr("Solving…");
  limitsStatus_->clear();
  limitsStatus_->setToolTip(QString());
  // A project from a URDF has no file yet: unsaved from the start.
  modified_ = !session_.embedded && session_.project.sourceFile.empty();
  pinned_.clear();
  searchAll_.clear();
  searchRuns_.clear();
  runList_->clear();
  overlayCount_ = 0;
  refreshPlots();
  updateTitle();
  QStringList lines;
  const QStringList locked = lockedJointLines(*session_.model);
  if (!locked.isEmpty()) lines << tr("Locked off the chain: %1").arg(locked.join(QStringLiteral(", ")));
  for (const auto& w : session_.warnings) lines << QString::fromStdString(w);
  if (!lines.isEmpty()) statusBar()->showMessage(lines.join(QStringLiteral("; ")), 8000);
  mapPanel_->setArm(session_.model, project_);
  requestSolve(false, true);
  emit sessionChanged();
}

std::optional<OptimalControlProblem> MainWindow::currentProblem(QString* why) {
  try {
    Project p = panel_->apply(session_.project);
    validateForJoints(p, session_.model->dof());
    OptimalControlProblem problem = problemFromProject(p, session_.model);
    project_ = p;
    return problem;
  } catch (const std::exception& e) {
    *why = QString::fromUtf8(e.what());
    return std::nullopt;
  }
}

void MainWindow::onParametersChanged(bool dragging) {
  // The search's accepted payloads belong to the problem they were found for: a changed
  // setting takes them off the plots (pinned runs stay: the user pinned them to compare).
  if (!searchAll_.empty() &&
      !(controller_->searchRunning() && controller_->runningSearchKind() == SearchKind::Explicit))
    clearSearchOverlays();
  requestSolve(true, false);
  mapPanel_->taskChanged(project_);  // a map of the task before this change is cancelled
  (void)dragging;
}

void MainWindow::requestSolve(bool debounce, bool cold) {
  QString why;
  const auto problem = currentProblem(&why);
  if (!problem) {
    showError(tr("Settings refused: %1").arg(why));
    return;
  }
  ResultPtr warm = cold ? nullptr : shown_;
  requestedMp_ = problem->mp;  // the payload asked for (a failed continuation ends below it)
  lastSolveId_ = controller_->requestSolve(*problem, warm, solveOptionsFrom(project_.solver), debounce);
  if (shown_)
    solveStatus_->setText(solveStatus_->text().section(QStringLiteral(" — "), 0, 0) + tr(" — solving…"));
  if (liveMaxPayload_ &&
      !(controller_->searchRunning() && controller_->runningSearchKind() == SearchKind::Explicit)) {
    controller_->cancelSearch();
    if (truth_ || controller_->truthRunning()) {
      controller_->cancelTruth();
      truth_.reset();
      panel_->limitMotionButton()->setEnabled(false);
      for (int c = 0; c < 3; ++c)
        panel_->setTruth(c, panel_->truthFigure(c)->text(), tr("recomputing…"),
                         tr("Computed in the background after every change"));
    }
    panel_->setMaxPayloadBusy(panel_->maxPayloadLabel()->text().section(QStringLiteral("  ("), 0, 0) +
                              tr("  (stale, recomputing…)"));
    ++problemGeneration_;
    liveTimer_.start();
  }
}

void MainWindow::solveNow() { requestSolve(false, false); }

void MainWindow::onSolved(quint64, ResultPtr result, TrajectoryPtr trajectory) {
  progressLabel_->clear();
  path_->setIterate({});
  const OcpResult& r = *result;
  // Short enough for the status bar at 1280 px beside the limits and replay figures.
  const QString stats = tr("%1 Newton, %2 nodes · error %3 · %4 ms, %5 start")
                            .arg(r.newtonIterations)
                            .arg(r.bvp.stats.nodes)
                            .arg(r.terminalError, 0, 'g', 2)
                            .arg(r.time_s * 1e3, 0, 'f', 0)
                            .arg(QString::fromStdString(r.start));
  const QString longStats =
      tr("%1 Newton iterations, %2 solves, %3 nodes, terminal error (Eq. 26) %4, %5 ms (%6 start)")
          .arg(r.newtonIterations)
          .arg(r.solves)
          .arg(r.bvp.stats.nodes)
          .arg(r.terminalError, 0, 'g', 3)
          .arg(r.time_s * 1e3, 0, 'f', 1)
          .arg(QString::fromStdString(r.start));
  if (r.converged() && trajectory) {
    shown_ = result;
    shownTrajectory_ = trajectory;
    stale_ = false;
    ++solutionsShown_;
    const bool accurate = r.terminalError <= project_.solver.search.epsilon;
    solveStatus_->setText(
        tr("Converged, mp = %1 kg · %2%3")
            .arg(r.problem.mp, 0, 'f', 3)
            .arg(stats)
            .arg(accurate ? QString() : tr(" · error above ε = %1").arg(project_.solver.search.epsilon)));
    solveStatus_->setStyleSheet(accurate ? QString() : QStringLiteral("color: #a06000;"));
    solveStatus_->setToolTip(tr("Converged (mp = %1 kg): %2").arg(r.problem.mp, 0, 'f', 3).arg(longStats));
    refreshPlots();
    showLimitViolations();
    emit solutionShown(result);
  } else {
    stale_ = shown_ != nullptr;
    const QString reason = r.bvp.message.empty() ? QString::fromLatin1(bvp::statusDescription(r.bvp.status))
                                                 : QString::fromStdString(r.bvp.message);
    // The payload asked for: a continuation towards it that failed ends at a smaller one
    // (r.problem.mp), which is said second.
    const double asked = requestedMp_ > 0.0 ? requestedMp_ : r.problem.mp;
    const QString reached = std::abs(r.problem.mp - asked) > 1e-9
                                ? tr(", the continuation reached %1 kg").arg(r.problem.mp, 0, 'f', 3)
                                : QString();
    solveStatus_->setText(tr("%1Not converged at mp = %2 kg%3: %4")
                              .arg(stale_ ? tr("Stale (last good solution shown). ") : QString())
                              .arg(asked, 0, 'f', 3)
                              .arg(reached, reason));
    solveStatus_->setToolTip(tr("%1\n%2").arg(solveStatus_->text(), longStats));
    solveStatus_->setStyleSheet(QStringLiteral("color: #b00000;"));
    // Short lines: the plot's label does not wrap; the reason is in the status bar.
    if (!shown_)
      emptyMessage_ =
          tr("No converged solution\n(mp = %1 kg: the status bar says why)").arg(asked, 0, 'f', 3);
    refreshPlots();
    emit solveFailed(result);
  }
}

void MainWindow::onProgress(const SolveProgress& p) {
  QString text = p.stage;
  if (p.stage == QLatin1String("continuation"))
    text += tr(" step %1 (θ = %2)").arg(p.continuationStep).arg(p.parameter, 0, 'f', 3);
  text += tr(" · Newton %1 · residual %2 · %3 nodes")
              .arg(p.newtonIteration)
              .arg(p.residual < 0 ? QStringLiteral("–") : QString::number(p.residual, 'g', 2))
              .arg(p.nodes);
  progressLabel_->setText(text);
  path_->setIterate(p.payload);
}

void MainWindow::refreshPlots() {
  PlotRuns runs;
  runs.current = shownTrajectory_;
  runs.stale = stale_;
  runs.model = session_.model;
  runs.tf = project_.task.tf;
  runs.emptyMessage = emptyMessage_;
  for (const Pinned& p : pinned_)
    runs.overlays.push_back({p.trajectory, p.colour, p.label, p.indirect, false});
  for (const Pinned& p : searchRuns_) runs.overlays.push_back({p.trajectory, p.colour, p.label, true, true});
  for (TimePlot* plot : plots()) plot->setRuns(runs);
  const OptimalControlProblem* problem = shown_ ? &shown_->problem : nullptr;
  if (problem)
    path_->setArm(arm_, problem->q0, problem->qf);
  else
    path_->setArm(arm_, {}, {});
  armView_->setStale(stale_);
  setTime(shownTrajectory_ ? shownTrajectory_->t(shownTrajectory_->t.size() - 1) * scrubber_->value() /
                                 scrubber_->maximum()
                           : 0.0);
}

void MainWindow::setTime(double t) {
  timeLabel_->setText(QStringLiteral("t = %1 s").arg(t, 0, 'f', 3));
  for (TimePlot* plot : plots()) plot->setTime(t);
  path_->setArmTime(t);
  if (shownTrajectory_) {
    armView_->setConfiguration(configurationAt(*shownTrajectory_, t));
    armView_->setCaption(tr("t = %1 s, mp = %2 kg").arg(t, 0, 'f', 3).arg(shown_->problem.mp, 0, 'f', 2));
  } else if (session_.model) {
    Eigen::VectorXd q(session_.model->dof());
    for (int i = 0; i < q.size(); ++i) q(i) = project_.task.q0Degrees[static_cast<size_t>(i)] * M_PI / 180.0;
    armView_->setConfiguration(q);
  }
}

void MainWindow::showError(const QString& text) {
  errorBar_->setText(text);
  errorFrame_->show();
}

void MainWindow::clearError() {
  errorBar_->clear();
  errorFrame_->hide();
}

QString MainWindow::statusText() const { return solveStatus_->text(); }
QString MainWindow::limitsText() const { return limitsStatus_->text(); }

void MainWindow::showLimitViolations() {
  if (!shown_ || !shownTrajectory_ || !shown_->problem.model) {
    limitsStatus_->clear();
    return;
  }
  // Over the plotted samples, so the status and the red dots on the plots agree.
  const Trajectory& t = *shownTrajectory_;
  const std::vector<LimitViolation> violations = limitViolations(*shown_->problem.model, t.q, t.qd, t.U);
  QStringList position, velocity, torque;
  for (const LimitViolation& v : violations) {
    const QString joint = QString::fromStdString(v.joint);
    if (v.position > 1e-3)
      position << (v.prismatic
                       ? tr("motion leaves joint %1's range by %2 m").arg(joint).arg(v.position, 0, 'f', 3)
                       : tr("motion leaves joint %1's range by %2°").arg(joint).arg(v.position, 0, 'f', 1));
    if (v.velocity > 1e-3)
      velocity
          << (v.prismatic
                  ? tr("joint %1 exceeds its speed limit by %2 m/s").arg(joint).arg(v.velocity, 0, 'f', 3)
                  : tr("joint %1 exceeds its speed limit by %2°/s").arg(joint).arg(v.velocity, 0, 'f', 1));
    if (v.torque > 1e-3)
      torque << tr("joint %1 exceeds its effort by %2 %3")
                    .arg(joint)
                    .arg(v.torque, 0, 'f', 2)
                    .arg(v.prismatic ? tr("N") : tr("N·m"));
  }
  const QStringList all = position + velocity + torque;
  if (all.isEmpty()) {
    limitsStatus_->setText(tr("Within the URDF's limits"));
    limitsStatus_->setStyleSheet(QStringLiteral("color: #206020;"));
    limitsStatus_->setToolTip(
        tr("The motion stays inside every joint's range, speed limit and effort of the URDF"));
    return;
  }
  QString text = all.front();
  text[0] = text[0].toUpper();
  if (all.size() > 1) text += tr(" (+%1 more)").arg(all.size() - 1);
  limitsStatus_->setText(text);
  limitsStatus_->setStyleSheet(QStringLiteral("color: #b00000; font-weight: bold;"));
  QString tip = tr("Outside the URDF's limits (not a motion the arm can make):\n• %1")
                    .arg(all.join(QStringLiteral("\n• ")));
  const JointConstraints& c = shown_->problem.constraints;
  if ((c.jointPosition && !position.isEmpty()) || (c.jointVelocity && !velocity.isEmpty()))
    tip +=
        tr("\nThe indirect solver reports joint ranges and speed limits but does not enforce them; "
           "Run ▸ Compute direct limit does.");
  limitsStatus_->setToolTip(tip);
}
QString MainWindow::errorText() const {
  return errorFrame_->isVisible() || !errorBar_->text().isEmpty() ? errorBar_->text() : QString();
}

void MainWindow::updateTitle() {
  const QString name = session_.embedded ? tr("default (paper's two-link arm)")
                                         : QString::fromStdString(session_.project.sourceFile.empty()
                                                                      ? session_.project.urdfPath
                                                                      : session_.project.sourceFile);
  // [*]: Qt shows the modified mark there while isWindowModified().
  setWindowTitle(tr("Payload Studio %1 — %2[*]").arg(QString::fromLatin1(versionString()), name));
  setWindowModified(modified_);
}

void MainWindow::setModified(bool modified) {
  if (modified_ == modified) return;
  modified_ = modified;
  setWindowModified(modified_);
}

}  // namespace payload::app
