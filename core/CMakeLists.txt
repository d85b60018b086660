# core/: everything numerical, no Qt. One static library per area; each links only the areas
# below it (docs/architecture.md "Layers"), and payload_core links them all.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS REQUIRED)
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

include(PayloadLayers)
# Bottom up; USES names the areas directly below (their own uses come with them).
payload_layer(base)
payload_layer(model USES base)
payload_layer(dynamics USES model)
payload_layer(bvp USES base)
payload_layer(ocp USES dynamics bvp)
payload_layer(direct USES ocp)
payload_layer(sim USES ocp)
payload_layer(io USES direct sim)

# What tests, widgets and the apps link: every area, and the source tree's include root
# (for app/, widgets/, tests/ headers).
add_library(payload_core INTERFACE)
target_include_directories(payload_core INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(payload_core INTERFACE payload_io)
