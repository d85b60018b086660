#include "core/model/UrdfLoader.hpp"

#include "core/base/InputLimits.hpp"
#include "core/base/Utf8.hpp"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <numbers>
#include <set>
#include <sstream>
#include <vector>

namespace payload {

namespace {

// console_bridge is process-global: route urdfdom's messages into strings for the duration of
// one parse, so they end up in the ModelError instead of on stderr. urdfdom sometimes logs an
// error (e.g. a mass that is not a number) yet still returns a model with that element
// cleared: an error message therefore counts as a failed parse.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* /*file*/,
           int /*line*/) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR) return;  // warnings and info: dropped
    if (!errors.empty()) errors += "; ";
    errors += text;
  }
  std::string errors;
};

std::mutex& parseMutex() {
  static std::mutex mutex;
  return mutex;
}

// urdfdom links a link to its children by shared_ptr: a URDF whose joints close a loop (a link
// its own ancestor) is a reference cycle that would leak the whole model. Every parsed model
// has its child links cleared before it is released.
void breakLinkCycles(urdf::ModelInterface& model) {
  for (auto& [name, link] : model.links_)
    if (link) link->child_links.clear();
}

class CycleBreaker {
 public:
  explicit CycleBreaker(urdf::ModelInterface& model) : model_(model) {}
  ~CycleBreaker() { breakLinkCycles(model_); }
  CycleBreaker(const CycleBreaker&) = delete;
  CycleBreaker& operator=(const CycleBreaker&) = delete;

 private:
  urdf::ModelInterface& model_;
};

// Before urdfdom sees the text: each link is the child of at most one joint and following
// parents never comes back to a link. A loop would make urdfdom's link tree a shared_ptr cycle,
// leaked whichever way its parse ends (found by fuzzing: fuzz_urdf).
void checkJointsFormATree(const std::string& xml, const std::string& source) {
  TiXmlDocument document;
  document.Parse(xml.c_str());
  const TiXmlElement* robot = document.Error() ? nullptr : document.FirstChildElement("robot");
  if (!robot) return;                                                   // urdfdom says why
  std::map<std::string, std::pair<std::string, std::string>> parentOf;  // child link → (parent link, joint)
  for (const TiXmlElement* joint = robot->FirstChildElement("joint"); joint;
       joint = joint->NextSiblingElement("joint")) {
    const TiXmlElement* parent = joint->FirstChildElement("parent");
    const TiXmlElement* child = joint->FirstChildElement("child");
    const char* parentLink = parent ? parent->Attribute("link") : nullptr;
    const char* childLink = child ? child->Attribute("link") : nullptr;
    if (!parentLink || !childLink) continue;  // urdfdom says why
    const char* name = joint->Attribute("name");
    const std::string jointName = name ? name : "";
    const auto [it, inserted] = parentOf.try_emplace(childLink, parentLink, jointName);
    if (!inserted) {
      throw ModelError(source + ": link '" + childLink + "' is the child of two joints ('" +
                       it->second.second + "' and '" + jointName + "'); a URDF must be a tree");
    }
  }
  // Walk up from every link once: 1 = on the current walk, 2 = leads to a root.
  std::map<std::string, int> state;
  for (const auto& [start, unused] : parentOf) {
    std::vector<std::string> walk;
    std::string link = start;
    while (state[link] == 0) {
      state[link] = 1;
      walk.push_back(link);
      const auto up = parentOf.find(link);
      if (up == parentOf.end()) break;
      link = up->second.first;
      if (state[link] == 1) {
        throw ModelError(source + ": link '" + link + "' is its own ancestor: joint '" +
                         parentOf[link].second + "' closes a loop; a URDF must be a tree");
      }
    }
    for (const auto& visited : walk) state[visited] = 2;
  }
}

// The parsed model, or null with `errors` saying why.
urdf::ModelInterfaceSharedPtr parseCapturing(const std::string& xml, std::string& errors) {
  std::lock_guard<std::mutex> lock(parseMutex());
  CapturingHandler handler;
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& error) {
    handler.errors += std::string(handler.errors.empty() ? "" : "; ") + error.what();
    model.reset();
  }
  console_bridge::restorePreviousOutputHandler();
  errors = handler.errors;
  // urdfdom's messages often end with a newline; keep the ModelError on one line.
  for (char& c : errors)
    if (c == '\n' || c == '\r') c = ' ';
  while (!errors.empty() && errors.back() == ' ') errors.pop_back();
  if (!errors.empty() && model) {
    breakLinkCycles(*model);
    model.reset();
  }
  return model;
}

