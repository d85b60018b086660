target_sources(payload_core PRIVATE
  BvpSolution.cpp
  CollocationSystem.cpp
  CollocationSolver.cpp
  MeshRefinement.cpp
  StaircaseLu.cpp
  ShootingIntegrator.cpp
  ShootingSolver.cpp
)
