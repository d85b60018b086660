# The areas of core/ as libraries whose link lines are the layering (docs/architecture.md).
#
# payload_layer(NAME USES lower areas...) makes payload_NAME from core/NAME/CMakeLists.txt's
# sources. An area sees only its own headers and those of the areas it uses (and theirs):
# each library's include path is a folder of symbolic links, layers/NAME/core/NAME, so an
# #include of any other area's header is "No such file or directory" when it is compiled.
# With PAYLOAD_BUILD_TESTS each library is also linked whole into a tiny executable with
# nothing above it (payload_layer_link_NAME), so a call into an area it may not use is an
# "undefined reference" at build time, even one made through a hand-written declaration.
#
# The global property PAYLOAD_LAYERS lists NAME:USES,... bottom up, for the include-graph
# test layering.includes (tests/core/CMakeLists.txt).

set_property(GLOBAL PROPERTY PAYLOAD_LAYERS "")

function(payload_layer name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "USES")
  set(view ${CMAKE_BINARY_DIR}/layers/${name})
  file(MAKE_DIRECTORY ${view}/core)
  set(link ${view}/core/${name})
  if(IS_SYMLINK ${link})
    file(READ_SYMLINK ${link} points_to)
    if(NOT points_to STREQUAL "${PROJECT_SOURCE_DIR}/core/${name}")
      file(REMOVE ${link})  # a link from another source tree: unlinked, never followed
    endif()
  endif()
  if(NOT IS_SYMLINK ${link})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/core/${name} ${link} SYMBOLIC)
  endif()

  add_library(payload_${name} STATIC)
  target_include_directories(payload_${name} PUBLIC $<BUILD_INTERFACE:${view}>)
  foreach(lower IN LISTS arg_USES)
    target_link_libraries(payload_${name} PUBLIC payload_${lower})
  endforeach()
  target_link_libraries(payload_${name} PRIVATE payload_warnings)
  set_target_properties(payload_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  add_subdirectory(${name})

  list(JOIN arg_USES "," uses)
  set_property(GLOBAL APPEND PROPERTY PAYLOAD_LAYERS "${name}:${uses}")

  if(PAYLOAD_BUILD_TESTS)
    add_executable(payload_layer_link_${name} ${PROJECT_SOURCE_DIR}/cmake/LayerLinkCheck.cpp)
    target_link_libraries(payload_layer_link_${name} PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,payload_${name}>")
    set_target_properties(payload_layer_link_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/layers)
  endif()
endfunction()
