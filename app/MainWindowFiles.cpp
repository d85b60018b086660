// MainWindow: menus and the file operations (open, save, recent files, CSV and plot export).
#include "app/MainWindow.hpp"

#include "app/AtomicExport.hpp"

#include "core/io/AtomicFile.hpp"
#include "core/io/TrajectoryCsv.hpp"
#include "core/model/UrdfLoader.hpp"
#include "widgets/MotorDialog.hpp"
#include "widgets/SolverController.hpp"
#include "widgets/TimePlot.hpp"
#include "widgets/TipLinkDialog.hpp"

#include <qwt_plot_renderer.h>

#include <QApplication>
#include <QCloseEvent>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenuBar>
#include <QMessageBox>
#include <QPainter>
#include <QPdfWriter>
#include <QRegularExpression>
#include <QScreen>
#include <QSettings>
#include <QSplitter>
#include <QStatusBar>
#include <QSvgGenerator>

namespace payload::app {

using namespace payload::widgets;

namespace {
constexpr int kMaxRecent = 8;
const char* kProjectFilter = "Payload projects (*.json);;All files (*)";

// The suffix a name filter stands for: "SVG drawing (*.svg)" → "svg".
QString suffixOfFilter(const QString& filter) {
  const int star = filter.indexOf(QStringLiteral("*."));
  if (star < 0) return {};
  QString suffix = filter.mid(star + 2);
  const int end = suffix.indexOf(QRegularExpression(QStringLiteral("[ );]")));
  return end < 0 ? suffix : suffix.left(end);
}
}  // namespace

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&Open project…"), QKeySequence::Open, this, [this] {
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Open project"), QString(), tr(kProjectFilter));
    if (!path.isEmpty()) openProject(path);
  });
  file->addAction(tr("Open &URDF…"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_U), this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open URDF"), QString(),
                                                      tr("URDF (*.urdf *.xml);;All files (*)"));
    if (!path.isEmpty()) openUrdf(path, true);
  });
  recentMenu_ = file->addMenu(tr("Open &recent"));
  updateRecentMenu();
  file->addSeparator();
  file->addAction(tr("&Save"), QKeySequence::Save, this, [this] {
    if (session_.embedded || session_.project.sourceFile.empty()) {
      const QString path = QFileDialog::getSaveFileName(this, tr("Save project as"),
                                                        QStringLiteral("project.json"), tr(kProjectFilter));
      if (!path.isEmpty()) saveProjectTo(path);
    } else {
      saveProjectTo(QString::fromStdString(session_.project.sourceFile));
    }
  });
  file->addAction(tr("Save &as…"), QKeySequence::SaveAs, this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save project as"),
                                                      QStringLiteral("project.json"), tr(kProjectFilter));
    if (!path.isEmpty()) saveProjectTo(path);
  });
  file->addSeparator();
  file->addAction(tr("&Export trajectory CSV…"), QKeySequence(Qt::CTRL | Qt::Key_E), this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Export trajectory"),
                                                      QStringLiteral("trajectory.csv"), tr("CSV (*.csv)"));
    if (!path.isEmpty()) exportCsv(path);
  });
  QMenu* exportMenu = file->addMenu(tr("Export &plots"));
  auto exportVia = [this](const QString& title, const QString& baseName, int plot) {
    QFileDialog* dialog = exportDialog(title, baseName);
    if (dialog->exec() == QDialog::Accepted && !dialog->selectedFiles().isEmpty()) {
      QSettings().setValue(QStringLiteral("export/filter"), dialog->selectedNameFilter());
      exportPlots(dialog->selectedFiles().constFirst(), plot);
    }
    dialog->deleteLater();
  };
  exportMenu->addAction(tr("Whole window…"), this, [exportVia] {
    exportVia(tr("Export window"), QStringLiteral("payload-studio"), -1);
  });
  // plots()' order.
  const QStringList names = {tr("Payload path"), tr("Torques"),         tr("Velocities"),
                             tr("Costates"),     tr("Switching and H"), tr("Joint angles")};
  for (int i = 0; i < names.size(); ++i)
    exportMenu->addAction(names[i] + QStringLiteral("…"), this,
                          [exportVia, i] { exportVia(tr("Export plot"), QStringLiteral("plot"), i); });
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

  QMenu* run = menuBar()->addMenu(tr("&Run"));
  run->addAction(tr("&Solve now"), QKeySequence::Refresh, this, &MainWindow::solveNow);
  run->addAction(tr("Find &maximum payload"), QKeySequence(Qt::CTRL | Qt::Key_M), this,
                 &MainWindow::findMaxPayload);
  run->addAction(tr("&Cancel search"), QKeySequence(Qt::Key_Escape), this, &MainWindow::cancelSearch);
  QAction* live = run->addAction(tr("&Live maximum payload"));
  live->setCheckable(true);
  live->setChecked(true);
  connect(live, &QAction::toggled, this, &MainWindow::setLiveMaxPayload);
  run->addSeparator();
  run->addAction(tr("&Pin current run"), QKeySequence(Qt::CTRL | Qt::Key_P), this,
                 &MainWindow::pinCurrentRun);
  run->addAction(tr("C&lear overlays"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_L), this,
                 &MainWindow::clearOverlays);

  buildSweepUi(run);
  buildMapUi();

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About"), this, [this] {
    QMessageBox::about(
        this, tr("About Payload Studio"),
        tr("<b>Payload Studio</b><br>Maximum payload of robot arms between two configurations by the "
           "indirect optimal-control method of Korayem &amp; Nikoobin (2009).<br><br>Left drag on a plot: "
           "zoom; "
           "right click: zoom out; middle drag: pan; legend items toggle curves."));
  });
}

