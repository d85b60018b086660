#pragma once

// URDF → RobotModel: the kinematic tree of a URDF reduced to the serial chain from its root
// link to a tip link, fixed joints merged away (see RobotModel.hpp for the semantics).
//
// Chain semantics (what core/dynamics relies on): world = root link frame;
// T_i = T_{i-1} · joints[i].placement · motion_i(q_i), motion = rotation about axis by q (rad)
// or translation along axis by q (m); bodies[i] is expressed in frame T_i.
//
// Every problem (unreadable file, XML that does not parse, unknown tip link, a branch with
// moving joints off the chain, mimic/planar/floating joints on it, missing or non-physical
// inertia, NaN/Inf) is one payload::ModelError naming the file and the link or joint.

#include "core/model/RobotModel.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace payload {

struct UrdfOptions {
  // Link where the chain ends. Empty: the unique leaf of the tree (error if there are several).
  std::string tipLink;
  // m, payload point in the TIP LINK's frame; the loader stores it in RobotModel::payloadOffset
  // expressed in the tip body's frame (fixed joints after the last moving joint composed in).
  Eigen::Vector3d payloadOffset = Eigen::Vector3d::Zero();
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);  // m/s², world (root link) frame
};

// Where one URDF link ended up: the moving body it was merged into and its pose there.
struct LinkFrame {
  std::string link;
  int body = -1;  // index into RobotModel::bodies; -1 = the world (fixed to the root)
  Eigen::Isometry3d bodyToLink = Eigen::Isometry3d::Identity();  // body frame → link frame
};

// One URDF <visual> element, as written (geometry not loaded; see core/model/Mesh.hpp).
struct UrdfVisual {
  enum class Shape { Mesh, Box, Cylinder, Sphere };
  std::string link;
  Eigen::Isometry3d linkToVisual = Eigen::Isometry3d::Identity();  // <visual><origin>
  Shape shape = Shape::Box;
  std::string filename;                             // Mesh: as written in the URDF
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();  // Mesh: per-axis scale
  Eigen::Vector3d size = Eigen::Vector3d::Zero();   // Box: edges, m
  double radius = 0.0;                              // Cylinder, Sphere: m
  double length = 0.0;                              // Cylinder: along its z, m
  // m, link frame: from the link origin to its first child joint (zero for a leaf); the
  // direction a fallback shape is drawn along.
  Eigen::Vector3d linkExtent = Eigen::Vector3d::Zero();
};

// The model plus the link → body map and the visuals (used to draw the arm).
struct UrdfChain {
  RobotModel model;
  std::vector<LinkFrame> links;     // every link of the root→tip path and its fixed side subtrees
  std::vector<UrdfVisual> visuals;  // the <visual> elements of those links
};

RobotModel loadUrdfFile(const std::string& path, const UrdfOptions& options = {});
RobotModel loadUrdfString(const std::string& xml, const UrdfOptions& options = {},
                          const std::string& sourceName = "<string>");

UrdfChain loadUrdfChainString(const std::string& xml, const UrdfOptions& options = {},
                              const std::string& sourceName = "<string>");
UrdfChain loadUrdfChainFile(const std::string& path, const UrdfOptions& options = {});

// The whole file as a string; ModelError naming the path when missing or unreadable.
std::string readUrdfText(const std::string& path);

}  // namespace payload
