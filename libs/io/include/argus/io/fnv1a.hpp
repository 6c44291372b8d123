#pragma once
// FNV-1a, 64 bit (Fowler, Noll, Vo; offset basis 14695981039346656037, prime 1099511628211):
// the hash behind the contracts that must not change between platforms, compilers and runs,
// which std::hash does not promise: report ids (pipeline::make_report_id) and shards
// (bus::shard_of). Chain calls to hash several parts: fnv1a_64(b, fnv1a_64(a)).
#include <cstdint>
#include <string_view>

namespace argus::io {

inline constexpr std::uint64_t kFnv1aOffsetBasis = 14695981039346656037ULL;

constexpr std::uint64_t fnv1a_64(std::string_view bytes, std::uint64_t hash = kFnv1aOffsetBasis) {
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ULL;
  }
  return hash;
}

}  // namespace argus::io