bool finite(double v) { return std::isfinite(v); }

Eigen::Isometry3d toIsometry(const urdf::Pose& pose, const std::string& where) {
  const auto& p = pose.position;
  const auto& r = pose.rotation;
  for (double v : {p.x, p.y, p.z, r.x, r.y, r.z, r.w})
    if (!finite(v)) throw ModelError(where + ": <origin> has a non-finite number");
  Eigen::Quaterniond quaternion(r.w, r.x, r.y, r.z);
  if (quaternion.norm() < 1e-12) throw ModelError(where + ": <origin> rotation is degenerate");
  quaternion.normalize();
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.linear() = quaternion.toRotationMatrix();
  transform.translation() = Eigen::Vector3d(p.x, p.y, p.z);
  return transform;
}

bool isMoving(const urdf::Joint& joint) { return joint.type != urdf::Joint::FIXED; }

// The rigid motion of a joint held at `position` (rad about the axis, or m along it); planar
// and floating joints are held at their origin.
Eigen::Isometry3d heldMotion(const urdf::Joint& joint, double position) {
  const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  if (position == 0.0 || !axis.allFinite() || axis.norm() < 1e-12) return motion;
  if (joint.type == urdf::Joint::PRISMATIC)
    motion.translation() = position * axis.normalized();  // m, joint frame
  else if (joint.type == urdf::Joint::REVOLUTE || joint.type == urdf::Joint::CONTINUOUS)
    motion.linear() = Eigen::AngleAxisd(position, axis.normalized()).toRotationMatrix();
  return motion;
}

// Where xacro macros were left in the text ("" when none): such a file is a template, not a URDF.
std::string xacroLeftover(const std::string& xml) {
  for (const char* marker : {"<xacro:", "$(find", "$(arg", "${"}) {
    if (xml.find(marker) != std::string::npos) return marker;
  }
  return {};
}

// Mass properties accumulated about the body origin, so merging is exact.
struct BodyAccumulator {
  double mass = 0.0;                                          // kg
  Eigen::Vector3d firstMoment = Eigen::Vector3d::Zero();      // kg·m, body frame
  Eigen::Matrix3d inertiaAtOrigin = Eigen::Matrix3d::Zero();  // kg·m², about body origin
  bool hasInertial = false;
};

Eigen::Matrix3d skewSquareTerm(const Eigen::Vector3d& c) {
  // Parallel-axis term: |c|²·1 − c·cᵀ.
  return c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose();
}

// How a tip is usually named in public descriptions (tool0, panda_hand_tcp, *_end_effector).
bool looksLikeEndEffector(const std::string& name) {
  for (const char* marker : {"tool0", "tcp", "end_effector"})
    if (name.find(marker) != std::string::npos) return true;
  return false;
}

// Leaves of the tree, the end of the longest chain first: most revolute joints on the way (a
// gripper's prismatic fingers do not lengthen the arm), then a name that reads as an
// end-effector, then most moving joints, most joints, name.
std::vector<LeafLink> rankLeaves(const urdf::ModelInterface& model) {
  struct Ranked {
    LeafLink leaf;
    int revolute = 0;
    bool endEffector = false;
  };
  std::vector<Ranked> ranked;
  for (const auto& [name, link] : model.links_) {
    if (!link || !link->child_joints.empty()) continue;
    Ranked r;
    r.leaf.name = name;
    r.endEffector = looksLikeEndEffector(name);
    int guard = 0;
    for (urdf::LinkConstSharedPtr at = link; at && at->parent_joint && guard < 100000; at = at->getParent(), ++guard) {
      ++r.leaf.depth;
      if (isMoving(*at->parent_joint)) ++r.leaf.movingJoints;
      if (at->parent_joint->type == urdf::Joint::REVOLUTE || at->parent_joint->type == urdf::Joint::CONTINUOUS)
        ++r.revolute;
    }
    ranked.push_back(r);
  }
  std::sort(ranked.begin(), ranked.end(), [](const Ranked& a, const Ranked& b) {
    if (a.revolute != b.revolute) return a.revolute > b.revolute;
    if (a.endEffector != b.endEffector) return a.endEffector;
    if (a.leaf.movingJoints != b.leaf.movingJoints) return a.leaf.movingJoints > b.leaf.movingJoints;
    if (a.leaf.depth != b.leaf.depth) return a.leaf.depth > b.leaf.depth;
    return a.leaf.name < b.leaf.name;
  });
  std::vector<LeafLink> leaves;
  for (const auto& r : ranked) leaves.push_back(r.leaf);
  return leaves;
}

