// payload-studio: the desktop application.
//   payload-studio [PROJECT.json] [--find-max-payload] [--pin-w2 A,B,...] [--time T] [--fail-mp MP]
//                  [--size WxH] [--presentation] [--map NXxNZ] [--screenshot OUT.png [--screenshot-delay S]]
// The options open the window in a given state (used for the screenshots in docs/); with
// --screenshot the window is grabbed after S seconds (default 4) and the program exits.
#include "app/Autosave.hpp"
#include "app/MainWindow.hpp"
#include "widgets/ParameterPanel.hpp"
#include "widgets/PayloadMapPanel.hpp"
#include "widgets/ValueControls.hpp"

#include <QApplication>
#include <QCommandLineParser>
#include <QDockWidget>
#include <QSlider>
#include <QTimer>

#include <cstdio>
#include <memory>

int main(int argc, char** argv) {
  QApplication application(argc, argv);
  QApplication::setApplicationName(QStringLiteral("Payload Studio"));
  QApplication::setOrganizationName(QStringLiteral("Payload Studio"));
  QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/payload-studio.svg")));

  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral("Maximum payload of robot arms by optimal control"));
  parser.addHelpOption();
  parser.addPositionalArgument(QStringLiteral("project"), QStringLiteral("Project file (JSON) to open"));
  QCommandLineOption findMax(QStringLiteral("find-max-payload"),
                             QStringLiteral("Run the maximum-payload search at start"));
  QCommandLineOption pinW2(QStringLiteral("pin-w2"),
                           QStringLiteral("Solve with each W2 (both diagonals) and pin it"),
                           QStringLiteral("list"));
  QCommandLineOption time(QStringLiteral("time"), QStringLiteral("Scrubber at this fraction of tf (0–1)"),
                          QStringLiteral("s"));
  QCommandLineOption failMp(QStringLiteral("fail-mp"),
                            QStringLiteral("After the first solve, ask for this payload (kg)"),
                            QStringLiteral("kg"));
  QCommandLineOption size(QStringLiteral("size"), QStringLiteral("Window size, e.g. 1600x1000"),
                          QStringLiteral("WxH"));
  QCommandLineOption screenshot(QStringLiteral("screenshot"),
                                QStringLiteral("Save a picture of the window to this PNG, then exit"),
                                QStringLiteral("file"));
  QCommandLineOption presentation(QStringLiteral("presentation"),
                                  QStringLiteral("Open in presentation mode (larger fonts, thicker lines)"));
  QCommandLineOption screenshotDelay(QStringLiteral("screenshot-delay"),
                                     QStringLiteral("Seconds before the picture (default 4)"),
                                     QStringLiteral("s"));
  QCommandLineOption map(QStringLiteral("map"),
                         QStringLiteral("Open the payload map and run it on its default grid, NX×NZ cells"),
                         QStringLiteral("NXxNZ"));
  parser.addOptions({findMax, pinW2, time, failMp, size, presentation, map, screenshot, screenshotDelay});
  parser.process(application);

  payload::app::MainWindow window;
  if (parser.isSet(presentation)) window.setPresentationMode(true);
  if (!parser.positionalArguments().isEmpty()) window.openProject(parser.positionalArguments().first());
  // Unsaved edits go to a recovery file; a recovery left by a killed run is offered (docs/gui.md).
  new payload::app::Autosave(&window);
  if (parser.isSet(time))
    window.timeScrubber()->setValue(
        static_cast<int>(parser.value(time).toDouble() * window.timeScrubber()->maximum()));

  auto* panel = window.panel();
  if (parser.isSet(pinW2)) {
    // Solve with each W2 in turn (both diagonals); pin every solution but the last, which
    // stays the current run (the paper's Figs. 6–8).
    auto values = std::make_shared<QStringList>(parser.value(pinW2).split(QLatin1Char(',')));
    auto asked = std::make_shared<bool>(false);
    QObject::connect(&window, &payload::app::MainWindow::solutionShown, &window,
                     [&window, panel, values, asked] {
                       if (*asked) window.pinCurrentRun();
                       if (values->isEmpty()) return;
                       const double w2 = values->takeFirst().toDouble();
                       for (int i = 0; i < 2; ++i)
                         if (auto* s = panel->weight(QStringLiteral("W2"), i)) s->setValue(w2);
                       *asked = !values->isEmpty();
                       window.solveNow();
                     });
  }
  if (parser.isSet(failMp)) {
    const double mp = parser.value(failMp).toDouble();
    QObject::connect(&window, &payload::app::MainWindow::solutionShown, &window, [&window, panel, mp] {
      if (window.property("failAsked").toBool()) return;
      window.setProperty("failAsked", true);
      panel->mp()->setValue(mp);
      window.solveNow();
    });
  }
  if (parser.isSet(map)) {
    const QStringList counts = parser.value(map).split(QLatin1Char('x'));
    bool okX = false, okZ = false;
    const int nx = counts.size() == 2 ? counts[0].toInt(&okX) : 0, nz = counts.size() == 2 ? counts[1].toInt(&okZ) : 0;
    if (!okX || !okZ || nx < 1 || nz < 1) {
      std::fprintf(stderr, "--map: '%s' is not NXxNZ (two whole numbers of cells, e.g. 16x16)\n",
                   qPrintable(parser.value(map)));
      return 2;
    }
    window.mapDock()->show();
    window.mapPanel()->setCells(nx, nz);
    QTimer::singleShot(0, &window, [&window] { window.mapPanel()->run(); });
  }
  if (parser.isSet(findMax)) QTimer::singleShot(0, &window, [&window] { window.findMaxPayload(); });

  if (parser.isSet(size)) {
    const QStringList wh = parser.value(size).split(QLatin1Char('x'));
    if (wh.size() == 2) window.resize(wh[0].toInt(), wh[1].toInt());
  }
  if (parser.isSet(screenshot)) {
    const QString out = parser.value(screenshot);
    const double delay = parser.isSet(screenshotDelay) ? parser.value(screenshotDelay).toDouble() : 4.0;
    QTimer::singleShot(static_cast<int>(delay * 1000), &window, [&window, out] {
      const bool ok = window.grab().save(out, "PNG");
      std::fprintf(ok ? stdout : stderr, ok ? "wrote %s\n" : "could not write %s\n", qPrintable(out));
      QApplication::exit(ok ? 0 : 1);
    });
  }
  window.show();
  return QApplication::exec();
}
