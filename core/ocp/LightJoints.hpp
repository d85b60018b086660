#pragma once

// Light joints: the indirect method's weak spot. A joint whose effective inertia D_ii (the
// mass matrix's diagonal, reflected rotor inertia included, Eq. 5) is tiny has Z = D⁻¹ in the
// tens of thousands, and the costate equations (Eq. 20), which carry Z and its derivatives
// with respect to q, become too stiff for collocation. On the shipped arms with exact
// costates, the mp = 0 solve failed from every start wherever a joint without rotor inertia
// was below kLightInertia (kg·m²), and converged from the direct-seeded start wherever none
// was (docs/solvers.md, "Light joints"). Real
// drives add the motor's rotor inertia through the gear, G²·Jm, which public robot
// descriptions leave out.

#include <string>

namespace payload {

struct OptimalControlProblem;

constexpr double kLightInertia = 1e-3;  // kg·m² (kg for prismatic joints)

// "" when every joint's D_ii at q0 and qf is at least kLightInertia or has a rotor inertia;
// else one sentence naming the lightest such joint, its D_ii, and the project key that adds
// the drive's reflected inertia.
std::string lightJointNote(const OptimalControlProblem& problem);

}  // namespace payload
