#include "core/io/Project.hpp"

#include "core/base/InputLimits.hpp"
#include "core/base/Utf8.hpp"

#include <nlohmann/json.hpp>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace payload {

namespace {

using nlohmann::json;

// The solver.* keys of `s`; solverToJson(SolverSettings{}) are their defaults.
json solverToJson(const SolverSettings& s) {
  return {{"method", std::string(toString(s.solve.method))},
          {"costates", std::string(toString(s.costates))},
          {"tol", s.solve.tol},
          {"absTol", s.solve.absTol},
          {"epsilon", s.search.epsilon},
          {"payloadAccuracy", s.search.accuracy},
          {"mp_min", s.search.mpMin},
          {"step", s.search.step},
          {"nodeCap", s.solve.nodeCap},
          {"initialNodes", s.solve.initialNodes},
          {"maxNewtonIterations", s.solve.maxNewtonIterations},
          {"timeCap", s.solve.timeCap},
          {"searchTimeCap", s.search.timeCap},
          {"continuation", s.solve.continuation},
          {"searchFailFast", s.search.failFast},
          {"threads", s.solve.threads},
          {"dynamics", s.dynamics == DynamicsKernel::Spatial ? "spatial" : "auto"},
          {"shootingSegments", s.solve.shootingSegments}};
}

// Every key a project may hold, with its default. "motors" holds one object per joint
// name (keys of motorDefaults()).
const json& defaults() {
  static const json document = {
      {"schema", 1},
      {"name", ""},
      {"model",
       {{"urdf", ""},
        {"tip", ""},
        {"payloadOffset", {0.0, 0.0, 0.0}},
        {"gravity", {0.0, 0.0, -9.81}},
        {"packagePath", json::array()},
        {"lockedJoints", json::object()}}},
      {"motors", json::object()},
      {"constraints", {{"jointPosition", false}, {"jointVelocity", false}, {"torque", false}}},
      {"task",
       {{"q0", json::array()},
        {"qf", json::array()},
        {"qd0", json::array()},
        {"qdf", json::array()},
        {"tf", 1.0}}},
      {"weights", {{"W1", 0.0}, {"W2", 0.0}, {"R", 1e-5}, {"Wp", 1.0}, {"Wv", 1.0}}},
      {"payload", {{"mp", 0.0}}},
      {"solver", solverToJson(SolverSettings{})},
  };
  return document;
}

const json& motorDefaults() {
  static const json motor = {{"stallTorque", 0.0}, {"noLoadSpeed", 0.0}, {"rotorInertia", 0.0}};
  return motor;
}

[[noreturn]] void fail(const std::string& source, const std::string& key, const std::string& what) {
  throw ProjectError(source + ": " + (key.empty() ? std::string() : key + ": ") + what);
}

std::string join(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

// Lays `user` over `base`, refusing keys that `base` does not have.
void merge(json& base, const json& user, const std::string& prefix, const std::string& source) {
  if (!user.is_object()) fail(source, prefix, "must be an object");
  for (auto it = user.begin(); it != user.end(); ++it) {
    const std::string key = join(prefix, it.key());
    if (prefix == "model.lockedJoints") {  // joint name → position, checked in fromDocument
      base[it.key()] = it.value();
      continue;
    }
    if (prefix == "motors") {
      json motor = motorDefaults();
      merge(motor, it.value(), key, source);
      base[it.key()] = motor;
      continue;
    }
    if (!base.contains(it.key())) fail(source, key, "unknown key");
    json& slot = base[it.key()];
    if (slot.is_object() && (key != "motors" || it.value().is_object())) {
      merge(slot, it.value(), key, source);
    } else {
      slot = it.value();
    }
  }
}

// KEY=VALUE with VALUE in JSON (a bare word is taken as a string).
void applyOverride(json& document, const std::string& assignment, const std::string& source) {
  // From a command line or a text field: anything may come, but the project is saved as JSON.
  if (firstInvalidUtf8(assignment) != std::string_view::npos) fail(source, "", "--set: not valid UTF-8 text");
  const auto equals = assignment.find('=');
  if (equals == std::string::npos || equals == 0)
    fail(source, "", "--set needs KEY=VALUE, got '" + assignment + "'");
  const std::string key = assignment.substr(0, equals);
  const std::string text = assignment.substr(equals + 1);
  json value = json::parse(text, nullptr, false);
  if (value.is_discarded()) value = text;
  std::vector<std::string> parts;
  std::stringstream stream(key);
  for (std::string part; std::getline(stream, part, '.');) parts.push_back(part);
  json* node = &document;
  for (size_t k = 0; k < parts.size(); ++k) {
    const bool last = k + 1 == parts.size();
    const bool motorName = (k == 1 && parts[0] == "motors") ||
                           (k == 2 && parts[0] == "model" && parts[1] == "lockedJoints" && last);
    if (!node->is_object()) fail(source, key, "unknown key (--set)");
    if (!node->contains(parts[k])) {
      if (!motorName) fail(source, key, "unknown key (--set)");
      (*node)[parts[k]] = parts[0] == "motors" ? motorDefaults() : json(0.0);
    }
    node = &(*node)[parts[k]];
    if (last) {
      if (node->is_object() && !value.is_object())
        fail(source, key, "is a group of keys, not a value (--set)");
      if (node->is_object()) {
        // A group takes the given keys over its own (unknown ones refused); replacing it
        // whole would drop keys that every later step reads.
        json merged = *node;
        merge(merged, value, key, source);
        *node = merged;
      } else {
        *node = value;
      }
    }
  }
}

double number(const json& value, const std::string& key, const std::string& source) {
  if (!value.is_number()) fail(source, key, "must be a number");
  const double x = value.get<double>();
  if (!std::isfinite(x)) fail(source, key, "must be finite (NaN or Inf given)");
  return x;
}

int integer(const json& value, const std::string& key, const std::string& source, int minimum) {
  const double x = number(value, key, source);
  if (x != std::floor(x) || x < minimum || x > 1e9) {
    fail(source, key, "must be a whole number ≥ " + std::to_string(minimum));
  }
  return static_cast<int>(x);
}

double positive(const json& value, const std::string& key, const std::string& source) {
  const double x = number(value, key, source);
  if (!(x > 0.0)) fail(source, key, "must be positive");
  return x;
}

std::vector<double> numbers(const json& value, const std::string& key, const std::string& source) {
  if (!value.is_array()) fail(source, key, "must be a list of numbers");
  std::vector<double> out;
  for (size_t i = 0; i < value.size(); ++i)
    out.push_back(number(value[i], key + "[" + std::to_string(i) + "]", source));
  return out;
}

Eigen::Vector3d vector3(const json& value, const std::string& key, const std::string& source) {
  const auto v = numbers(value, key, source);
  if (v.size() != 3) fail(source, key, "must have 3 values (x, y, z), got " + std::to_string(v.size()));
  return {v[0], v[1], v[2]};
}

std::string text(const json& value, const std::string& key, const std::string& source) {
  if (!value.is_string()) fail(source, key, "must be a string");
  return value.get<std::string>();
}

// A key that takes one of two names: the value of the name given, or an error naming both.
template <class E>
E oneOf(const json& value, const std::string& key, const std::string& source, const char* first, E firstValue,
        const char* second, E secondValue) {
  const std::string given = text(value, key, source);
  if (given == first) return firstValue;
  if (given == second) return secondValue;
  fail(source, key, std::string("must be \"") + first + "\" or \"" + second + "\", got \"" + given + "\"");
}

// One of a table's names (core/ocp/Formulation.hpp), else the message listing them all:
// must be "a" or "b" (or "a", "b" or "c").
template <typename E, size_t N>
E named(const json& value, const std::string& key, const std::string& source,
        const std::array<std::pair<E, std::string_view>, N>& names) {
  const std::string given = text(value, key, source);
  for (const auto& [v, name] : names)
    if (name == given) return v;
  fail(source, key, "must be " + joinNames(names, "\"") + ", got \"" + given + "\"");
}

WeightSpec weight(const json& value, const std::string& key, const std::string& source) {
  WeightSpec spec;
  if (value.is_number()) {
    spec.form = WeightSpec::Form::Scalar;
    spec.scalar = number(value, key, source);
    return spec;
  }
  if (!value.is_array() || value.empty()) fail(source, key, "must be a number, a diagonal list or a matrix");
  if (!value[0].is_array()) {
    spec.form = WeightSpec::Form::Diagonal;
    spec.diagonal = numbers(value, key, source);
    return spec;
  }
  spec.form = WeightSpec::Form::Full;
  const size_t rows = value.size(), cols = value[0].size();
  spec.full.resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
  for (size_t r = 0; r < rows; ++r) {
    const auto row = numbers(value[r], key + "[" + std::to_string(r) + "]", source);
    if (row.size() != cols) fail(source, key, "rows of a matrix must have equal length");
    for (size_t c = 0; c < cols; ++c)
      spec.full(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = row[c];
  }
  return spec;
}

json weightToJson(const WeightSpec& spec) {
  switch (spec.form) {
    case WeightSpec::Form::Scalar:
      return spec.scalar;
    case WeightSpec::Form::Diagonal:
      return spec.diagonal;
    case WeightSpec::Form::Full: {
      json rows = json::array();
      for (Eigen::Index r = 0; r < spec.full.rows(); ++r) {
        json row = json::array();
        for (Eigen::Index c = 0; c < spec.full.cols(); ++c) row.push_back(spec.full(r, c));
        rows.push_back(row);
      }
      return rows;
    }
  }
  return 0.0;
}

Project fromDocument(const json& d, const std::string& baseDirectory, const std::string& source) {
  Project p;
  p.sourceFile = source;
  if (number(d["schema"], "schema", source) != 1.0) fail(source, "schema", "only schema 1 is known");
  p.name = text(d["name"], "name", source);

  const json& model = d["model"];
  p.urdf = text(model["urdf"], "model.urdf", source);
  if (p.urdf.empty()) fail(source, "model.urdf", "is required (path of the arm's URDF)");
  std::filesystem::path urdfPath(p.urdf);
  if (urdfPath.is_relative() && !baseDirectory.empty())
    urdfPath = std::filesystem::path(baseDirectory) / urdfPath;
  p.urdfPath = urdfPath.lexically_normal().string();
  p.tipLink = text(model["tip"], "model.tip", source);
  p.payloadOffset = vector3(model["payloadOffset"], "model.payloadOffset", source);
  p.gravity = vector3(model["gravity"], "model.gravity", source);
  if (!model["packagePath"].is_array()) fail(source, "model.packagePath", "must be a list of folders");
  for (const auto& entry : model["packagePath"]) {
    std::filesystem::path folder(text(entry, "model.packagePath", source));
    if (folder.is_relative() && !baseDirectory.empty())
      folder = std::filesystem::path(baseDirectory) / folder;
    p.packagePath.push_back(folder.lexically_normal().string());
  }

  if (!model["lockedJoints"].is_object())
    fail(source, "model.lockedJoints", "must be an object: joint name → position (deg, or m for prismatic joints)");
  for (auto it = model["lockedJoints"].begin(); it != model["lockedJoints"].end(); ++it)
    p.lockedJoints[it.key()] = number(it.value(), "model.lockedJoints." + it.key(), source);

  const json& c = d["constraints"];
  for (const char* key : {"jointPosition", "jointVelocity", "torque"})
    if (!c[key].is_boolean()) fail(source, std::string("constraints.") + key, "must be true or false");
  p.constraints.jointPosition = c["jointPosition"].get<bool>();
  p.constraints.jointVelocity = c["jointVelocity"].get<bool>();
  p.constraints.torque = c["torque"].get<bool>();

  if (!d["motors"].is_object()) fail(source, "motors", "must be an object keyed by joint name");
  for (auto it = d["motors"].begin(); it != d["motors"].end(); ++it) {
    const std::string key = "motors." + it.key();
    MotorEntry motor;
    motor.stallTorque = positive(it.value()["stallTorque"], key + ".stallTorque", source);
    motor.noLoadSpeed = positive(it.value()["noLoadSpeed"], key + ".noLoadSpeed", source);
    motor.rotorInertia = number(it.value()["rotorInertia"], key + ".rotorInertia", source);
    if (motor.rotorInertia < 0.0) fail(source, key + ".rotorInertia", "must not be negative (kg·m²)");
    p.motors[it.key()] = motor;
  }

  const json& task = d["task"];
  p.task.q0Degrees = numbers(task["q0"], "task.q0", source);
  p.task.qfDegrees = numbers(task["qf"], "task.qf", source);
  p.task.qd0Degrees = numbers(task["qd0"], "task.qd0", source);
  p.task.qdfDegrees = numbers(task["qdf"], "task.qdf", source);
  if (p.task.q0Degrees.empty()) fail(source, "task.q0", "is required (start configuration, degrees)");
  if (p.task.qfDegrees.size() != p.task.q0Degrees.size()) {
    fail(source, "task.qf",
         "must have as many values as task.q0 (" + std::to_string(p.task.q0Degrees.size()) + ")");
  }
  p.task.tf = number(task["tf"], "task.tf", source);
  if (!(p.task.tf > 0.0)) fail(source, "task.tf", "must be positive (travel time, s)");

  const json& w = d["weights"];
  p.weights.W1 = weight(w["W1"], "weights.W1", source);
  p.weights.W2 = weight(w["W2"], "weights.W2", source);
  p.weights.R = weight(w["R"], "weights.R", source);
  p.weights.Wp = weight(w["Wp"], "weights.Wp", source);
  p.weights.Wv = weight(w["Wv"], "weights.Wv", source);

  p.mp = number(d["payload"]["mp"], "payload.mp", source);
  if (p.mp < 0.0) fail(source, "payload.mp", "must not be negative (kg)");

  const json& s = d["solver"];
  SolverSettings& solver = p.solver;
  OcpSolveSettings& solve = p.solver.solve;
  PayloadSearchSettings& search = p.solver.search;
  solve.method = named(s["method"], "solver.method", source, kSolverMethodNames);
  solver.dynamics =
      oneOf(s["dynamics"], "solver.dynamics", source, "auto", DynamicsKernel::Auto, "spatial", DynamicsKernel::Spatial);
  solver.costates = named(s["costates"], "solver.costates", source, kCostateFormulationNames);
  solve.tol = positive(s["tol"], "solver.tol", source);
  solve.absTol = positive(s["absTol"], "solver.absTol", source);
  search.epsilon = positive(s["epsilon"], "solver.epsilon", source);
  search.accuracy = positive(s["payloadAccuracy"], "solver.payloadAccuracy", source);
  search.mpMin = number(s["mp_min"], "solver.mp_min", source);
  if (search.mpMin < 0.0) fail(source, "solver.mp_min", "must not be negative (kg)");
  search.step = positive(s["step"], "solver.step", source);
  solve.nodeCap = integer(s["nodeCap"], "solver.nodeCap", source, 4);
  solve.initialNodes = integer(s["initialNodes"], "solver.initialNodes", source, 3);
  if (solve.initialNodes > solve.nodeCap)
    fail(source, "solver.initialNodes", "must not exceed solver.nodeCap");
  solve.maxNewtonIterations = integer(s["maxNewtonIterations"], "solver.maxNewtonIterations", source, 1);
  solve.timeCap = positive(s["timeCap"], "solver.timeCap", source);
  search.timeCap = positive(s["searchTimeCap"], "solver.searchTimeCap", source);
  if (!s["continuation"].is_boolean()) fail(source, "solver.continuation", "must be true or false");
  solve.continuation = s["continuation"].get<bool>();
  if (!s["searchFailFast"].is_boolean()) fail(source, "solver.searchFailFast", "must be true or false");
  search.failFast = s["searchFailFast"].get<bool>();
  solve.shootingSegments = integer(s["shootingSegments"], "solver.shootingSegments", source, 1);
  solve.threads = integer(s["threads"], "solver.threads", source, 1);
  if (solve.threads > kMaxSolverThreads)
    fail(source, "solver.threads", "must not exceed " + std::to_string(kMaxSolverThreads));
  return p;
}

bool symmetric(const Eigen::MatrixXd& m) {
  return (m - m.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * (1.0 + m.cwiseAbs().maxCoeff());
}

void checkWeight(const WeightSpec& spec, int n, const std::string& key, bool definite,
                 const std::string& source) {
  const Eigen::MatrixXd m = spec.matrix(n, key);
  if (!symmetric(m)) fail(source, key, "must be symmetric");
  const Eigen::VectorXd eigenvalues = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(m).eigenvalues();
  const double smallest = eigenvalues.minCoeff();
  if (definite && !(smallest > 0.0)) fail(source, key, "must be positive definite");
  if (!definite && smallest < -1e-12 * (1.0 + eigenvalues.cwiseAbs().maxCoeff())) {
    fail(source, key, "must be positive semi-definite");
  }
}

}  // namespace

Eigen::MatrixXd WeightSpec::matrix(int n, const std::string& key) const {
  switch (form) {
    case Form::Scalar:
      return scalar * Eigen::MatrixXd::Identity(n, n);
    case Form::Diagonal:
      if (static_cast<int>(diagonal.size()) != n) {
        throw ProjectError(key + ": " + std::to_string(diagonal.size()) + " diagonal values for an arm of " +
                           std::to_string(n) + " joints");
      }
      return Eigen::Map<const Eigen::VectorXd>(diagonal.data(), n).asDiagonal();
    case Form::Full:
      if (full.rows() != n || full.cols() != n) {
        throw ProjectError(key + ": a " + std::to_string(full.rows()) + "×" + std::to_string(full.cols()) +
                           " matrix for an arm of " + std::to_string(n) + " joints");
      }
      return full;
  }
  return {};
}

Project loadProjectString(const std::string& text, const std::string& baseDirectory,
                          const std::vector<std::string>& overrides, const std::string& sourceName) {
  if (text.size() > kMaxProjectBytes) {
    fail(sourceName, "",
         "the project text is " + std::to_string(text.size()) + " bytes, over the " +
             byteCapText(kMaxProjectBytes) + " cap");
  }
  json user = json::parse(text, nullptr, false);
  if (user.is_discarded()) {
    // Parse again with exceptions for the position of the error.
    try {
      const json reparsed = json::parse(text);
      (void)reparsed;
    } catch (const json::exception& error) {  // parse_error, and out_of_range for 1e400
      fail(sourceName, "", std::string("not valid JSON: ") + error.what());
    }
    fail(sourceName, "", "not valid JSON");
  }
  json document = defaults();
  merge(document, user, "", sourceName);
  for (const auto& assignment : overrides) applyOverride(document, assignment, sourceName);
  return fromDocument(document, baseDirectory, sourceName);
}

Project loadProjectFile(const std::string& path, const std::vector<std::string>& overrides) {
  // Refused before it is read: the size first (docs/reliability.md, Limits).
  if (const std::string problem = fileSizeProblem(path, kMaxProjectBytes, "project file"); !problem.empty())
    throw ProjectError(problem);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ProjectError(path + ": cannot open the project file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string folder = std::filesystem::path(path).parent_path().string();
  return loadProjectString(buffer.str(), folder, overrides, path);
}

std::string projectToJson(const Project& p) {
  json d = defaults();
  d["name"] = p.name;
  d["model"]["urdf"] = p.urdf;
  d["model"]["tip"] = p.tipLink;
  d["model"]["payloadOffset"] = {p.payloadOffset.x(), p.payloadOffset.y(), p.payloadOffset.z()};
  d["model"]["gravity"] = {p.gravity.x(), p.gravity.y(), p.gravity.z()};
  d["model"]["packagePath"] = p.packagePath;
  for (const auto& [joint, position] : p.lockedJoints) d["model"]["lockedJoints"][joint] = position;
  d["constraints"] = {{"jointPosition", p.constraints.jointPosition},
                      {"jointVelocity", p.constraints.jointVelocity},
                      {"torque", p.constraints.torque}};
  for (const auto& [joint, motor] : p.motors) {
    d["motors"][joint] = {{"stallTorque", motor.stallTorque},
                          {"noLoadSpeed", motor.noLoadSpeed},
                          {"rotorInertia", motor.rotorInertia}};
  }
  d["task"] = {{"q0", p.task.q0Degrees},
               {"qf", p.task.qfDegrees},
               {"qd0", p.task.qd0Degrees},
               {"qdf", p.task.qdfDegrees},
               {"tf", p.task.tf}};
  d["weights"] = {{"W1", weightToJson(p.weights.W1)},
                  {"W2", weightToJson(p.weights.W2)},
                  {"R", weightToJson(p.weights.R)},
                  {"Wp", weightToJson(p.weights.Wp)},
                  {"Wv", weightToJson(p.weights.Wv)}};
  d["payload"]["mp"] = p.mp;
  d["solver"] = solverToJson(p.solver);
  return d.dump(2) + "\n";
}

void validateForJoints(const Project& p, int n) {
  const std::string& source = p.sourceFile.empty() ? std::string("project") : p.sourceFile;
  auto checkLength = [&](const std::vector<double>& v, const char* key, bool mayBeEmpty) {
    if (mayBeEmpty && v.empty()) return;
    if (static_cast<int>(v.size()) != n) {
      fail(source, key, std::to_string(v.size()) + " values for an arm of " + std::to_string(n) + " joints");
    }
  };
  checkLength(p.task.q0Degrees, "task.q0", false);
  checkLength(p.task.qfDegrees, "task.qf", false);
  checkLength(p.task.qd0Degrees, "task.qd0", true);
  checkLength(p.task.qdfDegrees, "task.qdf", true);
  try {
    checkWeight(p.weights.W1, n, "weights.W1", false, source);
    checkWeight(p.weights.W2, n, "weights.W2", false, source);
    checkWeight(p.weights.R, n, "weights.R", true, source);
    checkWeight(p.weights.Wp, n, "weights.Wp", false, source);
    checkWeight(p.weights.Wv, n, "weights.Wv", false, source);
  } catch (const ProjectError& error) {
    const std::string what = error.what();
    if (what.rfind(source, 0) == 0) throw;
    throw ProjectError(source + ": " + what);
  }
}

}  // namespace payload
