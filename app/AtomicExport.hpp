#pragma once

// Exports that a crash never leaves half-written: renderers that can only write to a file
// name (Qwt's renderDocument, QPdfWriter, QSvgGenerator, QImage::save) write to a
// temporary file beside the target, which is then renamed over it (atomic on POSIX).

#include <QString>

namespace payload::app {

// A path in the target's folder, hidden, unique to this process, with the target's suffix
// (the renderers choose the format by it): "<dir>/.<name>.tmp-<pid>.<suffix>".
QString temporaryBeside(const QString& path);

// Renames `temporary` over `path`; on failure removes `temporary`, sets *error (when
// given) and returns false. A missing or empty temporary (the renderer failed) is a failure.
bool replaceWithTemporary(const QString& temporary, const QString& path, QString* error = nullptr);

}  // namespace payload::app
