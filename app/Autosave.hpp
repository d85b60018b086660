#pragma once

// No lost work: while the window's project has unsaved edits, it is
// written to a recovery file every 30 s of change (the timer starts at the first unsaved
// change after a save or an autosave). The file is removed when the project is saved, when
// another project is opened and at a clean exit. When a start finds a recovery file that is
// newer than its project, the window offers, in an info bar, to restore it (Restore /
// Discard); nothing blocks.
//
// One window at a time owns the recovery file: it is locked (a QLockFile beside it, freed
// when the process ends, even by kill -9); a second running instance neither offers nor
// writes it and says so in lastError(). While an offer is unanswered, autosave waits.
//
// Environment (for tests; documented in docs/gui.md):
//   PAYLOAD_AUTOSAVE_MS      the interval, ms (default 30000)
//   PAYLOAD_RECOVERY_FILE    the recovery file (default <AppDataLocation>/recovery.json)
//   PAYLOAD_RECOVERY_CHOICE  "restore" or "discard": answer the offer at once

#include <QObject>
#include <QString>
#include <QTimer>

#include <memory>

class QLockFile;
class QToolBar;

namespace payload::app {

class MainWindow;

class Autosave : public QObject {
  Q_OBJECT
 public:
  enum class Choice { Ask, Restore, Discard };

  // Watches `window` (a child of it). Call after the start project is open: the offer (if
  // a recovery file is found) is made from the event loop.
  explicit Autosave(MainWindow* window);
  ~Autosave() override;  // a clean exit: removes the recovery file this process wrote

  static QString defaultRecoveryPath();
  static int defaultIntervalMs();

  void setRecoveryPath(const QString& path) { path_ = path; }
  QString recoveryPath() const { return path_; }
  void setInterval(int ms) { timer_.setInterval(ms); }
  int interval() const { return timer_.interval(); }
  // How the offer is answered (default: from PAYLOAD_RECOVERY_CHOICE, else Ask).
  void setChoice(Choice choice) { choice_ = choice; }

  bool hasUnsavedChanges() const { return dirty_; }
  bool offerPending() const { return offer_ != nullptr; }
  // Writes the recovery file now (atomically); false with the reason in lastError().
  bool writeNow();
  QString lastError() const { return error_; }

  // The offer's answers (the info bar's buttons call these).
  bool restore();
  void discard();

 signals:
  void recoveryWritten(const QString& path);
  void restored();

 private:
  void onChanged();
  void onClean();
  void checkForRecovery();
  void removeFile();
  bool holdLock();  // takes the recovery file's lock on first use; false if another holds it
  void showOffer(const QString& source, const QString& written);

  MainWindow* window_;
  QString path_;
  QTimer timer_;
  Choice choice_ = Choice::Ask;
  bool dirty_ = false;
  bool owns_ = false;     // this process wrote the file
  bool offered_ = false;  // a recovery file found at start and not yet answered
  QToolBar* offer_ = nullptr;
  QString error_;
  std::unique_ptr<QLockFile> lock_;
  bool locked_ = false;
};

}  // namespace payload::app
