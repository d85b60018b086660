target_sources(payload_model PRIVATE
  PlanarTwoLink.cpp
  PlanarInverseKinematics.cpp
  UrdfLoader.cpp
  MotorData.cpp
  Mesh.cpp
  MeshStl.cpp
  MeshDae.cpp
  MeshObj.cpp
)
target_link_libraries(payload_model PUBLIC Eigen3::Eigen)
# TinyXML (urdfdom's own XML parser): the URDF loader checks the joint tree before urdfdom builds it.
find_library(PAYLOAD_TINYXML tinyxml REQUIRED)
# urdfdom parses the URDF, Assimp reads COLLADA meshes: neither appears in a header.
target_include_directories(payload_model SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(payload_model PRIVATE ${urdfdom_LIBRARIES} assimp::assimp ${PAYLOAD_TINYXML})