QFileDialog* MainWindow::exportDialog(const QString& title, const QString& baseName) {
  const QStringList filters = {tr("PNG image (*.png)"), tr("SVG drawing (*.svg)"),
                               tr("PDF document (*.pdf)")};
  auto* dialog = new QFileDialog(this, title);
  dialog->setAcceptMode(QFileDialog::AcceptSave);
  dialog->setNameFilters(filters);
  // The filter last used, and a default name with its suffix.
  QString filter = QSettings().value(QStringLiteral("export/filter")).toString();
  if (!filters.contains(filter)) filter = filters.front();
  dialog->selectNameFilter(filter);
  dialog->setDefaultSuffix(suffixOfFilter(filter));
  dialog->selectFile(baseName + QLatin1Char('.') + suffixOfFilter(filter));
  connect(dialog, &QFileDialog::filterSelected, dialog, [dialog, baseName](const QString& chosen) {
    // Another type chosen: the name typed so far, with that type's suffix.
    const QString suffix = suffixOfFilter(chosen);
    QString name = baseName;
    if (!dialog->selectedFiles().isEmpty()) {
      const QFileInfo typed(dialog->selectedFiles().constFirst());
      if (!typed.completeBaseName().isEmpty() && !typed.isDir()) name = typed.completeBaseName();
    }
    dialog->setDefaultSuffix(suffix);
    dialog->selectFile(name + QLatin1Char('.') + suffix);
  });
  return dialog;
}

