// SGP4 throughput, single thread: initialisations/s (TLE text -> ready-to-propagate object, the
// work satellite.js's twoline2satrec does) and propagations/s over a TLE file and a time grid:
// prop_per_s with the const propagate(t) (resonance integrated from the epoch on every call),
// prop_cached_per_s with a resonance cache per object (as satellite.js caches in its satrec).
// tools/bench/sgp4_compare.sh runs this, satellite.js (satellite_js/bench.js) and python-sgp4 on
// the same inputs and prints the figures side by side.
//   sgp4_bench TLE_FILE START_MIN STOP_MIN STEP_MIN [MIN_SECONDS]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "argus/astro/sgp4.hpp"
#include "argus/io/tle.hpp"

namespace {

using Clock = std::chrono::steady_clock;

// Runs `round` (which returns how many operations it did) until `seconds` have passed; returns
// operations per second.
template <typename Round>
double run_for(double seconds, Round&& round) {
  const auto begin = Clock::now();
  double spent = 0.0;
  long long count = 0;
  while (spent < seconds) {
    count += round();
    spent = std::chrono::duration<double>(Clock::now() - begin).count();
  }
  return static_cast<double>(count) / spent;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: sgp4_bench TLE_FILE START_MIN STOP_MIN STEP_MIN [MIN_SECONDS]\n");
    return 2;
  }
  const double start = std::atof(argv[2]);
  const double stop = std::atof(argv[3]);
  const double step = std::atof(argv[4]);
  const double min_seconds = argc > 5 ? std::atof(argv[5]) : 1.0;
  const double warmup_seconds = 1.0;  // as bench.js, which needs it for V8's JIT
  if (!(step > 0.0) || !(stop >= start)) {
    std::fprintf(stderr, "sgp4_bench: need STEP > 0 and STOP >= START\n");
    return 2;
  }

  // The line pairs, as bench.js reads them (a "1 " line followed by a "2 " line).
  std::ifstream in(argv[1]);
  if (!in) {
    std::fprintf(stderr, "sgp4_bench: cannot open %s\n", argv[1]);
    return 2;
  }
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  std::vector<std::pair<std::string, std::string>> sets;
  for (std::size_t i = 0; i + 1 < lines.size(); ++i) {
    if (lines[i].rfind("1 ", 0) == 0 && lines[i + 1].rfind("2 ", 0) == 0) {
      sets.emplace_back(lines[i].substr(0, 69), lines[i + 1].substr(0, 69));
      ++i;
    }
  }
  if (sets.empty()) {
    std::fprintf(stderr, "sgp4_bench: no TLEs in %s\n", argv[1]);
    return 2;
  }
  std::vector<double> times;  // start + k * step, stop last (as bench.js and argus propagate)
  for (long k = 0;; ++k) {
    const double t = start + static_cast<double>(k) * step;
    if (t >= stop - 1e-9 * step) {
      times.push_back(stop);
      break;
    }
    times.push_back(t);
  }

  double checksum = 0.0;
  // Initialisation = TLE parse (checksums verified) + SGP4 initialisation, in rounds of at least
  // 1000 so that reading the clock costs nothing.
  const std::size_t repeats = (1000 + sets.size() - 1) / sets.size();
  auto init_round = [&]() -> long long {
    for (std::size_t r = 0; r < repeats; ++r) {
      for (const auto& [l1, l2] : sets) {
        const argus::astro::Sgp4 sgp4(argus::io::to_sgp4_elements(argus::io::parse_tle(l1, l2)));
        checksum += sgp4.brouwer_mean_motion_radpmin();
      }
    }
    return static_cast<long long>(repeats * sets.size());
  };
  run_for(warmup_seconds, init_round);
  const double init_per_s = run_for(min_seconds, init_round);

  // Initialisation alone, from elements already parsed.
  std::vector<argus::astro::Sgp4Elements> elements;
  for (const auto& [l1, l2] : sets) {
    elements.push_back(argus::io::to_sgp4_elements(argus::io::parse_tle(l1, l2)));
  }
  auto init_only_round = [&]() -> long long {
    for (std::size_t r = 0; r < repeats; ++r) {
      for (const auto& e : elements) {
        const argus::astro::Sgp4 sgp4(e);
        checksum += sgp4.brouwer_mean_motion_radpmin();
      }
    }
    return static_cast<long long>(repeats * elements.size());
  };
  run_for(warmup_seconds * 0.3, init_only_round);
  const double init_only_per_s = run_for(min_seconds, init_only_round);

  // Propagations: every object at every time.
  std::vector<argus::astro::Sgp4> objects;
  for (const auto& e : elements) objects.emplace_back(e);
  long long failures = 0;
  auto propagate_round = [&]() -> long long {
    for (const auto& sgp4 : objects) {
      for (double t : times) {
        const auto s = sgp4.propagate(t);
        if (s.ok()) {
          checksum += s.position_km.x();
        } else {
          ++failures;
        }
      }
    }
    return static_cast<long long>(objects.size() * times.size());
  };
  run_for(warmup_seconds, propagate_round);
  const double prop_per_s = run_for(min_seconds, propagate_round);

  // The same, each object with its own Sgp4ResonanceCache, so that resonant deep-space orbits
  // resume the resonance integration where the previous call left it: what satellite.js does
  // (its satrec keeps atime, xli, xni). States are bit-identical to the uncached ones.
  std::vector<argus::astro::Sgp4ResonanceCache> caches(objects.size());
  auto propagate_cached_round = [&]() -> long long {
    for (std::size_t i = 0; i < objects.size(); ++i) {
      for (double t : times) {
        const auto s = objects[i].propagate(t, caches[i]);
        if (s.ok()) {
          checksum += s.position_km.x();
        } else {
          ++failures;
        }
      }
    }
    return static_cast<long long>(objects.size() * times.size());
  };
  run_for(warmup_seconds * 0.3, propagate_cached_round);
  const double prop_cached_per_s = run_for(min_seconds, propagate_cached_round);

  std::printf(
      "argus sets=%zu times=%zu init_per_s=%.0f init_only_per_s=%.0f prop_per_s=%.0f "
      "prop_cached_per_s=%.0f checksum=%.6e failures=%lld\n",
      sets.size(), times.size(), init_per_s, init_only_per_s, prop_per_s, prop_cached_per_s,
      checksum, failures);
  return 0;
}
