// One machine's part of a large run: `--shard K/N` on `stress` and `study --synthetic`. The N
// shards split the run into contiguous pieces whose union is exactly the unsharded run.
#pragma once

#include <string>

namespace glissade {

// Shard K of N, K counted from 1 (as Slurm's --array=1-N gives it).
struct Shard {
  int index = 1;
  int count = 1;
};

// Reads "K/N" (1 <= K <= N <= 100000); throws InputError naming `option` otherwise.
Shard parseShard(const std::string& text, const std::string& option);

// The items [begin, end) of shard `shard` among `items` items numbered from 0: sizes differ by at
// most one, shards in order, together exactly 0..items-1.
struct ShardRange {
  int begin = 0;
  int end = 0;
};
ShardRange shardRange(int items, Shard shard);

// The range of shard `text` ("K/N", the value of `option`) among `items` items, `items_name`
// naming them in the error when N exceeds them (e.g. "--episodes"). Throws InputError.
ShardRange shardOption(const std::string& text, const std::string& option, int items,
                       const std::string& items_name);

}  // namespace glissade
