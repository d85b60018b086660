# Rigid-body dynamics templated on the scalar (issue 3).
target_sources(payload_core PRIVATE
  ChainConstants.cpp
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
