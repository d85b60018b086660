// The maximum-payload search as the window runs it, and the CSV export, each against an
// independent expectation (core's own search and solve, and payload-cli's output).
#include "StudioTestSupport.hpp"
#include "app/ProjectSession.hpp"

#include "core/direct/DirectSeed.hpp"
#include "core/io/ProjectOptions.hpp"
#include "core/io/TrajectoryCsv.hpp"
#include "core/ocp/MaxPayloadSearch.hpp"
#include "widgets/ParameterPanel.hpp"
#include "widgets/SolverController.hpp"
#include "widgets/TorquePlot.hpp"
#include "widgets/ValueControls.hpp"

#include <qwt_plot_curve.h>
#include <qwt_text.h>

#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QProcess>
#include <QPushButton>
#include <QRegularExpression>
#include <QTemporaryDir>

#include <algorithm>

using namespace payload;

namespace {

#ifndef PAYLOAD_TIME_FACTOR
#define PAYLOAD_TIME_FACTOR 1
#endif
constexpr qint64 kTimeFactor = PAYLOAD_TIME_FACTOR;  // a sanitizer's slowdown, 1 otherwise

std::string readAll(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return {};
  return f.readAll().toStdString();
}
}  // namespace

class StudioSearchTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { QCoreApplication::setOrganizationName(QStringLiteral("payload-studio-tests")); }

  void findMaxPayloadShowsPapersValue() {
    app::MainWindow window;
    window.setLiveMaxPayload(false);
    window.show();
    QVERIFY(test::waitForSolution(window));
    QSignalSpy finished(&window, &app::MainWindow::searchFinished);
    QSignalSpy accepted(window.controller(), &widgets::SolverController::searchAccepted);
    window.panel()->findMaxButton()->click();
    QVERIFY(finished.wait(30000));
    const auto result = finished.takeLast().at(1).value<widgets::SearchResultPtr>();
    QCOMPARE(QString::fromStdString(result->status), QStringLiteral("found"));

    // The label as the user reads it.
    const QString text = window.panel()->maxPayloadLabel()->text();
    const QRegularExpressionMatch m = QRegularExpression(QStringLiteral("mp_max = ([0-9.]+) kg")).match(text);
    QVERIFY2(m.hasMatch(), qPrintable(text));
    const double onScreen = m.captured(1).toDouble();
    QVERIFY2(std::abs(onScreen - 5.53) <= 0.03, qPrintable(text));  // the paper's case (README: 5.53125 kg)
    QVERIFY(!text.contains(QStringLiteral("stale")));

    // The accepted payloads appeared as overlays on the torque plot while the search ran
    // (redrawn at most every 50 ms; the last redraw when it ended): at most
    // kSearchOverlaysShown of them, evenly spread, the highest (mp_max) always.
    QVERIFY(accepted.count() >= 5);
    int overlays = 0;
    bool last = false;
    for (QwtPlotCurve* c : window.torquePlot()->curves())
      if (QRegularExpression(QStringLiteral("^search mp = [0-9.]+ kg$"))
              .match(c->title().text())
              .hasMatch()) {
        ++overlays;
        last = last || c->title().text().contains(QString::number(result->mpMax, 'f', 3));
      }
    const int drawn =
        std::min(static_cast<int>(result->accepted.size()), app::MainWindow::kSearchOverlaysShown);
    QCOMPARE(overlays, 2 * drawn);  // U1 and U2 of each drawn accepted payload
    QVERIFY(last);

    // Core's own search of the same project agrees with what the window shows.
    PayloadSearchOptions o;
    o.solve = test::paperOptions();
    const PayloadSearchResult core = findMaxPayload(test::paperProblem(), o);
    QCOMPARE(QString::number(core.mpMax, 'f', 2), m.captured(1));
  }

  void liveMaxPayloadIsRecomputedAfterChanges() {
    app::MainWindow window;
    window.show();
    QVERIFY(test::waitForSolution(window));
    QLabel* label = window.panel()->maxPayloadLabel();
    QTRY_VERIFY_WITH_TIMEOUT(label->text().startsWith(QStringLiteral("mp_max = ")) &&
                                 !label->text().contains(QStringLiteral("stale")),
                             20000);
    const QString first = label->text();
    // A longer travel time lets the arm carry more (torque bounds are met more easily).
    window.panel()->tf()->spinBox()->setValue(1.3);
    QTRY_VERIFY_WITH_TIMEOUT(label->text().contains(QStringLiteral("stale")), 5000);
    QTRY_VERIFY_WITH_TIMEOUT(!label->text().contains(QStringLiteral("stale")) && label->text() != first,
                             30000);
    const double before = first.section(QLatin1Char(' '), 2, 2).toDouble();
    const double after = label->text().section(QLatin1Char(' '), 2, 2).toDouble();
    QVERIFY2(after > before, qPrintable(first + QStringLiteral(" → ") + label->text()));
  }

  void theBoxTakesTheLiveSearchAfterItFinishes() {
    // After a change the live search runs alone and the box's figure for the project's
    // formulation is that search itself (its very solutions, not a second search), the other
    // two computed after it. Independent expectation: core's own search of the same settings.
    app::MainWindow window;
    window.show();
    QVERIFY(test::waitForSolution(window));
    QSignalSpy truths(&window, &app::MainWindow::payloadTruthShown);
    QVERIFY(truths.wait(120000 * kTimeFactor));  // the figures of the opening project
    QSignalSpy finished(&window, &app::MainWindow::searchFinished);
    truths.clear();
    window.panel()->tf()->spinBox()->setValue(1.2);
    QVERIFY(truths.wait(120000 * kTimeFactor));
    widgets::SearchResultPtr live;
    for (const QList<QVariant>& f : finished)
      if (f.at(0).value<widgets::SearchKind>() == widgets::SearchKind::Live)
        live = f.at(1).value<widgets::SearchResultPtr>();
    QVERIFY(live && live->found);
    const widgets::TruthPtr truth = truths.takeLast().at(0).value<widgets::TruthPtr>();
    QVERIFY(truth);
    const Project project = window.currentProject();
    const PayloadSearchResult& shown =
        project.solver.costates == CostateFormulation::Exact ? truth->exact : truth->paper;
    QVERIFY(!shown.runs.empty() && !live->runs.empty());
    QCOMPARE(shown.runs.back().get(), live->runs.back().get());  // the same solution object
    QCOMPARE(shown.mpMax, live->mpMax);

    PayloadSearchOptions options = payloadSearchOptionsFrom(project.solver);
    direct::useDirectSeed(options);
    const OptimalControlProblem problem = live->runs.front()->problem;  // the task at tf = 1.2 s
    QCOMPARE(problem.tf, 1.2);
    const PayloadSearchResult core = findMaxPayload(problem, options);
    QCOMPARE(core.mpMax, live->mpMax);
    QCOMPARE(core.solves, live->solves);
  }

  void cancelStopsSearchWithin100ms() {
    app::MainWindow window;
    window.setLiveMaxPayload(false);
    window.show();
    QVERIFY(test::waitForSolution(window));
    // The paper's search ends in a few tens of ms, sooner than a cancel sent after its first
    // accepted payload arrives: search in 5 g steps instead (over a thousand solves, about a
    // second), so that the cancel lands mid-search.
    app::ProjectSession slow = app::loadEmbeddedDefault();
    slow.project.solver.search.step = 0.005;             // kg
    slow.project.solver.search.accuracy = 0.001;  // kg
    window.adoptSession(std::move(slow));
    QVERIFY(test::waitForSolution(window));
    QSignalSpy accepted(window.controller(), &widgets::SolverController::searchAccepted);
    QElapsedTimer clock;
    qint64 stoppedAfter = -1;
    connect(window.controller(), &widgets::SolverController::searchFinished, this,
            [&](quint64, widgets::SearchKind, widgets::SearchResultPtr r) {
              if (clock.isValid() && stoppedAfter < 0 && r->status == "cancelled")
                stoppedAfter = clock.elapsed();
            });
    window.findMaxPayload();
    QVERIFY(accepted.wait(20000));  // the search is under way
    clock.start();
    window.cancelSearch();
    // Wait 5 s (times the factor, within ctest's 120 s timeout of the executable) for the stop.
    constexpr int kStopWait = static_cast<int>(std::min<qint64>(5000 * kTimeFactor, 60000));  // ms
    QTRY_VERIFY_WITH_TIMEOUT(stoppedAfter >= 0, kStopWait);
    qInfo("cancel → finished signal: %lld ms", stoppedAfter);
    // 100 ms, times the sanitizer's slowdown factor (1 in a normal build; tests/widgets/CMakeLists.txt).
    constexpr qint64 kBound = 100 * kTimeFactor;  // ms
    QVERIFY2(
        stoppedAfter <= kBound,
        qPrintable(QStringLiteral("stopped %1 ms after cancel (bound %2 ms)").arg(stoppedAfter).arg(kBound)));
    QVERIFY(window.panel()->findMaxButton()->isEnabled());
  }

  void savedProjectReopens() {
    QTemporaryDir dir;
    app::MainWindow window;
    window.setLiveMaxPayload(false);
    QVERIFY(test::waitForSolution(window));
    window.panel()->mp()->spinBox()->setValue(3.5);
    QTRY_VERIFY_WITH_TIMEOUT(window.currentResult()->problem.mp == 3.5, 20000);
    const QString path = dir.filePath(QStringLiteral("saved.json"));
    QVERIFY(window.saveProjectTo(path));
    // The saved file is a project core reads back, URDF beside it, with the edited payload.
    const Project p = loadProjectFile(path.toStdString());
    QCOMPARE(p.mp, 3.5);
    app::MainWindow second;
    second.setLiveMaxPayload(false);
    QVERIFY(second.openProject(path));
    const widgets::ResultPtr r = test::waitForSolution(second);
    QVERIFY(r && r->converged());
    QCOMPARE(r->problem.mp, 3.5);
  }

  // Last: its QProcess child is started from this multi-threaded process, and under TSan
  // (which shares its thread state with a child started that way) the UI thread goes
  // unchecked after that fork (docs/reliability.md, die_after_fork).
  void csvExportEqualsCoreAndCli() {
    QTemporaryDir dir;
    app::MainWindow window;
    window.setLiveMaxPayload(false);
    QVERIFY(test::waitForSolution(window));
    const QString gui = dir.filePath(QStringLiteral("gui.csv"));
    QVERIFY(window.exportCsv(gui));
    const std::string exported = readAll(gui);
    QVERIFY(exported.size() > 1000);

    const OcpResult expected = solveOcp(test::paperProblem(), test::paperOptions());
    QVERIFY(exported == trajectoryCsv(expected, widgets::kPlotSamples));

    const QString cli = dir.filePath(QStringLiteral("cli.csv"));
    QProcess process;
    process.start(
        QStringLiteral(PAYLOAD_CLI),
        {QStringLiteral("solve"), QString::fromStdString(test::sourcePath("models/twolink/twolink.json")),
         QStringLiteral("--csv"), cli});
    QVERIFY(process.waitForFinished(30000));
    QCOMPARE(process.exitCode(), 0);
    QVERIFY2(readAll(cli) == exported, "payload-cli solve --csv differs from the window's export");
  }
};

QTEST_MAIN(StudioSearchTest)
#include "test_studio_search.moc"
