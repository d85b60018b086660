// Responsiveness of payload-studio while a slider is dragged (not a pass/fail test):
// drags the W2[1,1] slider back and forth for 5 s on the paper's case (or on PROJECT), as a
// mouse would (one move every 16 ms, slider held down), and reports
//   - the worst event-loop stall: lateness of a 5 ms QTimer (goal ≤ 50 ms);
//   - distinct solutions drawn per second (goal ≥ 10);
//   - the time from the slider's release to the live maximum payload on screen (goal ≤ 1 s),
//     waiting up to 120 s for it; with RELEASES (1 to 3), the drag and release are repeated
//     that often.
// Run: QT_QPA_PLATFORM=offscreen build/bin/bench_gui_responsiveness [seconds] [PROJECT] [RELEASES]
#include "app/MainWindow.hpp"
#include "core/ocp/MaxPayloadSearch.hpp"
#include "widgets/ParameterPanel.hpp"
#include "widgets/SolverTypes.hpp"
#include "widgets/TorquePlot.hpp"
#include "widgets/ValueControls.hpp"

#include <QApplication>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QSlider>
#include <QTimer>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IONBF, 0);  // every line out even if the window's exit is slow
  QApplication application(argc, argv);
  QCoreApplication::setOrganizationName(QStringLiteral("payload-studio-bench"));
  const double seconds = argc > 1 ? std::atof(argv[1]) : 5.0;

  const QString project = argc > 2 ? QString::fromLocal8Bit(argv[2]) : QString();
  const int releases = argc > 3 ? std::clamp(std::atoi(argv[3]), 1, 3) : 1;

  payload::app::MainWindow window;
  window.setLiveMaxPayload(true);  // as a user has it: the live maximum payload runs too
  window.show();
  if (!project.isEmpty() && !window.openProject(project)) {
    std::fprintf(stderr, "cannot open %s\n", argv[2]);
    return 1;
  }
  {
    QSignalSpy first(&window, &payload::app::MainWindow::solutionShown);
    if (!first.wait(120000)) {
      std::fprintf(stderr, "no first solution within 120 s\n");
      return 1;
    }
  }

  // Distinct solutions drawn: those whose W2 differs from the one drawn before (the drag
  // goes back and forth, so the same W2 may come back later: that is a new solution too).
  int distinct = 0;
  double lastW2 = -1.0;
  int shown = 0;
  QObject::connect(&window, &payload::app::MainWindow::solutionShown, &window,
                   [&](const payload::widgets::ResultPtr& r) {
                     ++shown;
                     if (r->problem.W2(0, 0) != lastW2) ++distinct;
                     lastW2 = r->problem.W2(0, 0);
                   });

  // Event-loop stall probe.
  QElapsedTimer clock;
  clock.start();
  qint64 lastTick = clock.elapsed();
  qint64 worstLateness = 0;
  QTimer probe;
  probe.setInterval(5);  // ms
  QObject::connect(&probe, &QTimer::timeout, [&] {
    const qint64 now = clock.elapsed();
    worstLateness = std::max(worstLateness, now - lastTick - 5);
    lastTick = now;
  });
  probe.start();

  QSlider* slider = window.panel()->weight(QStringLiteral("W2"), 0)->slider();
  int position = 0, direction = 1;
  QTimer drag;
  drag.setInterval(16);  // ms, one mouse move per frame
  QObject::connect(&drag, &QTimer::timeout, [&] {
    position += 4 * direction;
    if (position >= 300 || position <= 0) direction = -direction;
    slider->setValue(position);
  });
  // The live maximum payload of the last slider position: the first live search to finish
  // after each release (the ones started during the drag are cancelled or superseded). After
  // the first, the drag starts again, `releases` times in all: a later release finds what the
  // earlier searches on the same arm and task left (the direct limit from the path).
  std::vector<double> liveAfter, liveMpMax;  // s after each release, kg
  qint64 released = -1;
  double elapsed = 0.0;
  std::function<void()> startDrag;
  QObject::connect(&window, &payload::app::MainWindow::searchFinished, &window,
                   [&](payload::widgets::SearchKind kind, const payload::widgets::SearchResultPtr& r) {
                     if (kind != payload::widgets::SearchKind::Live || released < 0) return;
                     liveAfter.push_back((clock.elapsed() - released) / 1000.0);
                     liveMpMax.push_back(r && r->found ? r->mpMax : NAN);
                     released = -1;
                     if (static_cast<int>(liveAfter.size()) >= releases) {
                       QCoreApplication::quit();
                     } else {
                       startDrag();
                     }
                   });
  startDrag = [&] {
    slider->setSliderDown(true);
    drag.start();
    QTimer::singleShot(static_cast<int>(seconds * 1000), &application, [&] {
      drag.stop();
      // Released off the drag's grid (it moves in steps of 4), one, two or three steps for the
      // first, second and third release, at a W2 no search has seen, so the live maximum
      // payload is computed anew rather than taken from the window's cache.
      slider->setValue(position + 1 + static_cast<int>(liveAfter.size()) % 3);
      slider->setSliderDown(false);
      elapsed += seconds;
      released = clock.elapsed();
    });
  };
  QTimer::singleShot(static_cast<int>(1000 * (seconds + 120) * releases), &application,
                     [] { QCoreApplication::quit(); });
  startDrag();
  QApplication::exec();
  std::printf("drag of the W2[1,1] slider for %.1f s (%s, live mp_max on)\n", elapsed,
              project.isEmpty() ? "paper's two-link case" : argv[2]);
  std::printf("worst event-loop stall (5 ms QTimer lateness): %lld ms (goal <= 50 ms)\n",
              static_cast<long long>(worstLateness));
  std::printf("solutions drawn: %d, distinct: %d, %.1f distinct per second (goal >= 10)\n", shown, distinct,
              distinct / elapsed);
  std::printf("torque plot replots: %d (%.1f per second, batched to <= ~33)\n",
              window.torquePlot()->replotCount(), window.torquePlot()->replotCount() / elapsed);
  for (std::size_t k = 0; k < liveAfter.size(); ++k)
    std::printf("release %zu: live mp_max %.4g kg on screen %.2f s after the release (goal <= 1 s)\n", k + 1,
                liveMpMax[k], liveAfter[k]);
  if (static_cast<int>(liveAfter.size()) < releases)
    std::printf("release %zu: live mp_max not on screen within 120 s of the release\n", liveAfter.size() + 1);
  return 0;
}