class ChainBuilder {
 public:
  ChainBuilder(const urdf::ModelInterface& urdf, std::string source, const UrdfOptions& options)
      : urdf_(urdf), source_(std::move(source)), options_(options) {}

  UrdfChain build() {
    const auto root = urdf_.getRoot();
    if (!root) throw ModelError(source_ + ": the URDF has no root link");
    const auto tip = findTip();

    // The unique path root → tip, read backwards along parent joints.
    std::vector<urdf::LinkConstSharedPtr> pathLinks;
    std::vector<urdf::JointConstSharedPtr> pathJoints;
    for (urdf::LinkConstSharedPtr link = tip; link; link = link->getParent()) {
      pathLinks.insert(pathLinks.begin(), link);
      if (link->parent_joint) pathJoints.insert(pathJoints.begin(), link->parent_joint);
    }
    for (const auto& joint : pathJoints) {
      checkChainJoint(*joint);
      if (isMoving(*joint)) onChain_.insert(joint->name);
    }
    const auto moving = std::count_if(pathJoints.begin(), pathJoints.end(),
                                      [](const auto& joint) { return isMoving(*joint); });
    if (moving > kMaxChainJoints) {
      throw ModelError(source_ + ": the chain from '" + root->name + "' to '" + tip->name + "' has " +
                       std::to_string(moving) + " moving joints, over the cap of " +
                       std::to_string(kMaxChainJoints));
    }

    UrdfChain chain;
    RobotModel& model = chain.model;
    model.name = urdf_.getName();
    model.sourceFile = source_;
    model.rootLink = root->name;
    model.tipLink = tip->name;
    for (int k = 0; k < 3; ++k)
      if (!finite(options_.gravity(k)) || !finite(options_.payloadOffset(k)))
        throw ModelError(source_ + ": gravity and payload offset must be finite");
    model.gravity = options_.gravity;

    int body = -1;                                                 // -1: still on the world
    Eigen::Isometry3d bodyToLink = Eigen::Isometry3d::Identity();  // body frame → current link
    for (size_t k = 0; k < pathLinks.size(); ++k) {
      const urdf::Joint* next = k < pathJoints.size() ? pathJoints[k].get() : nullptr;
      addLinkWithFixedSubtrees(*pathLinks[k], next, body, bodyToLink, chain.links);
      if (!next) break;
      const Eigen::Isometry3d origin = toIsometry(next->parent_to_joint_origin_transform, jointWhere(*next));
      if (!isMoving(*next)) {
        bodyToLink = bodyToLink * origin;
        continue;
      }
      model.joints.push_back(makeJoint(*next, bodyToLink * origin));
      accumulators_.emplace_back();
      body = static_cast<int>(model.joints.size()) - 1;
      bodyToLink = Eigen::Isometry3d::Identity();
    }
    if (model.joints.empty())
      throw ModelError(source_ + ": no moving joint between root link '" + root->name + "' and tip link '" +
                       tip->name + "' (empty chain)");

    for (size_t i = 0; i < model.joints.size(); ++i) model.bodies.push_back(finishBody(i, model.joints[i]));
    model.payloadOffset = bodyToLink * options_.payloadOffset;  // m, tip body frame
    checkLockedNames();
    model.lockedJoints = locked_;
    chain.visuals = std::move(visuals_);
    return chain;
  }

 private:
  std::string jointWhere(const urdf::Joint& joint) const { return source_ + ": joint '" + joint.name + "'"; }
  std::string linkWhere(const std::string& link) const { return source_ + ": link '" + link + "'"; }

