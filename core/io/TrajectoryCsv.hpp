#pragma once

// The trajectory CSV of `payload-cli --csv` and the GUI's "Export trajectory CSV": a
// header row with units, then one row per sample of a uniform time grid:
//   t, q_i, qd_i, u_i, Uplus_i, Uminus_i (i = 1..n), lambda_j (j = 1..2n), x, y, z.

#include <string>

namespace payload {

struct OcpResult;

std::string trajectoryCsv(const OcpResult& result, int samples = 201);

}  // namespace payload
