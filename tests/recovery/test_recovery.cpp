// No lost work: an edited, unsaved project survives kill -9. A child
// process (recovery_child: the real MainWindow and Autosave) opens a copy of the paper's
// project, edits tf and mp in the parameter panel, and is killed with SIGKILL once the
// autosave has written its recovery file; a second start restores the recovery, and the
// project it shows must equal the edited one (and differ from the file on disk). Also: a
// discarded recovery is gone, a clean exit removes the file, a recovery older than its
// project is not offered.
#include "core/io/Project.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>
#include <QThread>

#include <string>

namespace {

using nlohmann::json;

std::string readText(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return {};
  return f.readAll().toStdString();
}

// The paper's project and its URDF and meshes, copied to a scratch folder.
class Recovery : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(dir_.isValid());
    const QString source = QStringLiteral(PAYLOAD_SOURCE_DIR "/models/twolink");
    copyTree(source, dir_.path());
    project_ = dir_.filePath(QStringLiteral("twolink.json"));
    recovery_ = dir_.filePath(QStringLiteral("state/recovery.json"));
    ASSERT_TRUE(QFileInfo::exists(project_));
  }

  static void copyTree(const QString& from, const QString& to) {
    const QDir source(from);
    for (const QFileInfo& entry : source.entryInfoList(QDir::Files | QDir::Dirs | QDir::NoDotAndDotDot)) {
      const QString target = QDir(to).filePath(entry.fileName());
      if (entry.isDir()) {
        QDir().mkpath(target);
        copyTree(entry.filePath(), target);
      } else {
        QFile::copy(entry.filePath(), target);
      }
    }
  }

  // A child with the recovery file, a short autosave interval and its own settings folder.
  void start(QProcess& child, const QStringList& args, const QString& choice = {}) {
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    env.insert(QStringLiteral("PAYLOAD_AUTOSAVE_MS"), QStringLiteral("300"));
    env.insert(QStringLiteral("PAYLOAD_RECOVERY_FILE"), recovery_);
    env.insert(QStringLiteral("XDG_CONFIG_HOME"), dir_.filePath(QStringLiteral("config")));
    env.insert(QStringLiteral("XDG_DATA_HOME"), dir_.filePath(QStringLiteral("data")));
    if (!choice.isEmpty()) env.insert(QStringLiteral("PAYLOAD_RECOVERY_CHOICE"), choice);
    child.setProcessEnvironment(env);
    child.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    child.start(QStringLiteral(RECOVERY_CHILD), args);
    ASSERT_TRUE(child.waitForStarted(10000)) << child.errorString().toStdString();
  }

  // Starts the editing child and kills it (SIGKILL) once it has autosaved; returns the
  // edited project's JSON as the child held it.
  json editAndKill(double tf, double mp) {
    QProcess child;
    const QString edited = dir_.filePath(QStringLiteral("edited.json"));
    start(child, {QStringLiteral("edit"), project_, QString::number(tf), QString::number(mp), edited});
    QElapsedTimer clock;
    clock.start();
    while (!QFileInfo::exists(edited) && clock.elapsed() < 60000 && child.state() == QProcess::Running)
      child.waitForReadyRead(100);
    EXPECT_TRUE(QFileInfo::exists(edited)) << "the child never autosaved";
    EXPECT_EQ(child.state(), QProcess::Running);
    child.kill();  // SIGKILL: no destructor, no close event
    EXPECT_TRUE(child.waitForFinished(10000));
    EXPECT_EQ(child.exitStatus(), QProcess::CrashExit);
    return json::parse(readText(edited));
  }

  QTemporaryDir dir_;
  QString project_, recovery_;
};