  // Every name given a locked position must be a joint that was locked.
  void checkLockedNames() const {
    for (const auto& [name, value] : options_.lockedPositions) {
      bool found = false;
      for (const auto& locked : locked_) found = found || locked.name == name;
      if (found) continue;
      std::string why = "is not a joint of the URDF";
      if (onChain_.count(name)) why = "is on the chain (it moves; only joints off the chain are locked)";
      else if (const auto joint = urdf_.getJoint(name)) why = isMoving(*joint) ? "is not reached from the chain" : "is a fixed joint";
      throw ModelError(source_ + ": locked joint '" + name + "' " + why);
    }
  }

  urdf::LinkConstSharedPtr findTip() const {
    if (!options_.tipLink.empty()) {
      const auto tip = urdf_.getLink(options_.tipLink);
      if (!tip) throw ModelError(source_ + ": tip link '" + options_.tipLink + "' does not exist");
      return tip;
    }
    std::vector<std::string> leaves;
    for (const auto& [name, link] : urdf_.links_)
      if (link->child_joints.empty()) leaves.push_back(name);
    if (leaves.size() == 1) return urdf_.getLink(leaves.front());
    std::string list;
    for (const auto& name : leaves) list += (list.empty() ? "'" : ", '") + name + "'";
    const auto ranked = rankLeaves(urdf_);
    throw ModelError(source_ + ": the tree has several leaf links (" + list +
                     "); choose the tip link (the end of the longest chain is '" + ranked.front().name + "')");
  }

  void checkChainJoint(const urdf::Joint& joint) const {
    if (joint.mimic)
      throw ModelError(jointWhere(joint) + ": mimic joint (of '" + joint.mimic->joint_name +
                       "') on the root-to-tip chain: not supported; end the chain before it or "
                       "make it a joint of its own");
    switch (joint.type) {
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS:
      case urdf::Joint::PRISMATIC:
      case urdf::Joint::FIXED:
        return;
      case urdf::Joint::PLANAR:
        throw ModelError(jointWhere(joint) + ": planar joints are not supported on the chain");
      case urdf::Joint::FLOATING:
        throw ModelError(jointWhere(joint) + ": floating joints are not supported on the chain");
      default:
        throw ModelError(jointWhere(joint) + ": joint type unknown");
    }
  }

  Joint makeJoint(const urdf::Joint& source, const Eigen::Isometry3d& placement) const {
    Joint joint;
    joint.name = source.name;
    joint.childLink = source.child_link_name;
    joint.placement = placement;
    joint.type = source.type == urdf::Joint::PRISMATIC    ? JointType::Prismatic
                 : source.type == urdf::Joint::CONTINUOUS ? JointType::Continuous
                                                          : JointType::Revolute;
    const Eigen::Vector3d axis(source.axis.x, source.axis.y, source.axis.z);
    if (!axis.allFinite()) throw ModelError(jointWhere(source) + ": <axis> has a non-finite number");
    if (axis.norm() < 1e-12) throw ModelError(jointWhere(source) + ": <axis> is the zero vector");
    joint.axis = axis.normalized();
    if (const auto& limits = source.limits) {
      for (double v : {limits->lower, limits->upper, limits->effort, limits->velocity})
        if (!finite(v)) throw ModelError(jointWhere(source) + ": <limit> has a non-finite number");
      if (limits->effort < 0.0 || limits->velocity < 0.0)
        throw ModelError(jointWhere(source) + ": <limit> effort and velocity must not be negative");
      joint.effort = limits->effort;      // N·m or N
      joint.velocity = limits->velocity;  // rad/s or m/s
      // Continuous joints have no position limits; lower == upper (both default 0) reads as none.
      if (joint.type != JointType::Continuous && limits->lower != limits->upper) {
        if (limits->lower > limits->upper)
          throw ModelError(jointWhere(source) + ": <limit> lower is above upper");
        joint.hasPositionLimits = true;
        joint.lower = limits->lower;
        joint.upper = limits->upper;
      }
    }
    return joint;
  }

