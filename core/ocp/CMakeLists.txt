target_sources(payload_core PRIVATE
  HamiltonianSystem.cpp
  JointLimits.cpp
  LightJoints.cpp
  MaxPayloadSearch.cpp
  OcpResult.cpp
  OcpSolver.cpp
  OptimalControlProblem.cpp
  ParallelFor.cpp
  PayloadMap.cpp
  SpatialInverseKinematics.cpp
)
