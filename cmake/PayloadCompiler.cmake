# Compiler settings shared by every target: warnings, ccache, sanitizers.

find_program(PAYLOAD_CCACHE ccache)
if(PAYLOAD_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${PAYLOAD_CCACHE})
endif()

set(PAYLOAD_SANITIZE "" CACHE STRING "Sanitizers, e.g. address,undefined or thread")

# Instruction set. Empty (the default): the compiler's default target, a binary that runs on
# any x86-64. A level such as x86-64-v3 (AVX2 and FMA) makes the solver faster
# (docs/performance.md) but the binary then stops with "illegal instruction" on an older CPU;
# the results differ from the default build's in the last bits (fused multiply-adds). The check
# below is the compiler's, not this CPU's: a level the CPU lacks configures and builds, and
# then every test dies with "illegal instruction". A library
# whose interface holds Eigen objects must be built the same way (Debian's libkdl is not: its
# peer test is then left out).
set(PAYLOAD_ARCH "" CACHE STRING "Instruction set for -march, e.g. x86-64-v3 or native (empty: compiler default)")
if(PAYLOAD_ARCH)
  include(CheckCXXCompilerFlag)
  string(MAKE_C_IDENTIFIER "PAYLOAD_ARCH_ACCEPTED_${PAYLOAD_ARCH}" payload_arch_check)
  check_cxx_compiler_flag("-march=${PAYLOAD_ARCH}" ${payload_arch_check})
  if(NOT ${payload_arch_check})
    message(FATAL_ERROR "PAYLOAD_ARCH=${PAYLOAD_ARCH}: the compiler does not accept -march=${PAYLOAD_ARCH}")
  endif()
  add_compile_options(-march=${PAYLOAD_ARCH})
endif()

add_library(payload_warnings INTERFACE)
target_compile_options(payload_warnings INTERFACE -Wall -Wextra -Wpedantic)

if(PAYLOAD_SANITIZE)
  add_compile_options(-fsanitize=${PAYLOAD_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=${PAYLOAD_SANITIZE})
endif()
