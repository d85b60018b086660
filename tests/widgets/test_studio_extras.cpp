// The end-effector point entry, the replay figures and the arm view's fallback, as a user
// meets them: entering (x, z) sets q0 to core's inverse kinematics and the solved path then
// starts at that point; an unreachable point is refused at the field; the replay figures on
// screen are core's replayOpenLoop of the solution on screen.
#include "StudioTestSupport.hpp"

#include "core/dynamics/DynamicsData.hpp"
#include "core/dynamics/Kinematics.hpp"
#include "core/model/PlanarInverseKinematics.hpp"
#include "core/sim/OpenLoopReplay.hpp"
#include "widgets/ArmView.hpp"
#include "widgets/ArmView3D.hpp"
#include "widgets/EndpointEntry.hpp"
#include "widgets/ParameterPanel.hpp"
#include "widgets/ReplayRunner.hpp"
#include "widgets/ValueControls.hpp"
#include "widgets/VelocityPlot.hpp"

#include <qwt_plot_curve.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>

#include <cmath>

using namespace payload;

namespace {

// Waits for a solution whose q0 is `q0` (rad) within 1e-12.
widgets::ResultPtr waitForStart(app::MainWindow& window, const Eigen::VectorXd& q0, int timeoutMs = 20000) {
  QElapsedTimer clock;
  clock.start();
  while (clock.elapsed() < timeoutMs) {
    const widgets::ResultPtr r = window.currentResult();
    if (r && r->problem.q0.size() == q0.size() && (r->problem.q0 - q0).norm() < 1e-12 && !window.isStale())
      return r;
    QTest::qWait(20);
  }
  return nullptr;
}

}  // namespace

class StudioExtrasTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { QCoreApplication::setOrganizationName(QStringLiteral("payload-studio-tests")); }

  void endpointEntrySetsQ0AndThePathStartsThere() {
    app::MainWindow window;
    window.setLiveMaxPayload(false);
    window.show();
    QVERIFY(test::waitForSolution(window));
    widgets::EndpointEntry* entry = window.panel()->endpoints();
    QVERIFY2(entry, "the two-link arm is planar: the end-effector entry must be there");
    const RobotModel& model = *window.session().model;

    // The paper's q0 = (60°, −120°) puts the payload at (1, 0) with the elbow up.
    QCOMPARE(entry->elbowChoice(widgets::EndpointEntry::Start), Elbow::Up);
    QVERIFY(std::abs(entry->xEntry(widgets::EndpointEntry::Start)->text().toDouble() - 1.0) < 1e-4);
    // Type a start point near it as a user would (elbow up, as shown).
    const Eigen::Vector2d target(1.1, 0.2);  // (x, z), m
    QLineEdit* x = entry->xEntry(widgets::EndpointEntry::Start);
    QLineEdit* z = entry->zEntry(widgets::EndpointEntry::Start);
    x->selectAll();
    QTest::keyClicks(x, QStringLiteral("1.1"));
    z->selectAll();
    QTest::keyClicks(z, QStringLiteral("0.2"));
    QTest::keyClick(z, Qt::Key_Return);

    // Independent expectation: core's IK for the same point and elbow.
    const auto arm = planarArmOf(model);
    QVERIFY(arm);
    const PlanarIkResult ik =
        planarInverseKinematics(*arm, target, Elbow::Up, window.currentResult()->problem.q0);
    QVERIFY2(ik.ok, ik.why.c_str());
    for (int i = 0; i < 2; ++i)
      QVERIFY(std::abs(window.panel()->q0(i)->value() - ik.q(i) * 180.0 / M_PI) <= 0.05 + 1e-9);

    const widgets::ResultPtr solved = waitForStart(window, ik.q);
    QVERIFY2(
        solved,
        qPrintable(QStringLiteral("no solution from the entered start point: %1; q0 = %2, %3 (want %4, %5)")
                       .arg(window.statusText())
                       .arg(window.currentResult()->problem.q0(0))
                       .arg(window.currentResult()->problem.q0(1))
                       .arg(ik.q(0))
                       .arg(ik.q(1))));
    // The solved path starts at the point: core's FK of the solution's first state.
    const Trajectory* t = window.currentTrajectory().get();
    QVERIFY(t);
    const Eigen::Vector3d start = t->payload.col(0);
    QVERIFY2(
        std::abs(start.x() - target.x()) < 1e-9 && std::abs(start.z() - target.y()) < 1e-9,
        qPrintable(
            QStringLiteral("path starts at (%1, %2)").arg(start.x(), 0, 'g', 12).arg(start.z(), 0, 'g', 12)));
    const DynamicsModel dynamics(model);
    DynamicsData<double> data(dynamics);
    forwardKinematics<double>(dynamics, data, Eigen::VectorXd(t->q.col(0)));
    QVERIFY((data.payloadPosition - start).norm() < 1e-12);

    // The other elbow: q0 becomes core's elbow-down solution of the same point, unrounded.
    QTest::keyClick(entry->elbow(widgets::EndpointEntry::Start), Qt::Key_Down);  // activated
    QCOMPARE(entry->elbowChoice(widgets::EndpointEntry::Start), Elbow::Down);
    const PlanarIkResult down = planarInverseKinematics(*arm, target, Elbow::Down, ik.q);
    QVERIFY(down.ok);
    QVERIFY(std::abs(std::remainder(down.q(1) - ik.q(1), 2 * M_PI)) > 0.1);
    const auto& q0 = window.currentProject().task.q0Degrees;
    for (int i = 0; i < 2; ++i)
      QVERIFY(std::abs(q0[static_cast<size_t>(i)] - down.q(i) * 180.0 / M_PI) < 1e-9);
  }

  void unreachablePointIsRefusedAtTheField() {
    app::MainWindow window;
    window.setLiveMaxPayload(false);
    window.show();
    QVERIFY(test::waitForSolution(window));
    widgets::EndpointEntry* entry = window.panel()->endpoints();
    QVERIFY(entry);
    const double before = window.panel()->qf(0)->value();
    QLineEdit* x = entry->xEntry(widgets::EndpointEntry::Finish);
    QLineEdit* z = entry->zEntry(widgets::EndpointEntry::Finish);
    x->selectAll();
    QTest::keyClicks(x, QStringLiteral("1.8"));
    z->selectAll();
    QTest::keyClicks(z, QStringLiteral("2.4"));
    QTest::keyClick(x, Qt::Key_Return);
    // 3.00 m from the shoulder; the paper's links (1 m + 1 m) reach 0–2 m.
    QCOMPARE(x->toolTip(), QStringLiteral("point is 3.00 m from the shoulder; the arm reaches 0.00–2.00 m"));
    QVERIFY(x->styleSheet().contains(QStringLiteral("background")));
    QCOMPARE(window.panel()->qf(0)->value(), before);  // nothing changed
    x->selectAll();
    QTest::keyClicks(x, QStringLiteral("abc"));
    QTest::keyClick(x, Qt::Key_Return);
    QVERIFY(x->toolTip().contains(QStringLiteral("not a number")));
  }

  void replayFiguresAreCores() {
    app::MainWindow window;
    window.setLiveMaxPayload(false);
    QSignalSpy replayed(window.replayRunner(), &widgets::ReplayRunner::replayed);
    window.show();
    QVERIFY(test::waitForSolution(window));
    QVERIFY2(replayed.wait(20000) || replayed.count() > 0, "no replay within 20 s");
    const widgets::ReplayPtr shown = window.replayRunner()->last();
    QVERIFY(shown);
    QCOMPARE(shown->result, window.currentResult());

    // Independent run of core's replay for the solution on screen.
    const sim::ReplayResult expected = sim::replayOpenLoop(*window.currentResult());
    QVERIFY(expected.ok);
    QCOMPARE(shown->replay.terminalError, expected.terminalError);
    QCOMPARE(shown->replay.maxDeviationQ, expected.maxDeviationQ);
    QCOMPARE(shown->replay.maxDeviationQd, expected.maxDeviationQd);
    const QString label = window.replayRunner()->label()->text();
    QVERIFY2(label.contains(QString::number(expected.terminalError, 'g', 3)), qPrintable(label));
    QVERIFY2(label.contains(QString::number(expected.maxDeviationQd, 'g', 3)), qPrintable(label));

    // The dashed replayed q̇ on the velocity plot is the replay's q̇.
    for (int joint = 0; joint < 2; ++joint) {
      QwtPlotCurve* c = window.velocityPlot()->curve(QStringLiteral("q̇%1 replay").arg(joint + 1));
      QVERIFY(c);
      QCOMPARE(static_cast<Eigen::Index>(c->dataSize()), expected.t.size());
      double worst = 0.0;
      for (size_t k = 0; k < c->dataSize(); ++k) {
        const auto kk = static_cast<Eigen::Index>(k);
        worst = std::max(worst, std::abs(c->sample(k).x() - expected.t(kk)));
        worst = std::max(worst, std::abs(c->sample(k).y() - expected.x(2 + joint, kk)));
      }
      QCOMPARE(worst, 0.0);
    }
    qInfo("replay %.1f ms against the solve's %.1f ms (ratio %.2f)", shown->time_s * 1e3,
          shown->result->time_s * 1e3, window.replayRunner()->lastCostRatio());
  }

  void expensiveReplayWaitsForIdle() {
    app::MainWindow window;
    window.setLiveMaxPayload(false);
    window.replayRunner()->setCostBudget(0.0);  // every replay counts as too expensive
    window.replayRunner()->setIdleMs(400);
    QSignalSpy replayed(window.replayRunner(), &widgets::ReplayRunner::replayed);
    window.show();
    QVERIFY(test::waitForSolution(window));
    QVERIFY(replayed.wait(20000) || replayed.count() > 0);  // the first one measures the cost
    replayed.clear();
    widgets::LogSlider* w2 = window.panel()->weight(QStringLiteral("W2"), 0);
    w2->entry()->setText(QStringLiteral("0.2"));
    QVERIFY(w2->acceptText(QStringLiteral("0.2"), nullptr));
    // A long idle time while the new solution is checked (a loaded machine must not let the
    // idle timer fire before the checks), then a short one so the deferred replay runs.
    window.replayRunner()->setIdleMs(60000);
    QVERIFY(test::waitForSolution(window));
    QVERIFY(window.replayRunner()->pending());
    QVERIFY(window.replayRunner()->label()->text().contains(QStringLiteral("waiting")));
    QCOMPARE(replayed.count(), 0);
    window.replayRunner()->setIdleMs(400);
    QVERIFY(replayed.wait(20000));
    QCOMPARE(window.replayRunner()->last()->result, window.currentResult());
  }

  void spatialArmFallsBackWithoutOpenGl() {
    // The offscreen platform has no OpenGL: the 3-D view must not be created, and the
    // window must work with a spatial arm through the projected QPainter view.
    QString why;
    QVERIFY(!widgets::openGlAvailable(&why));
    QVERIFY2(why.contains(QStringLiteral("offscreen")), qPrintable(why));
    app::MainWindow window;
    window.setLiveMaxPayload(false);
    window.show();
    QVERIFY(test::waitForSolution(window));
    QVERIFY(!window.armView()->usingOpenGL());
    QVERIFY(window.armView()->fallbackReason().contains(QStringLiteral("planar")));
    QVERIFY(window.panel()->endpoints());

    QVERIFY(window.openProject(QString::fromStdString(test::sourcePath("models/puma560/puma560.json"))));
    const widgets::ResultPtr shown = test::waitForSolution(window, 60000);
    QVERIFY2(shown, qPrintable(window.statusText()));
    QCOMPARE(shown->problem.model->dof(), 6);
    QVERIFY(!window.armView()->usingOpenGL());
    QVERIFY2(window.armView()->fallbackReason().contains(QStringLiteral("no OpenGL")),
             qPrintable(window.armView()->fallbackReason()));
    QVERIFY(!window.panel()->endpoints());  // not planar: no (x, z) entry
    // The fallback draws the arm: the picture changes when the scrubber moves the arm.
    window.timeScrubber()->setValue(0);
    const QImage start = window.armView()->grab().toImage();
    window.timeScrubber()->setValue(window.timeScrubber()->maximum());
    const QImage end = window.armView()->grab().toImage();
    QVERIFY(!start.isNull() && start != end);
  }
};

QTEST_MAIN(StudioExtrasTest)
#include "test_studio_extras.moc"
