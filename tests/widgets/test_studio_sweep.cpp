// The trade-off explorer dock and the direct-limit overlay, offscreen: a sweep of W2 from the
// panel gives core's own maximum payloads for the same values (findMaxPayload run here
// directly), the window keeps handling events while it runs, Cancel stops a sweep, a click
// on a point loads that run into the main plots, and Compute direct limit pins core's limit.

#include "StudioTestSupport.hpp"

#include "core/direct/DirectLimit.hpp"
#include "core/io/ProjectOptions.hpp"
#include "core/ocp/MaxPayloadSearch.hpp"
#include "widgets/SweepPanel.hpp"
#include "widgets/SweepPlot.hpp"

#include <qwt_scale_div.h>
#include "widgets/SweepRunner.hpp"

#include <QDockWidget>
#include <QElapsedTimer>
#include <QListWidget>
#include <QPushButton>
#include <QTimer>

#include <qwt_plot_canvas.h>

#include <algorithm>
#include <cmath>

using namespace payload;

class StudioSweepTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { QCoreApplication::setOrganizationName(QStringLiteral("payload-studio-tests")); }

  void valuesAreLinearOrLog() {
    const auto lin = widgets::sweepValues(0.0, 1.0, 5, widgets::Spacing::Linear);
    QCOMPARE(lin.size(), size_t(5));
    QCOMPARE(lin[2], 0.5);
    const auto log = widgets::sweepValues(0.001, 0.1, 3, widgets::Spacing::Log);
    QVERIFY(std::abs(log[1] - 0.01) < 1e-15);
    QCOMPARE(log[2], 0.1);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, widgets::sweepValues(0.0, 1.0, 3, widgets::Spacing::Log));
    QVERIFY(!widgets::limitDependsOn("weights.W2"));
    QVERIFY(widgets::limitDependsOn("task.tf"));
  }

  void sweepFromThePanelMatchesCoreAndAClickLoadsTheRun() {
    app::MainWindow window;
    window.setLiveMaxPayload(false);
    window.show();
    QVERIFY(window.openProject(QString::fromStdString(test::sourcePath("models/twolink/twolink.json"))));
    QVERIFY(test::waitForSolution(window));
    widgets::SweepPanel* panel = window.sweepPanel();
    QVERIFY(panel);
    window.sweepDock()->show();
    panel->setKey(QStringLiteral("weights.W2"));
    panel->setRange(0.001, 0.1, 3, widgets::Spacing::Log);  // W2 = 0.001, 0.01, 0.1
    panel->setFormulations(true, false);
    panel->setLimitEnabled(true);
    panel->setThreads(2);

    // The event loop keeps turning while the sweep runs: the largest gap between 20 ms ticks.
    QElapsedTimer clock;
    qint64 last = 0, worstGap = 0;
    QTimer tick;
    tick.setInterval(20);
    connect(&tick, &QTimer::timeout, [&] {
      const qint64 now = clock.elapsed();
      worstGap = std::max(worstGap, now - last);
      last = now;
    });
    QSignalSpy finished(panel, &widgets::SweepPanel::sweepFinished);
    clock.start();
    tick.start();
    QVERIFY(panel->run());
    QVERIFY(panel->running());
    QVERIFY(!panel->runButton()->isEnabled());
    QVERIFY(finished.wait(240000));
    tick.stop();
    QCOMPARE(finished.takeFirst().at(0).toBool(), false);
    const qint64 sweepMs = clock.elapsed();
    qInfo("sweep of 3 points took %lld ms; largest event-loop gap %lld ms", sweepMs, worstGap);
    QVERIFY2(worstGap < 1500, qPrintable(QStringLiteral("UI thread blocked for %1 ms").arg(worstGap)));

    // Core's own search for the same values (payload-cli sweep runs the same).
    const std::vector<double> values = {0.001, 0.01, 0.1};
    QCOMPARE(panel->points().size(), values.size());
    const PayloadSearchOptions options =
        payloadSearchOptionsFrom(loadProjectFile(test::sourcePath("models/twolink/twolink.json")).solver);
    for (size_t k = 0; k < values.size(); ++k) {
      const auto& point = panel->points()[k];
      QVERIFY(point);
      QVERIFY(std::abs(point->value - values[k]) < 1e-15);
      char set[64];
      std::snprintf(set, sizeof set, "weights.W2=%.17g", values[k]);
      const PayloadSearchResult core = findMaxPayload(test::paperProblem({set}), options);
      QVERIFY(core.found);
      QVERIFY2(point->outcome.mpMax == core.mpMax,
               qPrintable(QStringLiteral("W2 = %1: panel %2 kg, core %3 kg")
                              .arg(values[k])
                              .arg(point->outcome.mpMax, 0, 'g', 17)
                              .arg(core.mpMax, 0, 'g', 17)));
    }
    QCOMPARE(panel->plot()->curvePoints(CostateFormulation::Paper), 3);
    QCOMPARE(panel->plot()->curvePoints(CostateFormulation::Exact), 0);
    // W2 does not enter the limit: one line, no per-value curve, above every mp_max.
    QCOMPARE(panel->plot()->limitPoints(), 0);
    const double line = panel->plot()->limitLine();
    // The line is core's direct limit for this task (the sweep computes it from its own start).
    const direct::LimitResult limit = direct::findPayloadLimit(test::paperProblem(), direct::LimitOptions{});
    QVERIFY(limit.ok);
    QVERIFY2(std::abs(line - limit.mpLimit) < 2e-3,
             qPrintable(QStringLiteral("%1 vs %2").arg(line).arg(limit.mpLimit)));
    for (const auto& p : panel->points()) QVERIFY(p->outcome.mpMax <= line + 0.01);

    // A click on the middle point (W2 = 0.01) loads that run.
    panel->plot()->replot();
    // At most 5 (+1 for a rounded end) labelled ticks on the swept axis, so their labels fit a dock.
    QVERIFY(panel->plot()->axisScaleDiv(QwtAxis::XBottom).ticks(QwtScaleDiv::MajorTick).size() <= 6);
    QCoreApplication::processEvents();
    const QPoint pixel = panel->plot()->pixelOf(1);
    QVERIFY(pixel.x() >= 0);
    QCOMPARE(panel->plot()->jobNear(pixel), 1);
    QSignalSpy shown(&window, &app::MainWindow::solutionShown);
    QTest::mouseClick(panel->plot()->canvas(), Qt::LeftButton, Qt::NoModifier, pixel);
    QTRY_VERIFY_WITH_TIMEOUT(shown.count() >= 1, 5000);
    const auto result = window.currentResult();
    QVERIFY(result);
    QCOMPARE(result->problem.mp, panel->points()[1]->outcome.mpMax);
    QVERIFY(std::abs(result->problem.W2(0, 0) - 0.01) < 1e-15);
    QVERIFY(std::abs(window.currentProject().weights.W2.scalar - 0.01) < 1e-15);
    QVERIFY(window.currentTrajectory() == panel->points()[1]->trajectory);
  }

  void cancelStopsASweep() {
    app::MainWindow window;
    window.setLiveMaxPayload(false);
    QVERIFY(test::waitForSolution(window));
    widgets::SweepPanel* panel = window.sweepPanel();
    panel->setKey(QStringLiteral("weights.W2"));
    panel->setRange(0.001, 1.0, 8, widgets::Spacing::Log);
    panel->setFormulations(true, true);  // 16 points, about 10 s of solving in all
    panel->setLimitEnabled(false);
    panel->setThreads(1);
    QSignalSpy finished(panel, &widgets::SweepPanel::sweepFinished);
    QVERIFY(panel->run());
    QTest::qWait(300);
    QElapsedTimer clock;
    clock.start();
    panel->cancelButton()->click();
    QVERIFY(finished.wait(20000));
    qInfo("cancel took effect after %lld ms", clock.elapsed());
    QCOMPARE(finished.takeFirst().at(0).toBool(), true);
    int done = 0;
    for (const auto& p : panel->points()) done += p ? 1 : 0;
    QVERIFY2(done < 16, qPrintable(QString::number(done)));
    QVERIFY(!panel->running());
    QVERIFY(panel->runButton()->isEnabled());
    QVERIFY(panel->statusText().startsWith(QStringLiteral("Cancelled")));
  }

  void directLimitIsPinnedAsARun() {
    app::MainWindow window;
    window.setLiveMaxPayload(false);
    QVERIFY(window.openProject(QString::fromStdString(test::sourcePath("models/twolink/twolink.json"))));
    QVERIFY(test::waitForSolution(window));
    QSignalSpy done(&window, &app::MainWindow::directLimitFinished);
    window.computeDirectLimit();
    QVERIFY(window.directLimitRunning());
    QVERIFY(done.wait(120000));
    const auto args = done.takeFirst();
    QVERIFY(args.at(0).toBool());
    const double mp = args.at(1).toDouble();
    // Core's limit for the same task from its own inverse-dynamics start.
    direct::LimitOptions o;
    const direct::LimitResult core = direct::findPayloadLimit(test::paperProblem(), o);
    QVERIFY(core.ok);
    QVERIFY2(std::abs(mp - core.mpLimit) < 2e-3,
             qPrintable(QStringLiteral("%1 vs %2").arg(mp).arg(core.mpLimit)));
    QListWidget* runs = window.runList();
    QVERIFY(runs->count() >= 1);
    // The overlay's label names the limit the window computed.
    QVERIFY(runs->item(runs->count() - 1)->text().startsWith(QStringLiteral("direct limit mp=%1").arg(mp, 0, 'f', 3)));
  }
};

QTEST_MAIN(StudioSweepTest)
#include "test_studio_sweep.moc"
