target_sources(payload_core PRIVATE
  Project.cpp
)
