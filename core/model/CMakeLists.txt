target_sources(payload_core PRIVATE
  PlanarTwoLink.cpp
  PlanarInverseKinematics.cpp
  UrdfLoader.cpp
  MotorData.cpp
  Mesh.cpp
  MeshStl.cpp
  MeshDae.cpp
  MeshObj.cpp
)
# TinyXML (urdfdom's own XML parser): the URDF loader checks the joint tree before urdfdom builds it.
find_library(PAYLOAD_TINYXML tinyxml REQUIRED)
target_link_libraries(payload_core PRIVATE ${PAYLOAD_TINYXML})
