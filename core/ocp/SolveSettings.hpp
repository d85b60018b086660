#pragma once

// The solver knobs a user sets (the project file's solver.* keys, docs/project-format.md;
// the CLI's flags; the GUI's solver panel), written once with their defaults. A project holds
// them directly; OcpSolveOptions and PayloadSearchOptions extend them with what only a
// caller can supply (cancel flag, progress, seed, callbacks).

#include "core/ocp/Formulation.hpp"

namespace payload {

// One solve of the TPBVP (solver.method … solver.threads).
struct OcpSolveSettings {
  SolverMethod method = SolverMethod::Collocation;  // the BVP solver of every attempt
  int shootingSegments = 20;                        // M, for SolverMethod::Shooting
  double tol = 1e-3;                                // BVP residual tolerance, relative
  double absTol = 1e-6;                             // BVP residual threshold, absolute
  int nodeCap = 2000;                               // collocation nodes
  int initialNodes = 41;                            // cold-start mesh
  int maxNewtonIterations = 150;                    // per BVP solve
  double timeCap = 60.0;                            // s, per call of solveOcp (all attempts)
  bool continuation = true;                         // loosened-limits path when a cold start fails
  int threads = 1;  // collocation: threads evaluating f (same numbers for every count)
};

// The maximum-payload search around the solves (solver.mp_min, step, payloadAccuracy,
// epsilon, searchTimeCap, searchFailFast).
struct PayloadSearchSettings {
  double mpMin = 0.0;      // kg, where the search starts
  double step = 0.5;       // kg, the first payload step
  double accuracy = 0.01;  // e, kg: the search stops when its step is below this
  double epsilon = 1e-3;   // ε, terminal-error accuracy of Eq. 26
  double timeCap = 600.0;  // s, the whole search
  // A warm attempt gets one mesh; when the search then ends "unresolved", it is walked
  // again from mp_max with two meshes per attempt.
  bool failFast = true;
};

}  // namespace payload