  // Records `link` (pose bodyToLink in `body`), adds its inertia to that body, and merges every
  // child subtree except the chain's own next joint: fixed joints as they are, moving joints
  // held at their locked position (RobotModel::lockedJoints).
  void addLinkWithFixedSubtrees(const urdf::Link& link, const urdf::Joint* chainJoint, int body,
                                const Eigen::Isometry3d& bodyToLink, std::vector<LinkFrame>& frames) {
    frames.push_back({link.name, body, bodyToLink});
    addInertial(link, body, bodyToLink);
    addVisuals(link);
    for (const auto& child : link.child_joints) {
      if (child.get() == chainJoint) continue;
      const auto childLink = urdf_.getLink(child->child_link_name);
      if (!childLink) continue;
      Eigen::Isometry3d origin = toIsometry(child->parent_to_joint_origin_transform, jointWhere(*child));
      if (isMoving(*child)) origin = origin * heldMotion(*child, lock(*child, link.name));
      addLinkWithFixedSubtrees(*childLink, nullptr, body, bodyToLink * origin, frames);
    }
  }

  // The position a joint off the chain is held at (rad or m), recorded once in locked_.
  double lock(const urdf::Joint& joint, const std::string& parentLink) {
    LockedJoint locked;
    locked.name = joint.name;
    locked.parentLink = parentLink;
    locked.type = joint.type == urdf::Joint::PRISMATIC    ? JointType::Prismatic
                  : joint.type == urdf::Joint::CONTINUOUS ? JointType::Continuous
                                                          : JointType::Revolute;
    locked.position = heldPosition(joint, locked.reason, 0);
    if (joint.mimic) locked.mimicOf = joint.mimic->joint_name;
    locked_.push_back(locked);
    return locked.position;
  }

  // The joint's limits when it has a position range (revolute, prismatic with lower < upper).
  static bool positionRange(const urdf::Joint& joint, double& lower, double& upper) {
    if (!joint.limits) return false;
    if (joint.type != urdf::Joint::REVOLUTE && joint.type != urdf::Joint::PRISMATIC) return false;
    lower = joint.limits->lower;
    upper = joint.limits->upper;
    return std::isfinite(lower) && std::isfinite(upper) && lower < upper;
  }

  double heldPosition(const urdf::Joint& joint, std::string& reason, int depth) const {
    const bool prismatic = joint.type == urdf::Joint::PRISMATIC;
    const char* unit = prismatic ? " m" : " rad";
    if (joint.type == urdf::Joint::PLANAR || joint.type == urdf::Joint::FLOATING) {
      reason = "held at its origin (planar or floating joint off the chain)";
      return 0.0;
    }
    double lower = 0.0, upper = 0.0;
    const bool ranged = positionRange(joint, lower, upper);
    const auto given = options_.lockedPositions.find(joint.name);
    if (given != options_.lockedPositions.end()) {
      const bool degrees = options_.lockedPositionsInDegrees && !prismatic;
      const double value = degrees ? given->second * std::numbers::pi / 180.0 : given->second;
      if (!std::isfinite(value)) throw ModelError(jointWhere(joint) + ": locked position is not finite");
      if (ranged && (value < lower - 1e-12 || value > upper + 1e-12)) {
        const double toUser = degrees ? 180.0 / std::numbers::pi : 1.0;
        std::ostringstream text;
        text << jointWhere(joint) << ": locked position " << given->second << (degrees ? " deg" : unit)
             << " is outside its limits [" << lower * toUser << ", " << upper * toUser << "]"
             << (degrees ? " deg" : unit);
        throw ModelError(text.str());
      }
      reason = "project value";
      return value;
    }
    double position = 0.0;
    if (joint.mimic) {  // q = multiplier · q_mimicked + offset
      const auto master = urdf_.getJoint(joint.mimic->joint_name);
      double masterPosition = 0.0;
      if (!master) {
        reason = "mimic of '" + joint.mimic->joint_name + "' (no such joint: taken as 0)";
      } else if (onChain_.count(master->name)) {
        reason = "mimic of chain joint '" + master->name + "' at its q = 0";
      } else if (depth < 16) {
        std::string unused;
        masterPosition = heldPosition(*master, unused, depth + 1);
        reason = "mimic of '" + master->name + "'";
      }
      position = joint.mimic->multiplier * masterPosition + joint.mimic->offset;
      if (!std::isfinite(position)) throw ModelError(jointWhere(joint) + ": <mimic> gives a non-finite position");
    } else {
      reason = "reference 0";
    }
    if (ranged && (position < lower || position > upper)) {
      position = std::clamp(position, lower, upper);
      reason += ", moved to the nearest limit (outside its range)";
    }
    return position;
  }

