#include "app/AtomicExport.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace payload::app {

QString temporaryBeside(const QString& path) {
  const QFileInfo target(path);
  const QString suffix = target.suffix().isEmpty() ? QString() : QStringLiteral(".") + target.suffix();
  return target.absoluteDir().filePath(QStringLiteral(".%1.tmp-%2%3")
                                           .arg(target.fileName())
                                           .arg(QCoreApplication::applicationPid())
                                           .arg(suffix));
}

bool replaceWithTemporary(const QString& temporary, const QString& path, QString* error) {
  const QFileInfo written(temporary);
  if (!written.exists() || written.size() == 0) {
    QFile::remove(temporary);
    if (error) *error = QStringLiteral("%1: nothing was written").arg(path);
    return false;
  }
  if (std::rename(QFile::encodeName(temporary).constData(), QFile::encodeName(path).constData()) != 0) {
    const QString reason = QString::fromLocal8Bit(std::strerror(errno));
    QFile::remove(temporary);
    if (error) *error = QStringLiteral("%1: cannot replace the file (%2)").arg(path, reason);
    return false;
  }
  return true;
}

}  // namespace payload::app
