#include "stress/shard.h"

#include <charconv>

#include "glissade/io/input_error.h"

namespace glissade {

Shard parseShard(const std::string& text, const std::string& option) {
  const auto slash = text.find('/');
  Shard s;
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  const bool ok = slash != std::string::npos &&
                  std::from_chars(begin, begin + slash, s.index).ptr == begin + slash &&
                  std::from_chars(begin + slash + 1, end, s.count).ptr == end && slash > 0 &&
                  slash + 1 < text.size() && s.count >= 1 && s.count <= 100000 && s.index >= 1 &&
                  s.index <= s.count;
  if (!ok) {
    throw InputError(option + ": " + text + ": expected K/N, shard K of N with 1 <= K <= N (e.g. 3/8)");
  }
  return s;
}

ShardRange shardRange(int items, Shard shard) {
  // floor(k * items / n) boundaries, in 64 bits: no overflow for any int count
  const auto at = [&](int k) {
    return static_cast<int>(static_cast<long long>(k) * items / shard.count);
  };
  return {at(shard.index - 1), at(shard.index)};
}

ShardRange shardOption(const std::string& text, const std::string& option, int items,
                       const std::string& items_name) {
  const Shard shard = parseShard(text, option);
  if (shard.count > items) {
    throw InputError(option + ": " + text + ": expected at most as many shards as " + items_name + " (" +
                     std::to_string(items) + ")");
  }
  return shardRange(items, shard);
}

}  // namespace glissade