  void addVisuals(const urdf::Link& link) {
    Eigen::Vector3d extent = Eigen::Vector3d::Zero();
    if (!link.child_joints.empty()) {
      const auto& p = link.child_joints.front()->parent_to_joint_origin_transform.position;
      extent = Eigen::Vector3d(p.x, p.y, p.z);
      if (!extent.allFinite()) extent.setZero();
    }
    for (const auto& visual : link.visual_array) {
      if (!visual || !visual->geometry) continue;
      UrdfVisual out;
      out.link = link.name;
      out.linkToVisual = toIsometry(visual->origin, linkWhere(link.name) + " <visual>");
      out.linkExtent = extent;
      const auto& geometry = *visual->geometry;
      switch (geometry.type) {
        case urdf::Geometry::MESH: {
          const auto& mesh = static_cast<const urdf::Mesh&>(geometry);
          out.shape = UrdfVisual::Shape::Mesh;
          out.filename = mesh.filename;
          out.scale = Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z);
          break;
        }
        case urdf::Geometry::BOX: {
          const auto& box = static_cast<const urdf::Box&>(geometry);
          out.shape = UrdfVisual::Shape::Box;
          out.size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& cylinder = static_cast<const urdf::Cylinder&>(geometry);
          out.shape = UrdfVisual::Shape::Cylinder;
          out.radius = cylinder.radius;
          out.length = cylinder.length;
          break;
        }
        case urdf::Geometry::SPHERE:
          out.shape = UrdfVisual::Shape::Sphere;
          out.radius = static_cast<const urdf::Sphere&>(geometry).radius;
          break;
        default:
          continue;
      }
      visuals_.push_back(std::move(out));
    }
  }

  void addInertial(const urdf::Link& link, int body, const Eigen::Isometry3d& bodyToLink) {
    const auto& inertial = link.inertial;
    if (!inertial) return;
    const std::string where = linkWhere(link.name);
    const double m = inertial->mass;  // kg
    for (double v :
         {m, inertial->ixx, inertial->ixy, inertial->ixz, inertial->iyy, inertial->iyz, inertial->izz})
      if (!finite(v)) throw ModelError(where + ": <inertial> has a non-finite number");
    if (m < 0.0) throw ModelError(where + ": negative mass " + std::to_string(m) + " kg");
    Eigen::Matrix3d inertia;  // kg·m², about com, inertial-frame axes
    inertia << inertial->ixx, inertial->ixy, inertial->ixz, inertial->ixy, inertial->iyy, inertial->iyz,
        inertial->ixz, inertial->iyz, inertial->izz;
    const Eigen::Vector3d eigenvalues = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia).eigenvalues();
    const double scale = std::max(1.0, inertia.cwiseAbs().maxCoeff());
    if (m > 0.0 && eigenvalues.minCoeff() <= 0.0)
      throw ModelError(where + ": inertia is not positive definite (smallest eigenvalue " +
                       std::to_string(eigenvalues.minCoeff()) + " kg·m²)");
    if (m == 0.0 && eigenvalues.minCoeff() < -1e-12 * scale)
      throw ModelError(where + ": inertia of a massless link is not positive semi-definite");
    if (body < 0) return;  // fixed to the world: no dynamics

    const Eigen::Isometry3d bodyToInertial = bodyToLink * toIsometry(inertial->origin, where + " <inertial>");
    const Eigen::Matrix3d R = bodyToInertial.linear();
    const Eigen::Vector3d c = bodyToInertial.translation();  // m, com in body frame
    BodyAccumulator& acc = accumulators_[static_cast<size_t>(body)];
    acc.hasInertial = true;
    acc.mass += m;
    acc.firstMoment += m * c;
    acc.inertiaAtOrigin += R * inertia * R.transpose() + m * skewSquareTerm(c);  // parallel axis
  }

  BodyInertia finishBody(size_t index, const Joint& joint) const {
    const BodyAccumulator& acc = accumulators_[index];
    const std::string where = source_ + ": joint '" + joint.name + "'";
    if (!acc.hasInertial)
      throw ModelError(where + ": the body it moves (link '" + joint.childLink +
                       "' and its fixed children) has no <inertial>");
    BodyInertia body;
    body.mass = acc.mass;
    if (acc.mass > 0.0) body.com = acc.firstMoment / acc.mass;
    body.inertiaAtCom = acc.inertiaAtOrigin - acc.mass * skewSquareTerm(body.com);
    body.inertiaAtCom = 0.5 * (body.inertiaAtCom + body.inertiaAtCom.transpose()).eval();
    if (acc.mass == 0.0 && body.inertiaAtCom.isZero(0.0))
      throw ModelError(where + ": the body it moves (link '" + joint.childLink +
                       "') has zero mass and inertia");
    return body;
  }

  const urdf::ModelInterface& urdf_;
  std::string source_;
  const UrdfOptions& options_;
  std::vector<BodyAccumulator> accumulators_;
  std::vector<UrdfVisual> visuals_;
  std::vector<LockedJoint> locked_;
  std::set<std::string> onChain_;  // the chain's moving joints
};

}  // namespace

