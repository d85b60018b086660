#include "app/cli/LimitViolationsJson.hpp"

#include "core/model/JointConstraints.hpp"
#include "core/ocp/OpenLoopTolerance.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>

namespace payload::cli {

void addLimitViolations(nlohmann::json& out, const std::vector<LimitViolation>& violations,
                        const JointConstraints& enforced) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& v : violations) {
    // deg, deg/s, N·m for revolute joints; m, m/s, N for prismatic ones.
    list.push_back({{"joint", v.joint},
                    {"prismatic", v.prismatic},
                    {"position_deg", v.position},
                    {"velocity_deg_s", v.velocity},
                    {"torque_Nm", v.torque}});
  }
  out["limit_violations"] = list;
  out["executable"] = withinLimits(violations);
  out["constraints"] = {{"jointPosition", enforced.jointPosition},
                        {"jointVelocity", enforced.jointVelocity},
                        {"torque", enforced.torque}};
}

void printLimitViolations(const std::vector<LimitViolation>& violations) {
  if (withinLimits(violations)) {
    std::printf("joint limits: motion within the URDF's position, speed and effort limits\n");
    return;
  }
  for (const auto& v : violations) {
    if (v.position <= 1e-3 && v.velocity <= 1e-3 && v.torque <= 1e-3) continue;
    std::printf("joint limits: %s beyond its limits by %.4g %s (position), %.4g %s (speed), %.4g %s (effort)\n",
                v.joint.c_str(), v.position, v.prismatic ? "m" : "deg", v.velocity, v.prismatic ? "m/s" : "deg/s",
                v.torque, v.prismatic ? "N" : "N*m");
  }
}

const char* openLoopVerdict(bool followsOpenLoop) {
  static_assert(kOpenLoopTolerance == 1e-2, "the words below state the tolerance");
  return followsOpenLoop ? "follows open loop, within 0.01 rad and rad/s"
                         : "departs open loop by more than 0.01 rad or rad/s: following it needs feedback";
}

}  // namespace payload::cli
