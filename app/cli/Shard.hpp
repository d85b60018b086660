#pragma once

// `--shard K/N` of the map and sweep verbs: shard K of N computes the cells (points) whose index
// i has i mod N = K, so the N shards together hold every cell exactly once and a map's rows of
// near and far cells spread evenly over them. A sharded output carries what `payload-cli merge`
// needs: its shard, and the study's definition (the "study" object: verb, project digest, grid
// or sweep, the flags that change a number). CSV outputs carry them as two trailing comment
// lines, `# shard K/N` and `# study {JSON}`; JSON outputs as the keys "shard" and "study".

#include <nlohmann/json.hpp>

#include <string>

namespace payload::cli {

struct LoadedProject;

struct Shard {
  int index = 0;        // K
  int count = 1;        // N; 1: the whole study
  bool active = false;  // --shard given

  bool owns(long long cell) const { return cell % count == index; }
  nlohmann::json json() const { return {{"index", index}, {"count", count}}; }
  std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
};

constexpr int kMaxShards = 100000;

// "K/N" with 0 <= K < N <= kMaxShards, both whole numbers; UsageError naming --shard otherwise.
Shard parseShard(const std::string& text);

// The CSV trailer of a shard's output: "# shard K/N\n# study {compact JSON}\n".
std::string shardTrailer(const Shard& shard, const nlohmann::json& study);

// A digest of what a project computes: its resolved settings (projectToJson, paths as written,
// --set overrides applied) and the bytes of its URDF, by 64-bit FNV-1a, as "fnv1a64:16 hex
// digits". Two copies of a project at different paths give the same digest; an edited value
// or URDF another. An identity check between the parts of one study, not a security hash.
std::string projectDigest(const LoadedProject& loaded);

}  // namespace payload::cli