std::string readUrdfText(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) throw ModelError(path + ": URDF file not found");
  if (std::filesystem::is_directory(status)) throw ModelError(path + ": is a directory, not a URDF file");
  // Refused before it is read (docs/reliability.md, Limits).
  if (const std::string problem = fileSizeProblem(path, kMaxUrdfBytes, "URDF file"); !problem.empty())
    throw ModelError(problem);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelError(path + ": cannot open URDF file for reading");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ModelError(path + ": error while reading URDF file");
  return text.str();
}

namespace {

// The text checked (size, UTF-8, xacro, a tree) and parsed; ModelError naming the problem.
urdf::ModelInterfaceSharedPtr parseChecked(const std::string& xml, const std::string& sourceName) {
  if (xml.size() > kMaxUrdfBytes) {
    throw ModelError(sourceName + ": the URDF is " + std::to_string(xml.size()) + " bytes, over the " +
                     byteCapText(kMaxUrdfBytes) + " cap");
  }
  // Before TinyXML (here and inside urdfdom), which trusts UTF-8 lead bytes and reads past
  // the buffer on a truncated sequence at the end (mesh fuzzing, finding 17). A document that
  // declares another encoding is read byte by byte and keeps it.
  if (const std::size_t at = firstInvalidUtf8(xml); at != std::string_view::npos && !declaresOtherXmlEncoding(xml)) {
    throw ModelError(sourceName + ": the URDF is not UTF-8 text (byte " + std::to_string(at) +
                     ") and declares no other encoding");
  }
  if (const std::string marker = xacroLeftover(xml); !marker.empty()) {
    throw ModelError(sourceName + ": the file still holds xacro macros ('" + marker +
                     "'): it is a xacro template, not a URDF; run xacro on it first (xacro FILE.urdf.xacro > FILE.urdf)");
  }
  checkJointsFormATree(xml, sourceName);
  std::string errors;
  auto urdf = parseCapturing(xml, errors);
  if (!urdf) throw ModelError(sourceName + ": URDF does not parse" + (errors.empty() ? "" : ": " + errors));
  if (urdf->links_.size() > kMaxUrdfLinks) {
    breakLinkCycles(*urdf);
    throw ModelError(sourceName + ": the URDF has " + std::to_string(urdf->links_.size()) +
                     " links, over the cap of " + std::to_string(kMaxUrdfLinks));
  }
  return urdf;
}

}  // namespace

UrdfChain loadUrdfChainString(const std::string& xml, const UrdfOptions& options,
                              const std::string& sourceName) {
  const auto urdf = parseChecked(xml, sourceName);
  const CycleBreaker releaseLinks(*urdf);
  return ChainBuilder(*urdf, sourceName, options).build();
}

std::vector<LeafLink> urdfLeafLinks(const std::string& xml, const std::string& sourceName) {
  const auto urdf = parseChecked(xml, sourceName);
  const CycleBreaker releaseLinks(*urdf);
  return rankLeaves(*urdf);
}

UrdfChain loadUrdfChainFile(const std::string& path, const UrdfOptions& options) {
  return loadUrdfChainString(readUrdfText(path), options, path);
}

RobotModel loadUrdfString(const std::string& xml, const UrdfOptions& options, const std::string& sourceName) {
  return loadUrdfChainString(xml, options, sourceName).model;
}

RobotModel loadUrdfFile(const std::string& path, const UrdfOptions& options) {
  return loadUrdfChainFile(path, options).model;
}

}  // namespace payload
