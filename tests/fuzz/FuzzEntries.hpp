#pragma once

// One fuzz input through the loaders the app uses, with the invariants their contracts
// promise. Shared by the libFuzzer targets (clang, PAYLOAD_FUZZ) and the corpus test (gcc):
// bad input must end in the loader's own error type; anything else is a Finding (thrown) or a
// crash/sanitizer report.

#include <stdexcept>
#include <string_view>

namespace payload::fuzz {

// Each entry returns true when the input was accepted, false when it was refused with the
// loader's error; a broken promise is thrown as a Finding.

// A broken promise: an accepted input gave a result the contract excludes.
class Finding : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

// The XML text through loadUrdfChainString (the path of loadUrdfFile and of the GUI's
// loadUrdfString). Accepted models: finite numbers, at most kMaxChainJoints joints.
bool urdfOne(std::string_view input);

// "JSON document" then, after a line "%%", one --set override per line, through
// loadProjectString and validateForJoints. Accepted projects write out (projectToJson) and
// load back to the same text.
bool projectOne(std::string_view input);

// "EXTENSION\nBYTES" (extension stl, obj or dae) through readMeshBuffer. Either an error
// message or triangles indexing existing, finite vertices.
bool meshOne(std::string_view input);

}  // namespace payload::fuzz
