#pragma once

#include "app/cli/Commands.hpp"

namespace payload::cli {

// payload-cli merge OUT.csv PART.csv...     the CSV outputs (--csv) of map/sweep --shard K/N
// payload-cli merge --json PART.json...     their JSON outputs (--json); the merged JSON on stdout
// Checks that the parts are shards of one study (the same "study" object: verb, project digest,
// grid or sweep, flags), cut the same way (one N), each cell once, none missing, and writes
// what the unsharded run writes (with --no-times: byte for byte; docs/cli.md, "merge").
int runMergeCommand(const Arguments& args);

}  // namespace payload::cli
