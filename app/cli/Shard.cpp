#include "app/cli/Shard.hpp"

#include "app/cli/CliProject.hpp"
#include "core/base/InputLimits.hpp"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace payload::cli {

Shard parseShard(const std::string& text) {
  const std::string problem =
      "--shard needs K/N with whole numbers 0 <= K < N <= " + std::to_string(kMaxShards) +
      " (e.g. 0/4), got '" + text + "'";
  const size_t slash = text.find('/');
  if (slash == std::string::npos) throw UsageError(problem);
  auto whole = [&](const std::string& part) {
    if (part.empty() || part.size() > 9 || part.find_first_not_of("0123456789") != std::string::npos)
      throw UsageError(problem);
    return std::stoi(part);
  };
  Shard s;
  s.index = whole(text.substr(0, slash));
  s.count = whole(text.substr(slash + 1));
  if (s.count < 1 || s.count > kMaxShards || s.index >= s.count) throw UsageError(problem);
  s.active = true;
  return s;
}

std::string shardTrailer(const Shard& shard, const nlohmann::json& study) {
  return "# shard " + shard.text() + "\n# study " + study.dump() + "\n";
}

namespace {

// 64-bit FNV-1a (offset basis 14695981039346656037, prime 1099511628211).
void fnv1a(std::uint64_t& h, const std::string& bytes) {
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ULL;
  }
}

}  // namespace

std::string projectDigest(const LoadedProject& loaded) {
  std::uint64_t h = 14695981039346656037ULL;
  fnv1a(h, projectToJson(loaded.project));
  fnv1a(h, std::string(1, '\0'));
  const std::string& urdf = loaded.project.urdfPath;
  if (fileSizeProblem(urdf, kMaxUrdfBytes, "the URDF").empty()) {
    std::ifstream in(urdf, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    fnv1a(h, s.str());
  }
  char text[32];
  std::snprintf(text, sizeof text, "fnv1a64:%016llx", static_cast<unsigned long long>(h));
  return text;
}

}  // namespace payload::cli
