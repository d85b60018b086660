target_sources(payload_core PRIVATE
  AtomicFile.cpp
  InputLimits.cpp
  Project.cpp
  TrajectoryCsv.cpp
)
