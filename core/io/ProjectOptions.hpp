#pragma once

// A project's solver settings (solver.* keys, docs/project-format.md) as the options of one
// solve and of a maximum-payload search.

#include "core/io/Project.hpp"
#include "core/ocp/MaxPayloadSearch.hpp"
#include "core/ocp/OcpSolver.hpp"

namespace payload {

// Method, segments, tolerances, mesh and Newton caps, the per-solve time cap, continuation
// and threads; cancel, progress and seed are the caller's.
OcpSolveOptions solveOptionsFrom(const SolverSettings& settings);

// The search a project's solver settings describe (mp_min, step, e, ε, time caps, solve options).
PayloadSearchOptions payloadSearchOptionsFrom(const SolverSettings& settings);

}  // namespace payload