bool MainWindow::confirmUnsavedChanges(const QString& before) {
  if (!modified_) return true;
  const QString name =
      session_.embedded ? tr("The default project")
      : session_.project.sourceFile.empty()
          ? tr("The project made from %1").arg(QString::fromStdString(session_.project.urdfPath))
          : QString::fromStdString(session_.project.sourceFile);
  const QString question = tr("%1 has unsaved changes. Save them before %2?")
                               .arg(name, before.isEmpty() ? tr("opening another") : before);
  UnsavedAnswer answer = UnsavedAnswer::Cancel;
  if (unsavedPrompt_) {
    answer = unsavedPrompt_(question);
  } else {
    const QByteArray env = qgetenv("PAYLOAD_UNSAVED_CHOICE").toLower();
    if (env == "save") {
      answer = UnsavedAnswer::Save;
    } else if (env == "discard") {
      answer = UnsavedAnswer::Discard;
    } else if (env == "cancel") {
      answer = UnsavedAnswer::Cancel;
    } else {
      const auto button = QMessageBox::warning(this, tr("Unsaved changes"), question,
                                               QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel,
                                               QMessageBox::Save);
      answer = button == QMessageBox::Save      ? UnsavedAnswer::Save
               : button == QMessageBox::Discard ? UnsavedAnswer::Discard
                                                : UnsavedAnswer::Cancel;
    }
  }
  if (answer == UnsavedAnswer::Discard) return true;
  if (answer == UnsavedAnswer::Cancel) return false;
  QString path = session_.embedded ? QString() : QString::fromStdString(session_.project.sourceFile);
  if (path.isEmpty())
    path = QFileDialog::getSaveFileName(this, tr("Save project as"), QStringLiteral("project.json"),
                                        tr(kProjectFilter));
  return !path.isEmpty() && saveProjectTo(path);
}

bool MainWindow::openProject(const QString& path) {
  if (!confirmUnsavedChanges()) return false;
  try {
    setSession(loadProjectSession(path.toStdString()));
  } catch (const std::exception& e) {
    showError(tr("Could not open %1: %2").arg(path, QString::fromUtf8(e.what())));
    return false;
  }
  clearError();
  addRecent(path);
  return true;
}

bool MainWindow::openUrdf(const QString& path, bool askForMotors, const QString& tipLink) {
  if (!confirmUnsavedChanges()) return false;
  try {
    QString tip = tipLink;
    if (tip.isEmpty()) {
      const std::vector<LeafLink> leaves =
          urdfLeafLinks(readUrdfText(path.toStdString()), path.toStdString());
      if (leaves.size() > 1) {
        std::optional<QString> chosen;
        if (tipChooser_) {
          chosen = tipChooser_(leaves, path);
        } else {
          TipLinkDialog dialog(leaves, QFileInfo(path).fileName(), this);
          if (dialog.exec() == QDialog::Accepted) chosen = dialog.tipLink();
        }
        if (!chosen) return false;  // cancelled: the session stays as it was
        tip = *chosen;
      }
    }
    const RobotModel model = loadUrdfForMotors(path.toStdString(), tip.toStdString());
    std::map<std::string, MotorEntry> motors;
    for (const Joint& j : model.joints) motors[j.name] = MotorDialog::fromUrdf(j);
    if (askForMotors) {
      MotorDialog dialog(model, this);
      if (dialog.exec() != QDialog::Accepted) return false;
      motors = dialog.motors();
    }
    setSession(sessionForUrdf(path.toStdString(), motors, project_, tip.toStdString()));
  } catch (const std::exception& e) {
    showError(tr("Could not open URDF %1: %2").arg(path, QString::fromUtf8(e.what())));
    return false;
  }
  clearError();
  return true;
}

bool MainWindow::saveProjectTo(const QString& path) {
  try {
    const Project saved = saveProjectSession(session_, project_, path.toStdString());
    session_.project = saved;
    session_.embedded = false;
    project_ = saved;
  } catch (const std::exception& e) {
    showError(tr("Could not save %1: %2").arg(path, QString::fromUtf8(e.what())));
    return false;
  }
  addRecent(path);
  modified_ = false;
  updateTitle();
  statusBar()->showMessage(tr("Saved %1").arg(path), 5000);
  emit projectSaved(path);
  return true;
}

bool MainWindow::exportCsv(const QString& path) {
  if (!shown_) {
    showError(tr("No solution to export yet."));
    return false;
  }
  try {
    writeFileAtomically(path.toStdString(), trajectoryCsv(*shown_, kPlotSamples));
  } catch (const std::exception& e) {
    showError(tr("Could not export %1: %2").arg(path, QString::fromUtf8(e.what())));
    return false;
  }
  statusBar()->showMessage(tr("Wrote %1 (%2 samples)%3")
                               .arg(path)
                               .arg(kPlotSamples)
                               .arg(stale_ ? tr(", the last good (stale) solution") : QString()),
                           5000);
  return true;
}

