#pragma once

// Caps on what Payload Studio reads (docs/reliability.md "Limits"). An input over a
// cap is refused with a message naming the file and the cap, before it is parsed wherever
// the size is known up front (file size, binary STL triangle count).

#include <cstddef>
#include <cstdint>
#include <string>

namespace payload {

constexpr std::uintmax_t kMaxUrdfBytes = 50u * 1024u * 1024u;     // bytes (50 MB), one URDF file
constexpr std::uintmax_t kMaxProjectBytes = 50u * 1024u * 1024u;  // bytes (50 MB), one project file
constexpr std::uintmax_t kMaxMeshBytes = 200u * 1024u * 1024u;    // bytes (200 MB), one mesh file
// Moving joints between root and tip link: the dynamics (core/dynamics/DerivativeEngine) are
// compiled for up to this many, so a longer chain is refused when it is read.
constexpr int kMaxChainJoints = 12;
constexpr std::size_t kMaxUrdfLinks = 1'000;         // links in one URDF (the tree is walked recursively)
constexpr std::size_t kMaxMeshVertices = 2'000'000;  // vertices in one mesh file
constexpr int kMaxSolverThreads = 16;                 // solver.threads

// "50 MB" for a byte count that is a whole number of MiB, else "N bytes".
std::string byteCapText(std::uintmax_t bytes);

// Empty when `path` is a regular file of at most `cap` bytes; otherwise the message
// "PATH: KIND is N bytes, over the CAP cap" (or why its size cannot be read).
std::string fileSizeProblem(const std::string& path, std::uintmax_t cap, const std::string& kind);

}  // namespace payload