TEST_F(Recovery, KilledWhileEditedIsRestoredOnTheNextStart) {
  const std::string before = readText(project_);
  const json edited = editAndKill(1.37, 2.5);
  // The edit is what the panel was given, independently of the app's own serialisation.
  EXPECT_DOUBLE_EQ(edited["task"]["tf"].get<double>(), 1.37);
  EXPECT_DOUBLE_EQ(edited["payload"]["mp"].get<double>(), 2.5);
  ASSERT_TRUE(QFileInfo::exists(recovery_)) << "kill -9 must leave the recovery file";
  EXPECT_EQ(readText(project_), before) << "the autosave must not touch the project file";

  QProcess child;
  const QString restored = dir_.filePath(QStringLiteral("restored.json"));
  start(child, {QStringLiteral("restore"), project_, restored}, QStringLiteral("restore"));
  ASSERT_TRUE(child.waitForFinished(90000));
  ASSERT_EQ(child.exitStatus(), QProcess::NormalExit);
  ASSERT_EQ(child.exitCode(), 0) << "the second start did not restore the recovery";
  const json back = json::parse(readText(restored));
  EXPECT_EQ(back, edited) << "restored:\n" << back.dump(2) << "\nedited:\n" << edited.dump(2);
  // And it is not simply the file on disk.
  const json onDisk = json::parse(payload::projectToJson(payload::loadProjectFile(project_.toStdString())));
  EXPECT_NE(back, onDisk);
  EXPECT_DOUBLE_EQ(onDisk["task"]["tf"].get<double>(), 1.0);
}

TEST_F(Recovery, DiscardedRecoveryIsRemoved) {
  editAndKill(1.25, 1.0);
  ASSERT_TRUE(QFileInfo::exists(recovery_));
  QProcess child;
  // Nothing is restored (exit 3 after the wait), and the file is gone at once.
  start(child, {QStringLiteral("restore"), project_, dir_.filePath(QStringLiteral("unused.json"))},
        QStringLiteral("discard"));
  QElapsedTimer clock;
  clock.start();
  while (QFileInfo::exists(recovery_) && clock.elapsed() < 30000) QThread::msleep(50);
  EXPECT_FALSE(QFileInfo::exists(recovery_));
  child.kill();
  child.waitForFinished(10000);
}

TEST_F(Recovery, CleanExitRemovesTheRecoveryFile) {
  QProcess child;
  start(child, {QStringLiteral("quit"), project_, QStringLiteral("1.2")});
  ASSERT_TRUE(child.waitForFinished(60000));
  EXPECT_EQ(child.exitStatus(), QProcess::NormalExit);
  EXPECT_EQ(child.exitCode(), 0);
  EXPECT_FALSE(QFileInfo::exists(recovery_)) << "a clean exit must remove the recovery file";
}

TEST_F(Recovery, RecoveryOlderThanTheProjectIsNotOffered) {
  editAndKill(1.3, 2.0);
  ASSERT_TRUE(QFileInfo::exists(recovery_));
  // The project is saved (by another instance, say) after the recovery was written.
  QFile file(project_);
  ASSERT_TRUE(file.open(QIODevice::ReadWrite));
  ASSERT_TRUE(
      file.setFileTime(QFileInfo(recovery_).lastModified().addSecs(5), QFileDevice::FileModificationTime));
  file.close();
  QProcess child;
  start(child, {QStringLiteral("restore"), project_, dir_.filePath(QStringLiteral("unused.json"))},
        QStringLiteral("restore"));
  QElapsedTimer clock;
  clock.start();
  while (QFileInfo::exists(recovery_) && clock.elapsed() < 30000) QThread::msleep(50);
  EXPECT_FALSE(QFileInfo::exists(recovery_)) << "a stale recovery is removed, not offered";
  EXPECT_EQ(child.state(), QProcess::Running) << "and nothing was restored";
  child.kill();
  child.waitForFinished(10000);
}

}  // namespace

TEST_F(Recovery, ASecondInstanceLeavesTheFirstOnesRecoveryAlone) {
  // The first instance edits and autosaves, and keeps running; a second one started with
  // "discard" must neither offer nor delete the file the first one owns (it is locked).
  QProcess first;
  const QString edited = dir_.filePath(QStringLiteral("edited.json"));
  start(first, {QStringLiteral("edit"), project_, QStringLiteral("1.3"), QStringLiteral("2.0"), edited});
  QElapsedTimer clock;
  clock.start();
  while (!QFileInfo::exists(edited) && clock.elapsed() < 60000 && first.state() == QProcess::Running)
    first.waitForReadyRead(100);
  ASSERT_TRUE(QFileInfo::exists(recovery_)) << "the first instance never autosaved";
  QProcess second;
  start(second, {QStringLiteral("restore"), project_, dir_.filePath(QStringLiteral("unused.json"))},
        QStringLiteral("discard"));
  // Long enough for the second window to open, solve and look for a recovery file.
  second.waitForFinished(8000);
  EXPECT_TRUE(QFileInfo::exists(recovery_)) << "the second instance deleted the first one's recovery";
  second.kill();
  second.waitForFinished(10000);
  first.kill();
  first.waitForFinished(10000);
}
