#pragma once

// The exact-costate maximum-payload search with the direct-seeded start, and the direct
// method's limit for the same problem (an independent computation: the largest payload of
// any motion the dynamics and the motor bounds allow, Hermite–Simpson + IPOPT), as the
// certified-search tests compare them.

#include "core/direct/DirectLimit.hpp"
#include "core/direct/DirectSeed.hpp"
#include "core/io/ProjectOptions.hpp"
#include "core/io/ProjectProblem.hpp"
#include "core/ocp/MaxPayloadSearch.hpp"
#include "core/sim/OpenLoopReplay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace payload::testing {

// The project's own search options (its accuracy e among them), exact costates, the
// direct-seeded start and the direct limit's guess; `problem` receives the problem searched.
inline PayloadSearchResult exactSearch(const std::string& project, const std::vector<std::string>& overrides,
                                       OptimalControlProblem* problem = nullptr,
                                       PayloadSearchOptions* options = nullptr) {
  std::vector<std::string> all = overrides;
  all.push_back("solver.costates=\"exact\"");
  const LoadedProblem l = loadProblemFile(std::string(PAYLOAD_SOURCE_DIR) + "/" + project, all);
  PayloadSearchOptions o = payloadSearchOptionsFrom(l.project.solver);
  direct::useDirectSeed(o);  // with the direct limit's guess, as payload-cli maxpayload
  if (problem) *problem = l.problem;
  if (options) *options = o;
  return findMaxPayload(l.problem, o);
}

// The direct limit on `intervals` intervals, refined once on its error estimate (or on that
// one mesh when `oneMesh`), the better of two starts: the inverse-dynamics path and the
// indirect solution (the payload problem has a local maximum per homotopy class of motions;
// each start finds one). kg; NaN when neither start found a motion.
inline double directLimit(const OptimalControlProblem& p, const OcpResult* indirect,
                          direct::LimitResult* out = nullptr, bool oneMesh = false, int intervals = 0) {
  direct::LimitOptions o;
  o.intervals = intervals > 0 ? intervals : (oneMesh ? 60 : 40);
  o.maxRefinements = oneMesh ? 0 : 1;
  o.timeCap = 60.0;
  direct::LimitResult best = direct::findPayloadLimit(p, o);
  if (indirect) {
    const direct::WarmStart w = direct::warmStartFrom(*indirect);
    direct::LimitResult warm = direct::findPayloadLimit(p, o, &w);
    if (warm.intervals > 0 && !(warm.mpLimit <= best.mpLimit)) best = warm;
  }
  if (out) *out = best;
  return best.intervals > 0 ? best.mpLimit : NAN;
}

// max(e, 1 %) of the limit, kg.
inline double tolerance(double limit, double accuracy) { return std::max(accuracy, 0.01 * limit); }

// Whether the search met the direct limit: within max(e, 1 %) of it, or above it with a motion
// of its own that the forward dynamics confirm (its torques, replayed open loop, follow it and
// end at Xf to ε: then the direct limit is a local maximum below a motion that exists; the
// payload problem has one per homotopy class of motions). "" when met, else why not.
inline std::string limitMismatch(const PayloadSearchResult& r, double mpLimit, const PayloadSearchOptions& o) {
  const double tol = tolerance(mpLimit, o.accuracy);
  char text[300];
  if (std::abs(r.mpMax - mpLimit) <= tol) return "";
  if (r.mpMax < mpLimit) {
    std::snprintf(text, sizeof text, "mp_max %.4f kg is %.4f kg below the direct limit %.4f kg (tolerance %.4f)",
                  r.mpMax, mpLimit - r.mpMax, mpLimit, tol);
    return text;
  }
  const sim::ReplayResult replay = r.final() ? sim::replayOpenLoop(*r.final()) : sim::ReplayResult{};
  if (replay.followsOpenLoop() && replay.terminalError <= o.epsilon) return "";
  std::snprintf(text, sizeof text,
                "mp_max %.4f kg is above the direct limit %.4f kg and its motion does not replay (deviation %.3g, "
                "Eq. 26 %.3g)",
                r.mpMax, mpLimit, replay.maxDeviation(), replay.terminalError);
  return text;
}

}  // namespace payload::testing
