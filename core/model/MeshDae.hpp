#pragma once

// A COLLADA (DAE) file checked before Assimp reads it: well-formed XML whose number-list
// elements hold finite numbers only and whose "#id" references (url, source, target) resolve; every
// <instance_*> names its target. Assimp 5.2's Collada importer leaks its half-built node tree when such a
// list does not parse or a reference does not resolve (found by fuzzing, docs/reliability.md).

#include <string>

namespace payload {

// Empty when `text` passes; otherwise why not, e.g. "DAE: <matrix> holds 'vertex', not a number".
std::string daeProblem(const std::string& text);

}  // namespace payload
