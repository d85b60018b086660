#pragma once

// A Wavefront OBJ file checked before Assimp reads it: every face ("f") refers to vertices
// ("v") declared before it (1-based, or negative = counted back from the last one). Assimp
// 5.2's OBJ importer throws on an index out of range and leaks what it had built (found by
// fuzzing, docs/reliability.md).

#include <string>

namespace payload {

// Empty when `text` passes; otherwise why not, e.g. "OBJ: line 3: face vertex 6 of 2 declared".
std::string objProblem(const std::string& text);

}  // namespace payload
