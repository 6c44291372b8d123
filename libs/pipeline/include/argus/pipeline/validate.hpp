#pragma once
// Input validation: every OD is checked before it may touch a track.
#include <optional>
#include <string>

#include "argus/io/records.hpp"

namespace argus::pipeline {

struct Rejection {
  std::string reason;  // stable code, counted by the daemon: "non-finite", "empty-object-id", ...
  std::string detail;  // for people: which field, which value
};

// Physical plausibility and well-formedness of one OD, independent of any track: object id,
// an epoch with a UTC date (has_utc_date), finite numbers, a geocentric distance between 6000 km
// (below the Earth's surface there is no orbit to track) and 2e6 km (beyond the Moon's sphere of
// influence Argus does not model), a speed below 20 km/s, non-negative area-to-mass ratios, and a
// covariance with a non-negative diagonal.
std::optional<Rejection> validate_state(const io::StateRecord& record);

// Whether `epoch` has a UTC calendar date (1960 onwards, within astro's supported years): what
// every stored or published record needs to state it.
bool has_utc_date(astro::Epoch epoch);

}  // namespace argus::pipeline
