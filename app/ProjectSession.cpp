#include "app/ProjectSession.hpp"

#include "core/io/AtomicFile.hpp"
#include "core/io/ProjectProblem.hpp"
#include "core/model/UrdfLoader.hpp"
#include "core/ocp/OptimalControlProblem.hpp"

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>

#include <stdexcept>

static void initStudioResources() { Q_INIT_RESOURCE(resources); }

namespace payload::app {

namespace {

std::string readResource(const QString& name) {
  QFile f(name);
  if (!f.open(QIODevice::ReadOnly))
    throw std::runtime_error("embedded resource missing: " + name.toStdString());
  return f.readAll().toStdString();
}

// The embedded default's files on disk (once per process).
const QString& defaultFolder() {
  static QTemporaryDir dir(QDir::tempPath() + QStringLiteral("/payload-studio-XXXXXX"));
  static const QString path = [] {
    initStudioResources();
    QDirIterator it(QStringLiteral(":/default"), QDir::Files, QDirIterator::Subdirectories);
    while (it.hasNext()) {
      const QString source = it.next();
      const QString target = dir.path() + source.mid(QStringLiteral(":/default").size());
      QDir().mkpath(QFileInfo(target).path());
      QFile::remove(target);
      QFile::copy(source, target);
      QFile::setPermissions(target, QFile::ReadOwner | QFile::WriteOwner);
    }
    return dir.path();
  }();
  return path;
}

UrdfOptions urdfOptions(const Project& p) { return urdfOptionsFromProject(p); }

// Model, visuals, and the checks that need the arm (throws naming the key).
void completeSession(ProjectSession& s, const std::string& urdfText) {
  s.model = std::make_shared<const RobotModel>(
      loadUrdfString(urdfText, urdfOptions(s.project), s.project.urdfPath));
  validateForJoints(s.project, s.model->dof());
  (void)problemFromProject(s.project, s.model, &s.warnings);  // motors resolvable, weights fit
  s.visuals = loadVisuals(s.project.urdfPath, *s.model, s.project.packagePath, &s.warnings);
}

}  // namespace

ProjectSession loadEmbeddedDefault() {
  const QString folder = defaultFolder();
  ProjectSession s;
  s.embedded = true;
  s.project = loadProjectString(readResource(QStringLiteral(":/default/twolink.json")), folder.toStdString(),
                                {}, "<embedded twolink.json>");
  s.project.sourceFile.clear();
  completeSession(s, readResource(QStringLiteral(":/default/twolink.urdf")));
  return s;
}

ProjectSession loadProjectSession(const std::string& path) {
  ProjectSession s;
  s.project = loadProjectFile(path);
  completeSession(s, readUrdfText(s.project.urdfPath));
  return s;
}

RobotModel loadUrdfForMotors(const std::string& urdfPath, const std::string& tipLink) {
  UrdfOptions options;
  options.tipLink = tipLink;
  return loadUrdfFile(urdfPath, options);
}

ProjectSession sessionForUrdf(const std::string& urdfPath, const std::map<std::string, MotorEntry>& motors,
                              const Project& current, const std::string& tipLink) {
  ProjectSession s;
  Project& p = s.project;
  const RobotModel model = loadUrdfForMotors(urdfPath, tipLink);
  const auto n = static_cast<size_t>(model.dof());
  p.name = QFileInfo(QString::fromStdString(urdfPath)).completeBaseName().toStdString();
  p.urdf = urdfPath;
  p.urdfPath = urdfPath;
  p.tipLink = model.tipLink;
  p.motors = motors;
  p.solver = current.solver;
  p.mp = current.mp;
  p.task.tf = current.task.tf;
  if (current.task.q0Degrees.size() == n) {
    p.task = current.task;
  } else {
    // A small move of every joint from 0, inside its limits.
    p.task.q0Degrees.assign(n, 0.0);
    p.task.qfDegrees.assign(n, 0.0);
    for (size_t i = 0; i < n; ++i) {
      const Joint& j = model.joints[i];
      const bool prismatic = j.type == JointType::Prismatic;
      double target = prismatic ? 0.05 : 30.0;
      if (j.hasPositionLimits) target = std::min(target, prismatic ? j.upper : j.upper * 57.29577951308232);
      p.task.qfDegrees[i] = target;
    }
  }
  auto fits = [n](const WeightSpec& w) {
    return w.form == WeightSpec::Form::Scalar ||
           (w.form == WeightSpec::Form::Diagonal && w.diagonal.size() == n) ||
           (w.form == WeightSpec::Form::Full && static_cast<size_t>(w.full.rows()) == n);
  };
  const WeightSettings& w = current.weights;
  if (fits(w.W1) && fits(w.W2) && fits(w.R) && fits(w.Wp) && fits(w.Wv)) {
    p.weights = w;
  } else {
    p.weights.W1.scalar = 0.0;
    p.weights.W2.scalar = 0.0;
    p.weights.R.scalar = 1e-5;
    p.weights.Wp.scalar = 1.0;
    p.weights.Wv.scalar = 1.0;
  }
  completeSession(s, readUrdfText(urdfPath));
  return s;
}

Project saveProjectSession(const ProjectSession& session, const Project& project, const std::string& path) {
  Project out = project;
  const QFileInfo target(QString::fromStdString(path));
  const QDir folder = target.absoluteDir();
  if (session.embedded) {
    // Write the default's URDF and meshes beside the project (never over other files).
    const QString source = defaultFolder();
    QDirIterator it(source, QDir::Files, QDirIterator::Subdirectories);
    while (it.hasNext()) {
      const QString file = it.next();
      if (file.endsWith(QStringLiteral(".json"))) continue;
      const QString to = folder.filePath(QDir(source).relativeFilePath(file));
      if (QFileInfo::exists(to)) continue;
      QDir().mkpath(QFileInfo(to).path());
      if (!QFile::copy(file, to)) throw std::runtime_error("cannot write " + to.toStdString());
    }
    out.urdf = "twolink.urdf";
    out.urdfPath = folder.filePath(QStringLiteral("twolink.urdf")).toStdString();
  } else {
    out.urdf = folder.relativeFilePath(QString::fromStdString(project.urdfPath)).toStdString();
  }
  writeFileAtomically(path, projectToJson(out));
  out.sourceFile = path;
  return out;
}

}  // namespace payload::app
