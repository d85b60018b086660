#include "core/io/ProjectOptions.hpp"

namespace payload {

OcpSolveOptions solveOptionsFrom(const SolverSettings& s) {
  OcpSolveOptions o;
  o.method = s.method;
  o.shootingSegments = s.shootingSegments;
  o.tol = s.tol;
  o.absTol = s.absTol;
  o.nodeCap = s.nodeCap;
  o.initialNodes = s.initialNodes;
  o.maxNewtonIterations = s.maxNewtonIterations;
  o.timeCap = s.timeCap;
  o.continuation = s.continuation;
  o.threads = s.threads;
  return o;
}

PayloadSearchOptions payloadSearchOptionsFrom(const SolverSettings& s) {
  PayloadSearchOptions options;
  options.mpMin = s.mpMin;
  options.step = s.step;
  options.accuracy = s.payloadAccuracy;
  options.epsilon = s.epsilon;
  options.timeCap = s.searchTimeCap;
  options.failFast = s.searchFailFast;
  options.solve = solveOptionsFrom(s);
  return options;
}

}  // namespace payload
