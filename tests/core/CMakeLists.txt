# Each folder holds the tests of the core area of its name; cancel_and_caps/ is the one folder
# of no single area: cancellation and caps across bvp, ocp and direct (label threads).
add_subdirectory(base)
add_subdirectory(model)
add_subdirectory(dynamics)
add_subdirectory(bvp)
add_subdirectory(io)
add_subdirectory(ocp)
add_subdirectory(sim)
add_subdirectory(direct)
add_subdirectory(cancel_and_caps)

# The include graph of core/ against the layers of docs/architecture.md (label layering): a
# forbidden #include fails naming the file, the line and the edge. The second test runs the
# same check on a small tree with one back-edge, which it must report.
get_property(payload_layers GLOBAL PROPERTY PAYLOAD_LAYERS)
list(JOIN payload_layers " " payload_layers)
add_test(NAME layering.includes
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} "-DLAYERS=${payload_layers}"
          -P ${PROJECT_SOURCE_DIR}/cmake/CheckLayering.cmake)
set_tests_properties(layering.includes PROPERTIES LABELS layering)
add_test(NAME layering.detects_back_edge
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/data/layering
          "-DLAYERS=base: model:base io:model" -P ${PROJECT_SOURCE_DIR}/cmake/CheckLayering.cmake)
set_tests_properties(layering.detects_back_edge PROPERTIES LABELS layering
  PASS_REGULAR_EXPRESSION "core/model/Loader.cpp:4: core/model may not include core/io \\(core/io/Project.hpp\\)")
