// The payload-map dock, offscreen, on a 3×3 grid of the two-link arm: its values are core's
// mapCells + runPayloadMap on the same grid (run here directly), unreachable cells are the
// ones beyond the arm's reach (closed form: |p| > l1 + l2 = 2 m), its CSV is payload-cli
// map's, a click on a cell puts the goal where forward kinematics lands the payload point on
// the cell's centre, Cancel stops a map within a bounded time (and the dock then maps with
// the direct limit as payload-cli map --limit does), and another project or task cancels it.

#include "StudioTestSupport.hpp"

#include "core/model/PlanarInverseKinematics.hpp"
#include "core/ocp/MaxPayloadSearch.hpp"
#include "core/ocp/PayloadMap.hpp"
#include "widgets/PayloadMapPanel.hpp"
#include "widgets/PayloadMapPlot.hpp"

#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QProgressBar>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTimer>

#include <qwt_plot_canvas.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

using namespace payload;

namespace {

#ifndef PAYLOAD_TIME_FACTOR
#define PAYLOAD_TIME_FACTOR 1
#endif
constexpr qint64 kTimeFactor = PAYLOAD_TIME_FACTOR;  // a sanitizer's slowdown, 1 otherwise

const QString kTwoLink = QString::fromStdString(payload::test::sourcePath("models/twolink/twolink.json"));

// The CSV's lines split into fields, the wall-time column (time_s, 11th) blanked: it is not
// part of the result.
std::vector<std::vector<std::string>> csvWithoutTimes(const std::string& text) {
  std::vector<std::vector<std::string>> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    std::stringstream s(line);
    std::string field;
    while (std::getline(s, field, ',')) f.push_back(field);
    if (!line.empty() && line.back() == ',') f.push_back("");
    if (f.size() > 10 && out.size() > 0) f[10].clear();
    out.push_back(f);
  }
  return out;
}

std::string readAll(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return {};
  return f.readAll().toStdString();
}

}  // namespace

class StudioMapTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { QCoreApplication::setOrganizationName(QStringLiteral("payload-studio-tests")); }

  void mapFromTheDockIsCoresAndAClickLoadsTheCell() {
    app::MainWindow window;
    window.setLiveMaxPayload(false);
    window.show();
    QVERIFY(window.openProject(kTwoLink));
    QVERIFY(test::waitForSolution(window));
    window.mapDock()->show();
    widgets::PayloadMapPanel* panel = window.mapPanel();
    QVERIFY(panel->planar());
    panel->setPlanarRange(0.5, 2.5, -0.5, 0.5);  // x = 0.5, 1.5, 2.5 m; z = −0.5, 0, 0.5 m
    panel->setCells(3, 3);
    panel->setThreads(2);
    panel->setContourLevel(10.0);

    std::vector<int> progress;
    connect(panel->progressBar(), &QProgressBar::valueChanged, [&](int v) { progress.push_back(v); });
    // The event loop keeps turning while the map runs: the largest gap between 20 ms ticks.
    QElapsedTimer clock;
    qint64 last = 0, worstGap = 0;
    QTimer tick;
    tick.setInterval(20);
    connect(&tick, &QTimer::timeout, [&] {
      const qint64 now = clock.elapsed();
      worstGap = std::max(worstGap, now - last);
      last = now;
    });
    QSignalSpy finished(panel, &widgets::PayloadMapPanel::mapFinished);
    QTest::qWait(200);  // the dock's first layout and paint, before the clock starts
    clock.start();
    tick.start();
    QVERIFY(panel->run());
    QVERIFY(panel->running());
    QVERIFY(!panel->runButton()->isEnabled());
    QVERIFY(finished.wait(60000 * kTimeFactor));
    tick.stop();
    QCOMPARE(finished.takeFirst().at(0).toBool(), false);
    qInfo("3x3 map took %lld ms; largest event-loop gap %lld ms", clock.elapsed(), worstGap);
    QVERIFY2(worstGap < 1500 * kTimeFactor, qPrintable(QStringLiteral("UI thread blocked for %1 ms").arg(worstGap)));
    // The cells arrived one by one: the bar passed through intermediate counts.
    QVERIFY2(progress.size() >= 3 && progress.back() == 9, qPrintable(QString::number(progress.size())));

    // Core's map of the same grid, serial (the numbers do not depend on the thread count).
    const LoadedProblem loaded = loadProblemFile(kTwoLink.toStdString());
    const OptimalControlProblem& problem = loaded.problem;
    const RobotModel& model = *problem.model;
    const std::optional<PlanarArm> arm = planarArmOf(model);
    QVERIFY(arm);
    MapGrid grid = planarGridFrame(*arm, payloadPointAt(model, problem.q0));
    grid.a0 = 0.5, grid.a1 = 2.5, grid.b0 = -0.5, grid.b1 = 0.5;
    grid.nx = grid.nz = 3;
    const std::vector<MapCell> cells = mapCells(problem, grid, MapOptions{});
    MapRunOptions serial;
    serial.threads = 1;
    const std::vector<MapCellOutcome> core =
        runPayloadMap(problem, cells, MapVary::Goal, payloadSearchOptionsFrom(loaded.project.solver), serial);
    QCOMPARE(panel->results().size(), cells.size());
    widgets::PayloadMapPlot* plot = panel->plot();
    int unreachable = 0;
    for (size_t i = 0; i < cells.size(); ++i) {
      const auto& r = panel->results()[i];
      QVERIFY(r);
      const int index = static_cast<int>(i);
      // Beyond l1 + l2 = 2 m from the shoulder (at the origin) no configuration exists.
      const bool beyond = std::hypot(cells[i].point.x(), cells[i].point.z()) > 2.0;
      QCOMPARE(r->cell.reachable, !beyond);
      QCOMPARE(plot->mark(index) == widgets::PayloadMapPlot::Mark::Unreachable, beyond);
      unreachable += beyond ? 1 : 0;
      QCOMPARE(r->outcome.found, core[i].found);
      QCOMPARE(r->outcome.status, core[i].status);
      QCOMPARE(r->outcome.searchEnd, core[i].searchEnd);
      QVERIFY2(r->outcome.mpMax == core[i].mpMax, qPrintable(QStringLiteral("cell %1: dock %2 kg, core %3 kg")
                                                                  .arg(index)
                                                                  .arg(r->outcome.mpMax, 0, 'g', 17)
                                                                  .arg(core[i].mpMax, 0, 'g', 17)));
      if (!beyond) {
        QVERIFY(core[i].found);
        QCOMPARE(plot->value(index), core[i].mpMax);
        QVERIFY(plot->mark(index) != widgets::PayloadMapPlot::Mark::Pending);
      } else {
        QVERIFY(std::isnan(plot->value(index)));
      }
    }
    QCOMPARE(unreachable, 3);  // the column x = 2.5 m
    // The colour bar reaches the largest mp_max.
    double top = 0.0;
    for (const auto& o : core) top = std::max(top, o.found ? o.mpMax : 0.0);
    QCOMPARE(plot->colourMax(), top);
    QCOMPARE(plot->contourLevel(), 10.0);
    // The 10 kg line crosses the row z = −0.5 m between the cells x = 0.5 and 1.5 m where the
    // linear interpolation of their mp_max is 10 kg (the bilinear surface is linear there, and
    // constant in z from there to the map's edge at z = −0.75 m).
    const double crossing = 0.5 + (core[0].mpMax - 10.0) / (core[0].mpMax - core[1].mpMax);  // m
    const QPolygonF segments = plot->contourSegments(400);
    QVERIFY(!segments.isEmpty());
    double nearest = 1e9;
    for (const QPointF& p : segments)
      if (p.y() <= -0.5 + 1e-9) nearest = std::min(nearest, std::abs(p.x() - crossing));
    QVERIFY2(nearest < 0.01, qPrintable(QStringLiteral("crossing at %1 m, nearest contour point %2 m off")
                                            .arg(crossing)
                                            .arg(nearest)));
    // The column x = 0.5 m carries more than 10 kg in every row, x = 1.5 m less: the whole line
    // runs between them.
    for (int iz = 0; iz < 3; ++iz) QVERIFY(core[3 * iz].mpMax > 10.0 && core[3 * iz + 1].mpMax < 10.0);
    for (const QPointF& p : segments) QVERIFY(p.x() > 0.5 && p.x() < 1.5);

    // The tooltip of a cell names its position, mp_max and how its search ended.
    QElapsedTimer paint;
    paint.start();
    plot->replotNow();
    plot->repaint();
    qInfo("one replot and repaint of the map: %lld ms", paint.elapsed());
    QCoreApplication::processEvents();
    const QString tip = plot->toolTipAt(plot->pixelOfCell(4));
    QVERIFY2(tip.contains(QStringLiteral("x = 1.500 m, z = 0.000 m")) &&
                 tip.contains(QStringLiteral("mp_max = %1 kg").arg(core[4].mpMax, 0, 'f', 3)) &&
                 tip.contains(QStringLiteral("search_end")),
             qPrintable(tip));
    QVERIFY(plot->toolTipAt(plot->pixelOfCell(2)).contains(QStringLiteral("unreachable")));

    // The CSV is payload-cli map's, but for the wall times.
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("map.csv"));
    QVERIFY(panel->exportCsv(path));
    QProcess cli;
    cli.start(QStringLiteral(PAYLOAD_CLI), {QStringLiteral("map"), kTwoLink, QStringLiteral("--grid"),
                                            QStringLiteral("3x3"), QStringLiteral("--x"), QStringLiteral("0.5:2.5"),
                                            QStringLiteral("--z"), QStringLiteral("-0.5:0.5"),
                                            QStringLiteral("--threads"), QStringLiteral("2")});
    QVERIFY(cli.waitForFinished(60000 * kTimeFactor));
    QCOMPARE(cli.exitCode(), 0);
    const auto fromCli = csvWithoutTimes(cli.readAllStandardOutput().toStdString());
    const auto fromDock = csvWithoutTimes(readAll(path));
    QCOMPARE(fromDock.size(), size_t(10));
    QVERIFY(fromDock == fromCli);

    // A click on the centre cell (1.5, 0) m makes its configuration the goal and solves it.
    QSignalSpy shown(&window, &app::MainWindow::solutionShown);
    QTest::mouseClick(plot->canvas(), Qt::LeftButton, Qt::NoModifier, plot->pixelOfCell(4));
    QTRY_VERIFY_WITH_TIMEOUT(shown.count() >= 1, 20000 * kTimeFactor);
    const std::vector<double>& qf = window.currentProject().task.qfDegrees;
    QCOMPARE(qf.size(), size_t(2));
    Eigen::VectorXd q(2);
    for (int k = 0; k < 2; ++k) q(k) = qf[static_cast<size_t>(k)] * std::numbers::pi / 180.0;
    const Eigen::Vector3d tip3 = payloadPointAt(model, q);  // forward kinematics
    QVERIFY2((tip3 - Eigen::Vector3d(1.5, tip3.y(), 0.0)).norm() < 1e-9,
             qPrintable(QStringLiteral("payload point (%1, %2) m").arg(tip3.x(), 0, 'g', 12).arg(tip3.z(), 0, 'g', 12)));
    QCOMPARE(window.currentProject().task.q0Degrees, loaded.project.task.q0Degrees);  // the start stays
    const auto result = window.currentResult();
    QVERIFY(result);
    QVERIFY((result->problem.qf - q).norm() < 1e-12);
  }

  void cancelStopsAMapAndTheDockStaysUsable() {
    app::MainWindow window;
    window.setLiveMaxPayload(false);
    QVERIFY(test::waitForSolution(window));
    widgets::PayloadMapPanel* panel = window.mapPanel();
    panel->setCells(12, 12);  // about 90 reachable cells: tens of seconds on one thread
    panel->setThreads(1);
    QSignalSpy finished(panel, &widgets::PayloadMapPanel::mapFinished);
    QVERIFY(panel->run());
    QTest::qWait(300);
    QElapsedTimer clock;
    clock.start();
    panel->cancelButton()->click();
    QVERIFY(finished.wait(20000 * kTimeFactor));
    const qint64 ms = clock.elapsed();
    qInfo("cancel took effect after %lld ms", ms);
    // A search polls the cancel flag between Newton iterations: well under 2 s a cell.
    QVERIFY2(ms < 2000 * kTimeFactor, qPrintable(QString::number(ms)));
    QCOMPARE(finished.takeFirst().at(0).toBool(), true);
    int done = 0;
    for (const auto& r : panel->results()) done += r ? 1 : 0;
    QVERIFY2(done < 144, qPrintable(QString::number(done)));
    QVERIFY(!panel->running());
    QVERIFY(panel->runButton()->isEnabled());
    QVERIFY2(panel->statusText().startsWith(QStringLiteral("Cancelled")), qPrintable(panel->statusText()));

    // The dock runs again: a 2 × 1 map of reachable cells, with the direct limit, ends with
    // both computed, and its CSV is payload-cli map --limit's but for the wall times.
    panel->setPlanarRange(0.8, 1.2, 0.0, 0.0);
    panel->setCells(2, 1);
    panel->setThreads(2);
    panel->setLimitEnabled(true);
    QVERIFY(panel->run());
    QVERIFY(finished.wait(60000 * kTimeFactor));
    QCOMPARE(finished.takeFirst().at(0).toBool(), false);
    for (const auto& r : panel->results()) {
      QVERIFY(r && r->cell.reachable && r->outcome.found && r->hasLimit);
      // The limit is the arm's capacity: the indirect search cannot exceed it (by more than e).
      QVERIFY2(r->outcome.mpMax <= r->mpLimit + 0.01, qPrintable(QStringLiteral("%1 > %2").arg(r->outcome.mpMax).arg(r->mpLimit)));
    }
    QVERIFY(panel->plot()->toolTipAt(panel->plot()->pixelOfCell(0)).contains(QStringLiteral("mp_limit = ")));
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("limit.csv"));
    QVERIFY(panel->exportCsv(path));
    QProcess cli;
    cli.start(QStringLiteral(PAYLOAD_CLI),
              {QStringLiteral("map"), kTwoLink, QStringLiteral("--grid"), QStringLiteral("2x1"), QStringLiteral("--x"),
               QStringLiteral("0.8:1.2"), QStringLiteral("--z"), QStringLiteral("0:0"), QStringLiteral("--limit"),
               QStringLiteral("--threads"), QStringLiteral("2")});
    QVERIFY(cli.waitForFinished(60000 * kTimeFactor));
    QCOMPARE(cli.exitCode(), 0);
    const auto fromDock = csvWithoutTimes(readAll(path));
    QCOMPARE(fromDock.size(), size_t(3));
    QCOMPARE(fromDock[0].back(), std::string("limit_status"));
    QVERIFY(fromDock == csvWithoutTimes(cli.readAllStandardOutput().toStdString()));
  }

  void anotherProjectOrTaskCancelsAMap() {
    app::MainWindow window;
    window.setLiveMaxPayload(false);
    QVERIFY(test::waitForSolution(window));
    widgets::PayloadMapPanel* panel = window.mapPanel();
    panel->setCells(12, 12);
    panel->setThreads(1);
    QSignalSpy finished(panel, &widgets::PayloadMapPanel::mapFinished);

    // A change of the moving endpoint (as loading a cell makes) keeps it running; tf does not.
    QVERIFY(panel->run());
    Project p = window.currentProject();
    p.task.qfDegrees[0] += 10.0;
    panel->taskChanged(p);
    QVERIFY(panel->running());
    p.task.tf *= 1.5;
    panel->taskChanged(p);
    QVERIFY(finished.wait(20000 * kTimeFactor));
    QCOMPARE(finished.takeFirst().at(0).toBool(), true);
    QVERIFY2(panel->statusText().contains(QStringLiteral("task changed")), qPrintable(panel->statusText()));

    // Opening a project cancels a running map and clears it.
    QVERIFY(panel->run());
    QTest::qWait(200);
    QVERIFY(window.openProject(kTwoLink));
    QVERIFY(finished.wait(20000 * kTimeFactor));
    QCOMPARE(finished.takeFirst().at(0).toBool(), true);
    QVERIFY(panel->results().empty());
    QVERIFY(!panel->runInfo());
    for (int i = 0; i < panel->plot()->cells(); ++i)
      QVERIFY(panel->plot()->mark(i) == widgets::PayloadMapPlot::Mark::Pending);
  }
};

QTEST_MAIN(StudioMapTest)
#include "test_studio_map.moc"
