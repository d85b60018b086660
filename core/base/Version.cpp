#include "core/base/Version.hpp"

namespace payload {

const char* versionString() { return PAYLOAD_VERSION; }

}  // namespace payload
