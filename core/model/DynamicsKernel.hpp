#pragma once

namespace payload {

// Which rigid-body algorithms evaluate the dynamics (core/dynamics). Auto: the planar kernel
// (2-D rotations, scalar angular quantities) when every joint is revolute about parallel
// axes, the spatial (3-D) one otherwise. Spatial: always the spatial one. Both give the
// same torques and derivatives to round-off. Project key solver.dynamics: "auto" | "spatial".
enum class DynamicsKernel { Auto, Spatial };

}  // namespace payload
