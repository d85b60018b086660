#pragma once

// The trajectory CSV of `payload-cli --csv` and the GUI's "Export trajectory CSV": a
// header row with units, then one row per sample of a uniform time grid:
//   t, q_i, qd_i, u_i, Uplus_i, Uminus_i (i = 1..n), lambda_j (j = 1..2n), x, y, z.

#include <string>

namespace payload {

struct OcpResult;
struct RobotModel;
struct Trajectory;

std::string trajectoryCsv(const OcpResult& result, int samples = 201);
// The same format from samples already taken (e.g. the direct limit's trajectory); `model`
// gives the units (prismatic joints in m, m/s, N), may be null (all revolute).
std::string trajectoryCsv(const Trajectory& samples, const RobotModel* model);

}  // namespace payload
