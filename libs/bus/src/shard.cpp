#include "argus/bus/shard.hpp"

#include <stdexcept>
#include <string>

namespace argus::bus {

void validate(const Shard& shard) {
  if (shard.count == 0 || shard.index >= shard.count) {
    throw std::invalid_argument("shard: index " + std::to_string(shard.index) + " of count " +
                                std::to_string(shard.count) +
                                " (count must be >= 1 and index in 0..count-1)");
  }
}

}  // namespace argus::bus
