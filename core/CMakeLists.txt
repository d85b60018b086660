# payload_core: everything numerical. No Qt here.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS REQUIRED)
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

add_library(payload_core Version.cpp)
# Each area lists its own sources (target_sources) in its own CMakeLists.txt.
add_subdirectory(model)
add_subdirectory(dynamics)
add_subdirectory(bvp)
add_subdirectory(io)
add_subdirectory(ocp)
add_subdirectory(sim)
add_subdirectory(direct)

target_include_directories(payload_core PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(payload_core SYSTEM PUBLIC ${urdfdom_INCLUDE_DIRS})
target_compile_definitions(payload_core PRIVATE PAYLOAD_VERSION="${PROJECT_VERSION}")
target_link_libraries(payload_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
    SUNDIALS::cvodes_shared SUNDIALS::kinsol_shared SUNDIALS::nvecserial_shared
    SUNDIALS::sunmatrixsparse_shared SUNDIALS::sunlinsolklu_shared SUNDIALS::sunmatrixdense_shared
    SUNDIALS::sunlinsoldense_shared
  PRIVATE payload_warnings ${urdfdom_LIBRARIES} assimp::assimp)
set_target_properties(payload_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
