target_sources(payload_core PRIVATE
  AtomicFile.cpp
  Project.cpp
  TrajectoryCsv.cpp
)
