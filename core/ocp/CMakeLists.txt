target_sources(payload_ocp PRIVATE
  HamiltonianSystem.cpp
  JointLimits.cpp
  LightJoints.cpp
  MaxPayloadSearch.cpp
  OcpResult.cpp
  OcpSolver.cpp
  ParallelFor.cpp
  PayloadMap.cpp
  SpatialInverseKinematics.cpp
)
