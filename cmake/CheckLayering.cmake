# The include graph of core/ against the allowed edges (ctest layering.includes):
#   cmake -DSOURCE_DIR=<tree> -DLAYERS="base: model:base ..." -P cmake/CheckLayering.cmake
#
# The table of allowed edges is the one in docs/architecture.md ("Layers": one row per area,
# `| area | payload_area | uses |`); LAYERS is what core/CMakeLists.txt links (the global
# property PAYLOAD_LAYERS, space-separated). The two must agree. Then every #include "core/X/..." in a file of
# core/Y/ must have X = Y or X among the areas Y uses, directly or through them. Each forbidden
# include is reported as FILE:LINE: core/Y may not include core/X (HEADER); the script fails
# if there is any, or if a file lies in core/ outside every area.

cmake_minimum_required(VERSION 3.25)

if(NOT SOURCE_DIR OR NOT DEFINED LAYERS)
  message(FATAL_ERROR "usage: cmake -DSOURCE_DIR=... -DLAYERS=... -P CheckLayering.cmake")
endif()

# The table in the documentation.
set(doc ${SOURCE_DIR}/docs/architecture.md)
file(STRINGS ${doc} rows REGEX "^\\| `[a-z]+` \\| `payload_[a-z]+` \\|")
set(documented "")
foreach(row IN LISTS rows)
  string(REGEX MATCH "^\\| `([a-z]+)` \\| `payload_[a-z]+` \\|([^|]*)\\|" _ "${row}")
  set(area ${CMAKE_MATCH_1})
  string(REGEX MATCHALL "[a-z]+" uses "${CMAKE_MATCH_2}")
  list(JOIN uses "," uses)
  list(APPEND documented "${area}:${uses}")
endforeach()
string(REPLACE " " ";" LAYERS "${LAYERS}")
set(built "")
foreach(entry IN LISTS LAYERS)
  if(entry)
    list(APPEND built "${entry}")
  endif()
endforeach()
if(NOT documented STREQUAL built)
  message(FATAL_ERROR "docs/architecture.md's table of layers (${documented}) is not what "
                      "core/CMakeLists.txt builds (${built}): change both together")
endif()

# Areas each area may include: itself and the closure of its uses (areas are listed bottom up).
set(areas "")
foreach(entry IN LISTS built)
  string(REPLACE ":" ";" parts "${entry}")
  list(GET parts 0 area)
  set(uses "")
  list(LENGTH parts count)
  if(count GREATER 1)
    list(GET parts 1 uses)
    string(REPLACE "," ";" uses "${uses}")
  endif()
  set(allowed_${area} ${area})
  foreach(lower IN LISTS uses)
    if(NOT DEFINED allowed_${lower})
      message(FATAL_ERROR "layer ${area} uses ${lower}, which is not listed below it")
    endif()
    list(APPEND allowed_${area} ${allowed_${lower}})
  endforeach()
  list(REMOVE_DUPLICATES allowed_${area})
  list(APPEND areas ${area})
endforeach()

set(problems 0)
file(GLOB_RECURSE sources RELATIVE ${SOURCE_DIR} ${SOURCE_DIR}/core/*.hpp ${SOURCE_DIR}/core/*.hxx
     ${SOURCE_DIR}/core/*.cpp ${SOURCE_DIR}/core/*.h ${SOURCE_DIR}/core/*.cc)
list(LENGTH sources file_count)
set(edge_count 0)
foreach(file IN LISTS sources)
  string(REGEX MATCH "^core/([^/]+)/" _ "${file}")
  set(area "${CMAKE_MATCH_1}")
  if(NOT area OR NOT area IN_LIST areas)
    message(NOTICE "${file}: outside every area of core/ (${areas}): put it in one")
    math(EXPR problems "${problems} + 1")
    continue()
  endif()
  file(STRINGS ${SOURCE_DIR}/${file} lines REGEX "^[ \t]*#[ \t]*include[ \t]*[\"<]core/")
  foreach(line IN LISTS lines)
    string(REGEX MATCH "core/([^/\">]+)/([^\">]*)" header "${line}")
    set(target ${CMAKE_MATCH_1})
    math(EXPR edge_count "${edge_count} + 1")
    if(NOT target IN_LIST allowed_${area})
      # The line number: newlines before the include's first occurrence, plus one.
      file(READ ${SOURCE_DIR}/${file} content)
      string(FIND "${content}" "${line}" at)
      string(SUBSTRING "${content}" 0 ${at} before)
      string(REGEX MATCHALL "\n" breaks "${before}")
      list(LENGTH breaks number)
      math(EXPR number "${number} + 1")
      list(JOIN allowed_${area} ", " may)
      message(NOTICE "${file}:${number}: core/${area} may not include core/${target} (${header}); "
                         "core/${area} may include ${may} (docs/architecture.md)")
      math(EXPR problems "${problems} + 1")
    endif()
  endforeach()
endforeach()

if(problems GREATER 0)
  message(FATAL_ERROR "layering: ${problems} forbidden include(s) in core/")
endif()
message(STATUS "layering: ${edge_count} includes in ${file_count} files of core/ follow the layers")
