# Rigid-body dynamics templated on the scalar.
target_sources(payload_dynamics PRIVATE
  ChainConstants.cpp
  DynamicsModel.cpp
  PlanarChain.cpp
  Kinematics.cpp
  Rnea.cpp
  Crba.cpp
  DerivativeEngine.cpp
  RneaAdjoint.cpp
  DynamicsWorkspace.cpp
  ForwardDynamics.cpp
  Energy.cpp
)
