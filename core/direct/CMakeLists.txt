# Direct transcription (Hermite–Simpson) of the maximum-payload problem, solved by IPOPT.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET GLOBAL ipopt)
target_sources(payload_direct PRIVATE
  DirectLimit.cpp
  DirectSeed.cpp
  HermiteSimpsonNlp.cpp
  HsInterpolant.cpp
  IpoptSolve.cpp
  LimitReplay.cpp
  LimitTrajectory.cpp
  MeshRefinement.cpp
  PathLimitCache.cpp
  ParameterSweep.cpp
  SearchEnd.cpp
)
target_link_libraries(payload_direct PRIVATE PkgConfig::IPOPT)
