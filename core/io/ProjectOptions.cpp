#include "core/io/ProjectOptions.hpp"

namespace payload {

OcpSolveOptions solveOptionsFrom(const SolverSettings& s) {
  OcpSolveOptions o;
  static_cast<OcpSolveSettings&>(o) = s.solve;
  return o;
}

PayloadSearchOptions payloadSearchOptionsFrom(const SolverSettings& s) {
  PayloadSearchOptions options;
  static_cast<PayloadSearchSettings&>(options) = s.search;
  options.solve = solveOptionsFrom(s);
  return options;
}

}  // namespace payload
