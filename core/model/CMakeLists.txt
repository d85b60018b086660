target_sources(payload_core PRIVATE
  PlanarTwoLink.cpp
  PlanarInverseKinematics.cpp
  UrdfLoader.cpp
  MotorData.cpp
  Mesh.cpp
)
