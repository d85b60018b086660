// The main window opens offscreen and its plot holds core's gravity sweep.
#include "app/MainWindow.hpp"
#include "core/model/PlanarTwoLink.hpp"
#include "widgets/GravityTorquePlot.hpp"

#include <qwt_plot_curve.h>
#include <qwt_series_data.h>

#include <QtTest>

class MainWindowTest : public QObject {
  Q_OBJECT
 private slots:
  void plotHoldsCoreGravitySweep() {
    payload::app::MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));

    const auto expected = payload::planarTwoLinkGravitySweep({}, -60.0, 0.0, -180.0, 180.0, 361);
    const QwtPlotCurve* g1 = window.gravityPlot()->curveG1();
    const QwtPlotCurve* g2 = window.gravityPlot()->curveG2();
    QCOMPARE(static_cast<size_t>(g1->dataSize()), expected.q1Degrees.size());
    QCOMPARE(static_cast<size_t>(g2->dataSize()), expected.q1Degrees.size());
    for (size_t k = 0; k < expected.q1Degrees.size(); k += 30) {
      QCOMPARE(g1->sample(static_cast<int>(k)).x(), expected.q1Degrees[k]);
      QCOMPARE(g1->sample(static_cast<int>(k)).y(), expected.G1[k]);
      QCOMPARE(g2->sample(static_cast<int>(k)).y(), expected.G2[k]);
    }
    // The arm hangs straight down at q1 = −90°, q2 = 0 only; at q1 = 0° with q2 = −60° joint 1
    // carries link 1 horizontal: the plot must show a positive torque there.
    QVERIFY(g1->sample(180).y() > 0.0);

    const QImage picture = window.grab().toImage();
    QVERIFY(!picture.isNull());
    QVERIFY(picture.width() > 100 && picture.height() > 100);
  }
};

QTEST_MAIN(MainWindowTest)
#include "test_main_window.moc"
