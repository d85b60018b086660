// The child process of the kill -9 recovery test: the real MainWindow with the real
// Autosave, as payload-studio wires them (app/studio_main.cpp).
//   recovery_child edit PROJECT TF MP OUT   opens PROJECT, sets tf and mp in the parameter
//       panel (as a user would), and once the autosave has written the recovery file,
//       writes the edited project's JSON to OUT; then waits to be killed.
//   recovery_child restore PROJECT OUT      opens PROJECT; when Autosave has restored a
//       recovery (PAYLOAD_RECOVERY_CHOICE=restore), writes the project's JSON to OUT and
//       exits 0; exits 3 when nothing was restored within 60 s.
//   recovery_child quit PROJECT TF          as edit, then closes the window once the
//       recovery file is written (a clean exit).
#include "app/Autosave.hpp"
#include "app/MainWindow.hpp"
#include "core/io/AtomicFile.hpp"
#include "core/io/Project.hpp"
#include "widgets/ParameterPanel.hpp"
#include "widgets/ValueControls.hpp"

#include <QApplication>
#include <QDoubleSpinBox>
#include <QTimer>

#include <cstdio>

int main(int argc, char** argv) {
  QApplication application(argc, argv);
  QApplication::setApplicationName(QStringLiteral("payload-studio-recovery-test"));
  QApplication::setOrganizationName(QStringLiteral("payload-studio-tests"));
  const QStringList args = application.arguments();
  if (args.size() < 3) {
    std::fprintf(stderr, "usage: recovery_child edit|restore|quit PROJECT ...\n");
    return 2;
  }
  const QString mode = args[1];
  payload::app::MainWindow window;
  if (!window.openProject(args[2])) {
    std::fprintf(stderr, "cannot open %s: %s\n", qPrintable(args[2]), qPrintable(window.errorText()));
    return 2;
  }
  auto* autosave = new payload::app::Autosave(&window);
  auto dump = [&window](const QString& path) {
    payload::writeFileAtomically(path.toStdString(), payload::projectToJson(window.currentProject()));
  };

  if (mode == QLatin1String("edit") || mode == QLatin1String("quit")) {
    if (args.size() < (mode == QLatin1String("edit") ? 6 : 4)) return 2;
    QObject::connect(autosave, &payload::app::Autosave::recoveryWritten, &window, [&, mode] {
      if (mode == QLatin1String("edit")) {
        dump(args[5]);
        std::printf("autosaved\n");
        std::fflush(stdout);
      } else {
        window.close();
        QApplication::quit();
      }
    });
    QTimer::singleShot(0, &window, [&window, args, mode] {
      window.panel()->tf()->spinBox()->setValue(args[3].toDouble());
      if (mode == QLatin1String("edit")) window.panel()->mp()->spinBox()->setValue(args[4].toDouble());
    });
  } else if (mode == QLatin1String("restore")) {
    if (args.size() < 4) return 2;
    QObject::connect(autosave, &payload::app::Autosave::restored, &window, [&] {
      dump(args[3]);
      QApplication::exit(0);
    });
    QTimer::singleShot(60000, &window, [] { QApplication::exit(3); });
  } else {
    return 2;
  }
  window.show();
  return QApplication::exec();
}