bool MainWindow::exportPlots(const QString& path, int plot) {
  const QString suffix = QFileInfo(path).suffix().toLower();
  if (suffix != "png" && suffix != "svg" && suffix != "pdf") {
    showError(tr("Export plots: the file name must end in .png, .svg or .pdf (got '%1')").arg(path));
    return false;
  }
  // Rendered to a temporary file beside the target, then renamed over it (atomic).
  const QString out = temporaryBeside(path);
  bool ok = true;
  if (plot >= 0) {
    const auto all = plots();
    if (plot >= static_cast<int>(all.size())) return false;
    QwtPlotRenderer renderer;
    renderer.setDiscardFlag(QwtPlotRenderer::DiscardBackground, false);
    renderer.renderDocument(all[static_cast<size_t>(plot)], out, suffix, QSizeF(200, 140), 150);
    ok = QFileInfo::exists(out);
  } else if (suffix == "png") {
    ok = grab().save(out, "PNG");
  } else if (suffix == "svg") {
    QSvgGenerator svg;
    svg.setFileName(out);
    svg.setSize(size());
    svg.setViewBox(rect());
    svg.setTitle(windowTitle());
    QPainter painter(&svg);
    render(&painter);
  } else {
    QPdfWriter pdf(out);
    pdf.setPageSize(QPageSize(QSizeF(size()) * 0.3, QPageSize::Millimeter));
    pdf.setResolution(96);
    QPainter painter(&pdf);
    const double scale =
        std::min(painter.device()->width() / double(width()), painter.device()->height() / double(height()));
    painter.scale(scale, scale);
    render(&painter);
  }
  QString why;
  if (ok)
    ok = replaceWithTemporary(out, path, &why);
  else
    QFile::remove(out);
  if (!ok)
    showError(why.isEmpty() ? tr("Could not export %1").arg(path) : why);
  else
    statusBar()->showMessage(tr("Wrote %1").arg(path), 5000);
  return ok;
}

void MainWindow::addRecent(const QString& path) {
  QSettings settings;
  QStringList recent = settings.value(QStringLiteral("recentFiles")).toStringList();
  const QString absolute = QFileInfo(path).absoluteFilePath();
  recent.removeAll(absolute);
  recent.prepend(absolute);
  while (recent.size() > kMaxRecent) recent.removeLast();
  settings.setValue(QStringLiteral("recentFiles"), recent);
  updateRecentMenu();
}

void MainWindow::updateRecentMenu() {
  if (!recentMenu_) return;
  recentMenu_->clear();
  const QStringList recent = QSettings().value(QStringLiteral("recentFiles")).toStringList();
  for (const QString& path : recent) recentMenu_->addAction(path, this, [this, path] { openProject(path); });
  recentMenu_->setEnabled(!recent.isEmpty());
}

void MainWindow::closeEvent(QCloseEvent* event) {
  // File ▸ Quit and the window's close button: unsaved edits are asked about first.
  if (!confirmUnsavedChanges(tr("quitting"))) {
    event->ignore();
    return;
  }
  controller_->cancelSolve();
  controller_->cancelSearch();
  QSettings settings;
  // Remembered for screens of this size only: another screen gets its own (or the default).
  const QScreen* s = screen();
  if (!s || fittedGeometry(frameGeometry(), s->availableGeometry()) == frameGeometry())
    settings.setValue(geometryKey(), saveGeometry());
  settings.setValue(QStringLiteral("window/state"), saveState());
  settings.setValue(QStringLiteral("window/mainSplitter"), mainSplitter_->saveState());
  settings.setValue(QStringLiteral("window/plotSplitter"), plotSplitter_->saveState());
  event->accept();
}

}  // namespace payload::app
