target_sources(payload_core PRIVATE
  BvpSolution.cpp
  CollocationSystem.cpp
  CollocationSolver.cpp
  MeshRefinement.cpp
  PointPool.cpp
  StaircaseLu.cpp
  ShootingIntegrator.cpp
  ShootingSolver.cpp
)
