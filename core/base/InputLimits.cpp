#include "core/base/InputLimits.hpp"

#include <filesystem>
#include <system_error>

namespace payload {

std::string byteCapText(std::uintmax_t bytes) {
  constexpr std::uintmax_t kMiB = 1024u * 1024u;
  if (bytes % kMiB == 0) return std::to_string(bytes / kMiB) + " MB";
  return std::to_string(bytes) + " bytes";
}

std::string fileSizeProblem(const std::string& path, std::uintmax_t cap, const std::string& kind) {
  std::error_code error;
  const auto size = std::filesystem::file_size(path, error);
  if (error) return path + ": cannot read the " + kind + " (" + error.message() + ")";
  if (size > cap) {
    return path + ": the " + kind + " is " + std::to_string(size) + " bytes, over the " + byteCapText(cap) +
           " cap";
  }
  return {};
}

}  // namespace payload
