#pragma once

// How payload-cli reports a motion against the URDF's joint limits (docs/cli.md,
// "limit_violations"), and how its open-loop replay reads: the same on solve, maxpayload and limit.

#include "core/ocp/JointLimits.hpp"

#include <nlohmann/json_fwd.hpp>

#include <vector>

namespace payload {
struct JointConstraints;
}

namespace payload::cli {

// Adds `limit_violations` (per joint), `executable` and `constraints` to `out`.
void addLimitViolations(nlohmann::json& out, const std::vector<LimitViolation>& violations,
                        const JointConstraints& enforced);

// One line per joint beyond a limit (stdout), or "motion within the URDF's joint limits".
void printLimitViolations(const std::vector<LimitViolation>& violations);

// The words after an open-loop replay's figures: whether the motion follows open loop
// (within kOpenLoopTolerance, core/ocp/OpenLoopTolerance.hpp) or needs feedback.
const char* openLoopVerdict(bool followsOpenLoop);

}  // namespace payload::cli
