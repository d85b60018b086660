#pragma once

// Writes a whole file so that a reader (or a crash) never sees half of it: the content
// goes to a temporary file beside the target, is flushed, and is renamed over it.

#include <string>

namespace payload {

// Throws std::runtime_error naming the path when the file cannot be written.
void writeFileAtomically(const std::string& path, const std::string& content);

}  // namespace payload
