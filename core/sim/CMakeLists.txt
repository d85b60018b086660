target_sources(payload_sim PRIVATE
  OpenLoopReplay.cpp
)
