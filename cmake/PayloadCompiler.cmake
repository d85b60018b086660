# Compiler settings shared by every target: warnings, ccache, sanitizers.

find_program(PAYLOAD_CCACHE ccache)
if(PAYLOAD_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${PAYLOAD_CCACHE})
endif()

set(PAYLOAD_SANITIZE "" CACHE STRING "Sanitizers, e.g. address,undefined or thread")

add_library(payload_warnings INTERFACE)
target_compile_options(payload_warnings INTERFACE -Wall -Wextra -Wpedantic)

if(PAYLOAD_SANITIZE)
  add_compile_options(-fsanitize=${PAYLOAD_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=${PAYLOAD_SANITIZE})
endif()
