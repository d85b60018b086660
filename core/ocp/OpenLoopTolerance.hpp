#pragma once

// When a motion "follows open loop": its torques, applied to the forward dynamics alone from
// X(0), keep q within this many rad and q̇ within this many rad/s of the motion over [0, tf]
// (core/sim/OpenLoopReplay for the indirect solutions, core/direct/LimitReplay for the direct
// limit). Beyond it the arm needs feedback to be taken along the motion.

namespace payload {

constexpr double kOpenLoopTolerance = 1e-2;  // rad, rad/s

}  // namespace payload
