target_sources(payload_core PRIVATE
  OpenLoopReplay.cpp
)
