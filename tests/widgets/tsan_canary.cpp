// The ThreadSanitizer canary (built and registered only when PAYLOAD_SANITIZE is thread).
//
// tests/tsan.supp hides reports that Debian's uninstrumented Qt causes. This program proves
// that those suppressions, and the annotations of widgets/TsanHandoff.hpp, do not also hide a
// race in our own code that crosses the Qt mechanism the solver uses: a worker object in a
// QThread that hands its result to the UI thread by a queued signal (SolverWorker's pattern).
// The bug planted here is the classic one of that pattern: the worker writes a plain member
// after it emitted, and the UI thread's slot reads it. Nothing orders the write and the read
// (the queued signal orders only what came before the emit), so TSan must report it; the
// ctest passes only when the report names this file.

#include <QCoreApplication>
#include <QObject>
#include <QThread>
#include <QTimer>

#include <cstdio>
#include <dlfcn.h>

namespace {

class CanaryWorker : public QObject {
  Q_OBJECT
 public:
  int unguarded = 0;  // the raced value: a plain int, no atomic, no lock

 public slots:
  void work() {
    emit worked();   // queued to the UI thread
    unguarded = 42;  // the planted bug: written after the hand-off
  }

 signals:
  void worked();
};

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  QThread thread;
  auto* worker = new CanaryWorker;
  worker->moveToThread(&thread);
  QObject::connect(&thread, &QThread::finished, worker, &QObject::deleteLater);
  QObject::connect(&thread, &QThread::started, worker, &CanaryWorker::work);
  int seen = -1;
  QObject::connect(
      worker, &CanaryWorker::worked, &app,
      [&] {
        QThread::msleep(50);       // let the worker's write come first (either order is a race)
        seen = worker->unguarded;  // the racing read
        app.quit();
      },
      Qt::QueuedConnection);
  QTimer::singleShot(10000, &app, [&] { app.exit(2); });  // never hang the test
  thread.start();
  const int rc = app.exec();
  thread.quit();
  thread.wait();
  std::printf("tsan_canary: worker wrote, UI thread read %d (exit %d)\n", seen, rc);
  // Which QtCore ran: the system's, or the TSan-built one of scripts/qt-tsan.sh (the tsan
  // preset's LD_LIBRARY_PATH), whose locks TSan sees.
  Dl_info qt{};
  if (dladdr(reinterpret_cast<const void*>(&qVersion), &qt) != 0 && qt.dli_fname)
    std::printf("tsan_canary: Qt %s from %s\n", qVersion(), qt.dli_fname);
  return rc;
}

#include "tsan_canary.moc"
