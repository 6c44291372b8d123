#pragma once
// Scale-out by object (DESIGN.md, config `shard: {index: k, count: N}`): instance k of N takes
// only the objects whose id hashes to k, so N daemons share a catalog and each object has one
// owner. The hash is part of the contract (a producer may partition the same way): FNV-1a,
// 64 bit (io/fnv1a.hpp), over the id's bytes, modulo N. FNV-1a because it is stable across
// platforms, compilers and runs (std::hash promises none of that) and spreads catalog numbers
// evenly.
#include <cstdint>
#include <string_view>

#include "argus/io/fnv1a.hpp"

namespace argus::bus {

struct Shard {
  std::uint32_t index = 0;
  std::uint32_t count = 1;  // 1: one instance takes everything
};

using io::fnv1a_64;

// The shard (0..count-1) that owns `object_id`.
inline std::uint32_t shard_of(std::string_view object_id, std::uint32_t count) {
  return static_cast<std::uint32_t>(fnv1a_64(object_id) % count);
}

// Whether `shard` owns `object_id`: the one test both the reader's content filter and the
// daemon's track resumption apply.
inline bool owns(const Shard& shard, std::string_view object_id) {
  return shard_of(object_id, shard.count) == shard.index;
}

// Throws std::invalid_argument unless count >= 1 and index < count.
void validate(const Shard& shard);

}  // namespace argus::bus
