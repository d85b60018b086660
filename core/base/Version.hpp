#pragma once

namespace payload {

// The product version, from CMake's project(VERSION ...).
const char* versionString();

}  // namespace payload
