target_sources(payload_bvp PRIVATE
  BvpSolution.cpp
  CollocationSystem.cpp
  CollocationSolver.cpp
  MeshRefinement.cpp
  PointPool.cpp
  StaircaseLu.cpp
  ShootingIntegrator.cpp
  ShootingSolver.cpp
)
target_link_libraries(payload_bvp PUBLIC Eigen3::Eigen)
# CVODES integrates the shooting segments (ShootingIntegrator.cpp), with its serial vector
# and dense matrix and linear solver.
target_link_libraries(payload_bvp PRIVATE
  SUNDIALS::cvodes_shared SUNDIALS::nvecserial_shared
  SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared)
