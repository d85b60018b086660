#include "app/cli/ModelCommand.hpp"

#include "app/cli/CliProject.hpp"
#include "app/cli/FlagTable.hpp"
#include "app/cli/VerbRunner.hpp"

#include "core/model/MotorData.hpp"
#include "core/model/UrdfLoader.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace payload::cli {

namespace {

constexpr const char* kUsage =
    "Usage: payload-cli model URDF [--tip LINK] [--json]\n"
    "\n"
    "Print the serial chain root -> tip of a URDF (joints, axes, limits), the mass, centre of\n"
    "mass and inertia of each moving body (fixed links merged), and the motor data taken\n"
    "from the <limit effort velocity> of each joint.\n"
    "\n"
    "Joints off the chain (gripper fingers, sensor mounts) are locked at 0 (or their nearest\n"
    "limit) and listed; a project sets their positions with model.lockedJoints.\n"
    "\n";

const char* typeName(JointType type) {
  switch (type) {
    case JointType::Revolute:
      return "revolute";
    case JointType::Continuous:
      return "continuous";
    case JointType::Prismatic:
      return "prismatic";
  }
  return "?";
}

nlohmann::json vec(const Eigen::Vector3d& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

double totalMass(const RobotModel& model) {
  double mass = 0.0;
  for (const auto& body : model.bodies) mass += body.mass;
  return mass;
}

nlohmann::json toJson(const RobotModel& model, const std::vector<Motor>& motors,
                      const std::string& motorError) {
  nlohmann::json out;
  out["name"] = model.name;
  out["source"] = model.sourceFile;
  out["rootLink"] = model.rootLink;
  out["tipLink"] = model.tipLink;
  out["dof"] = model.dof();
  out["gravity"] = vec(model.gravity);
  out["payloadOffset"] = vec(model.payloadOffset);
  out["totalMass"] = totalMass(model);
  out["joints"] = nlohmann::json::array();
  for (int i = 0; i < model.dof(); ++i) {
    const Joint& joint = model.joints[static_cast<size_t>(i)];
    const BodyInertia& body = model.bodies[static_cast<size_t>(i)];
    nlohmann::json j;
    j["name"] = joint.name;
    j["type"] = typeName(joint.type);
    j["axis"] = vec(joint.axis);
    j["childLink"] = joint.childLink;
    j["placementXyz"] = vec(joint.placement.translation());
    j["lower"] = joint.hasPositionLimits ? nlohmann::json(joint.lower) : nlohmann::json();
    j["upper"] = joint.hasPositionLimits ? nlohmann::json(joint.upper) : nlohmann::json();
    j["effort"] = joint.effort;
    j["velocity"] = joint.velocity;
    j["mass"] = body.mass;
    j["com"] = vec(body.com);
    j["inertiaDiagonal"] = vec(body.inertiaAtCom.diagonal());
    j["inertiaProducts"] =
        vec(Eigen::Vector3d(body.inertiaAtCom(0, 1), body.inertiaAtCom(0, 2), body.inertiaAtCom(1, 2)));
    out["joints"].push_back(j);
  }
  out["lockedJoints"] = nlohmann::json::array();
  for (const LockedJoint& locked : model.lockedJoints) {
    const bool prismatic = locked.type == JointType::Prismatic;
    out["lockedJoints"].push_back({{"name", locked.name},
                                   {"type", typeName(locked.type)},
                                   {"position", locked.position},  // rad or m
                                   {"unit", prismatic ? "m" : "rad"},
                                   {"parentLink", locked.parentLink},
                                   {"mimicOf", locked.mimicOf},
                                   {"reason", locked.reason}});
  }
  if (motorError.empty()) {
    out["motors"] = nlohmann::json::array();
    for (const Motor& motor : motors)
      out["motors"].push_back({{"stallTorque", motor.stallTorque},
                               {"noLoadSpeed", motor.noLoadSpeed},
                               {"source", motor.fromUrdfLimits ? "urdf-limits" : "project"}});
  } else {
    out["motors"] = nullptr;
    out["motorsError"] = motorError;
  }
  return out;
}

void printText(const RobotModel& model, const std::vector<Motor>& motors, const std::string& motorError) {
  std::printf("model   %s (%s)\n", model.name.c_str(), model.sourceFile.c_str());
  std::printf("chain   %s -> %s, %d joints\n", model.rootLink.c_str(), model.tipLink.c_str(), model.dof());
  std::printf("gravity (%g, %g, %g) m/s^2; payload point (%g, %g, %g) m in the tip body frame\n\n",
              model.gravity.x(), model.gravity.y(), model.gravity.z(), model.payloadOffset.x(),
              model.payloadOffset.y(), model.payloadOffset.z());
  int w = 16;  // the joint-name column, as wide as the longest name
  for (const Joint& joint : model.joints) w = std::max(w, static_cast<int>(joint.name.size()));
  std::printf("%-3s %-*s %-10s %-22s %-24s %s\n", "#", w, "joint", "type", "axis", "limits", "child link");
  for (int i = 0; i < model.dof(); ++i) {
    const Joint& joint = model.joints[static_cast<size_t>(i)];
    char axis[64], limits[64];
    std::snprintf(axis, sizeof axis, "(%.3g, %.3g, %.3g)", joint.axis.x(), joint.axis.y(), joint.axis.z());
    if (joint.hasPositionLimits)
      std::snprintf(limits, sizeof limits, "[%.4g, %.4g] %s", joint.lower, joint.upper,
                    joint.type == JointType::Prismatic ? "m" : "rad");
    else
      std::snprintf(limits, sizeof limits, "none");
    std::printf("%-3d %-*s %-10s %-22s %-24s %s\n", i + 1, w, joint.name.c_str(), typeName(joint.type), axis,
                limits, joint.childLink.c_str());
  }
  if (!model.lockedJoints.empty()) {
    std::printf("\nlocked  %zu joint(s) off the chain, held still, their bodies lumped into the chain:\n",
                model.lockedJoints.size());
    for (const LockedJoint& locked : model.lockedJoints) {
      const bool prismatic = locked.type == JointType::Prismatic;
      std::printf("        %s (%s, on '%s') at %.6g %s: %s\n", locked.name.c_str(), typeName(locked.type),
                  locked.parentLink.c_str(), prismatic ? locked.position : locked.position * 180.0 / 3.14159265358979323846,
                  prismatic ? "m" : "deg", locked.reason.c_str());
    }
  }
  std::vector<std::string> coms;
  int comWidth = 28;  // as wide as the longest centre of mass
  for (const BodyInertia& body : model.bodies) {
    char com[96];
    std::snprintf(com, sizeof com, "(%.4g, %.4g, %.4g)", body.com.x(), body.com.y(), body.com.z());
    coms.emplace_back(com);
    comWidth = std::max(comWidth, static_cast<int>(coms.back().size()));
  }
  std::printf("\n%-3s %-10s %-*s %s\n", "#", "mass kg", comWidth, "com m (body frame)",
              "inertia diagonal kg*m^2 (at com)");
  for (int i = 0; i < model.dof(); ++i) {
    const BodyInertia& body = model.bodies[static_cast<size_t>(i)];
    std::printf("%-3d %-10.4g %-*s (%.4g, %.4g, %.4g)\n", i + 1, body.mass, comWidth, coms[static_cast<size_t>(i)].c_str(),
                body.inertiaAtCom(0, 0), body.inertiaAtCom(1, 1), body.inertiaAtCom(2, 2));
  }
  std::printf("total mass %.6g kg\n\n", totalMass(model));
  if (!motorError.empty()) {
    std::printf("motors  unavailable: %s\n", motorError.c_str());
    return;
  }
  std::printf("%-3s %-*s %-14s %-14s %s\n", "#", w, "motor", "stall torque", "no-load speed", "K2 = ts/wm");
  for (size_t i = 0; i < motors.size(); ++i) {
    const bool prismatic = model.joints[i].type == JointType::Prismatic;
    std::printf("%-3zu %-*s %-8.4g %-5s %-8.4g %-5s %.4g  (from URDF <limit>)\n", i + 1, w,
                model.joints[i].name.c_str(), motors[i].stallTorque, prismatic ? "N" : "N*m",
                motors[i].noLoadSpeed, prismatic ? "m/s" : "rad/s",
                motors[i].stallTorque / motors[i].noLoadSpeed);
  }
}

// Prints the model of `path`; ModelError (bad URDF) is bad input.
int printModel(const std::string& path, UrdfOptions options, bool json) {
  if (path.empty()) throw UsageError("no URDF given (see payload-cli model --help)");
  const std::string text = readUrdfText(path);
  if (options.tipLink.empty()) {
    // Several leaves: show the longest chain, and say which others there are.
    const std::vector<LeafLink> leaves = urdfLeafLinks(text, path);
    if (leaves.size() > 1) {
      options.tipLink = leaves.front().name;
      std::string others;
      for (size_t k = 1; k < leaves.size(); ++k) others += (k > 1 ? ", " : "") + leaves[k].name;
      std::fprintf(stderr, "payload-cli model: tip '%s' (the end of the longest chain; other leaves: %s; choose with --tip)\n",
                   options.tipLink.c_str(), others.c_str());
    }
  }
  const RobotModel model = loadUrdfString(text, options, path);
  std::vector<Motor> motors;
  std::string motorError;
  try {
    motors = motorsFromUrdfLimits(model, nullptr);
  } catch (const ModelError& error) {
    motorError = error.what();  // the model itself is fine: report, do not fail
  }
  if (json)
    std::printf("%s\n", toJson(model, motors, motorError).dump(2).c_str());
  else
    printText(model, motors, motorError);
  return 0;
}

}  // namespace

int runModelCommand(const Arguments& args) {
  std::string path;
  UrdfOptions options;
  bool json = false;
  FlagTable table("model", kUsage, 15);
  table.word(path, "URDF");
  table.unknownOptionSuffix(" (see payload-cli model --help)");
  table.value(
      "--tip", "LINK",
      "end the chain at LINK (default: the unique leaf link, or with several\n"
      "leaves the end of the longest chain, named on stderr)",
      [&options](const std::string& v) { options.tipLink = v; }, "a link name");
  table.flag("--json", "print one JSON object instead of text", json);
  return runVerb(table, args, [&] { return printModel(path, options, json); });
}

}  // namespace payload::cli
