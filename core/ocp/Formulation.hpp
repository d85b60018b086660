#pragma once

// The two choices of how an optimal-control problem is solved, with the one spelling of each
// that the project file (solver.costates, solver.method), the CLI's JSON and flags and the
// GUI use. A new enumerator is added here, with its name; every reader and writer follows.
//
// CostateFormulation: the costate equation λ̇ = −∂H/∂X (Eq. 20)
//   paper: ∂H/∂X at fixed U, as the seed paper writes it;
//   exact: with the active bound's ∂U±/∂X where the control saturates (docs/solvers.md).
// SolverMethod: the two-point boundary-value solver of every attempt
//   collocation: 4th-order Lobatto IIIA collocation on an adaptive mesh;
//   shooting: multiple shooting with CVODES (core/bvp/ShootingSolver.hpp).

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace payload {

enum class CostateFormulation { Paper, Exact };
enum class SolverMethod { Collocation, Shooting };

// Every enumerator with its name, in declaration order.
inline constexpr std::array<std::pair<CostateFormulation, std::string_view>, 2> kCostateFormulationNames{{
    {CostateFormulation::Paper, "paper"},
    {CostateFormulation::Exact, "exact"},
}};
inline constexpr std::array<std::pair<SolverMethod, std::string_view>, 2> kSolverMethodNames{{
    {SolverMethod::Collocation, "collocation"},
    {SolverMethod::Shooting, "shooting"},
}};

// The name; "" only for a value outside the enumeration.
constexpr std::string_view toString(CostateFormulation value) {
  for (const auto& [v, name] : kCostateFormulationNames)
    if (v == value) return name;
  return {};
}
constexpr std::string_view toString(SolverMethod value) {
  for (const auto& [v, name] : kSolverMethodNames)
    if (v == value) return name;
  return {};
}

// The enumerator of that exact (case-sensitive) name; nullopt for any other text.
constexpr std::optional<CostateFormulation> parseCostateFormulation(std::string_view name) {
  for (const auto& [v, n] : kCostateFormulationNames)
    if (n == name) return v;
  return std::nullopt;
}
constexpr std::optional<SolverMethod> parseSolverMethod(std::string_view name) {
  for (const auto& [v, n] : kSolverMethodNames)
    if (n == name) return v;
  return std::nullopt;
}

// The names for a message: "paper or exact"; with quote "\"": "\"paper\" or \"exact\""; three
// or more: "a, b or c".
template <typename E, std::size_t N>
std::string joinNames(const std::array<std::pair<E, std::string_view>, N>& names, std::string_view quote = {}) {
  std::string out;
  for (std::size_t i = 0; i < N; ++i) {
    out += i == 0 ? "" : i + 1 == N ? " or " : ", ";
    out.append(quote).append(names[i].second).append(quote);
  }
  return out;
}

}  // namespace payload
