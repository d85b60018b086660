# Small things every area may use: input caps, UTF-8 checks, the product version.
target_sources(payload_base PRIVATE
  InputLimits.cpp
  Version.cpp
)
target_compile_definitions(payload_base PRIVATE PAYLOAD_VERSION="${PROJECT_VERSION}")
