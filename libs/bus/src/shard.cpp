#include "argus/bus/shard.hpp"

#include <stdexcept>
#include <string>

namespace argus::bus {

std::uint64_t fnv1a_64(std::string_view bytes) {
  std::uint64_t hash = 14695981039346656037ULL;
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ULL;
  }
  return hash;
}

void validate(const Shard& shard) {
  if (shard.count == 0 || shard.index >= shard.count) {
    throw std::invalid_argument("shard: index " + std::to_string(shard.index) + " of count " +
                                std::to_string(shard.count) +
                                " (count must be >= 1 and index in 0..count-1)");
  }
}

}  // namespace argus::bus
