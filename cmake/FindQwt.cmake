# FindQwt: Qwt >= 6.2 built for Qt 6.
#
# Looks, in order, in QWT_ROOT (cache or environment), in the project's local build
# .deps/qwt-6.3.0 (scripts/qwt.sh), then in the system (libqwt-qt6-dev).
# Defines the imported target Qwt::Qwt and Qwt_FOUND, Qwt_VERSION, Qwt_INCLUDE_DIR, Qwt_LIBRARY.

set(_qwt_hints)
if(QWT_ROOT)
  list(APPEND _qwt_hints ${QWT_ROOT})
endif()
if(DEFINED ENV{QWT_ROOT})
  list(APPEND _qwt_hints $ENV{QWT_ROOT})
endif()
list(APPEND _qwt_hints ${PROJECT_SOURCE_DIR}/.deps/qwt-6.3.0)

find_path(Qwt_INCLUDE_DIR qwt_plot.h
  HINTS ${_qwt_hints}
  PATH_SUFFIXES include qwt-qt6 qwt6-qt6 qwt
  PATHS /usr/include /usr/local/include)
find_library(Qwt_LIBRARY NAMES qwt-qt6 qwt6-qt6 qwt
  HINTS ${_qwt_hints}
  PATH_SUFFIXES lib lib64
  PATHS /usr/lib /usr/local/lib)

if(Qwt_INCLUDE_DIR AND EXISTS "${Qwt_INCLUDE_DIR}/qwt_global.h")
  file(STRINGS "${Qwt_INCLUDE_DIR}/qwt_global.h" _qwt_version_line REGEX "define[ \t]+QWT_VERSION_STR")
  string(REGEX REPLACE ".*\"([0-9.]+)\".*" "\\1" Qwt_VERSION "${_qwt_version_line}")
endif()

# A Qwt built for Qt 5 links Qt5 libraries; refuse it rather than crash at run time.
if(Qwt_LIBRARY AND NOT Qwt_LIBRARY MATCHES "qt6")
  execute_process(COMMAND objdump -p ${Qwt_LIBRARY} OUTPUT_VARIABLE _qwt_needed ERROR_QUIET)
  if(_qwt_needed MATCHES "libQt5")
    message(WARNING "FindQwt: ${Qwt_LIBRARY} is built for Qt 5; Payload Studio needs Qwt for Qt 6 (run scripts/qwt.sh)")
    set(Qwt_LIBRARY Qwt_LIBRARY-NOTFOUND CACHE FILEPATH "" FORCE)
  endif()
endif()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(Qwt
  REQUIRED_VARS Qwt_LIBRARY Qwt_INCLUDE_DIR
  VERSION_VAR Qwt_VERSION)

if(Qwt_FOUND AND NOT TARGET Qwt::Qwt)
  add_library(Qwt::Qwt UNKNOWN IMPORTED)
  set_target_properties(Qwt::Qwt PROPERTIES
    IMPORTED_LOCATION "${Qwt_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${Qwt_INCLUDE_DIR}"
    INTERFACE_COMPILE_DEFINITIONS "QWT_DLL")
endif()
mark_as_advanced(Qwt_INCLUDE_DIR Qwt_LIBRARY)
