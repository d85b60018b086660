target_sources(payload_core PRIVATE
  PlanarTwoLink.cpp
  UrdfLoader.cpp
  MotorData.cpp
  Mesh.cpp
)
