# Fuzzing (docs/reliability.md). FuzzEntries: one input through each loader with its contract checked;
# used by the libFuzzer targets (PAYLOAD_FUZZ=ON, clang) and by the corpus test (any build).
if(PAYLOAD_FUZZ)
  # Only the loaders under test, instrumented (the solver part of payload_core is not needed,
  # and is slow to build with coverage + ASan + UBSan): the same sources payload_core compiles.
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
  find_package(urdfdom REQUIRED)
  find_package(assimp REQUIRED)
  find_package(nlohmann_json 3.10 REQUIRED)
  add_library(payload_fuzz_core STATIC
    ${PROJECT_SOURCE_DIR}/core/base/InputLimits.cpp
    ${PROJECT_SOURCE_DIR}/core/io/Project.cpp
    ${PROJECT_SOURCE_DIR}/core/model/Mesh.cpp
    ${PROJECT_SOURCE_DIR}/core/model/MeshStl.cpp
    ${PROJECT_SOURCE_DIR}/core/model/MeshDae.cpp
    ${PROJECT_SOURCE_DIR}/core/model/MeshObj.cpp
    ${PROJECT_SOURCE_DIR}/core/model/UrdfLoader.cpp)
  target_include_directories(payload_fuzz_core PUBLIC ${PROJECT_SOURCE_DIR})
  target_include_directories(payload_fuzz_core SYSTEM PUBLIC ${urdfdom_INCLUDE_DIRS})
  target_link_libraries(payload_fuzz_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
    PRIVATE payload_warnings ${urdfdom_LIBRARIES} assimp::assimp ${PAYLOAD_TINYXML})
  set(loaders payload_fuzz_core)
else()
  set(loaders payload_core)
endif()

add_library(payload_fuzz_entries STATIC FuzzEntries.cpp)
target_link_libraries(payload_fuzz_entries PUBLIC ${loaders} PRIVATE payload_warnings)
target_include_directories(payload_fuzz_entries PUBLIC ${PROJECT_SOURCE_DIR})

if(PAYLOAD_FUZZ)
  # scripts/fuzz.sh runs them: fuzz_<t> <work dir> tests/fuzz/corpus/<t> -runs=N
  foreach(target urdf project mesh)
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_link_libraries(fuzz_${target} PRIVATE payload_fuzz_entries payload_warnings)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
elseif(PAYLOAD_BUILD_TESTS)
  # Every checked-in corpus file and regression input through the same entries (gcc, CI).
  find_package(GTest REQUIRED)
  payload_add_gtest(fuzz_corpus_tests fuzz-corpus test_fuzz_corpus.cpp)
  target_link_libraries(fuzz_corpus_tests PRIVATE payload_fuzz_entries)
endif()
