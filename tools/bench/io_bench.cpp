// Archive reader throughput, single thread (issue 7): TLE lines parsed per second (target >= 1e6),
// through parse_tle alone, the streaming TleReader, and the format-recognising archive reader
// (which also converts each epoch to TAI); OEM states parsed per second in KVN and in XML.
// Inputs are made in memory (a TLE history of one real set, Vallado's 00005, repeated with
// increasing epochs; OEMs of a circular LEO written by format_oem and by an XML template shaped
// like NASA JSC's ISS files), so that disk speed does not enter. Counters: lines_per_s,
// states_per_s. Also the state JSON Lines codec (issue 6: `argus replay` parses every line it
// publishes, argusd formats every OD it stores): one line of argus simulate's shape, full
// covariance, parsed and formatted.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "argus/io/archive.hpp"
#include "argus/io/ccsds.hpp"
#include "argus/io/oem.hpp"
#include "argus/io/state_jsonl.hpp"
#include "argus/io/tle.hpp"

namespace {

using argus::astro::Epoch;

constexpr char kLine1[] = "1 00005U 58002B   00179.78495062  .00000023  00000-0  28098-4 0  4753";
constexpr char kLine2[] = "2 00005  34.2682 348.7242 1859667 331.7664  19.3264 10.82419157413667";

// `sets` element sets of object 00005 with day-of-year epochs 1.0, 1.1, ... (checksums fixed).
std::string tle_history(int sets) {
  std::string text;
  text.reserve(static_cast<std::size_t>(sets) * 140);
  for (int i = 0; i < sets; ++i) {
    std::string l1 = kLine1;
    char epoch[16];
    std::snprintf(epoch, sizeof epoch, "%012.8f", 1.0 + 0.001 * (i % 300000));
    l1.replace(20, 12, epoch);
    l1[68] = static_cast<char>('0' + argus::io::tle_checksum(l1));
    text += l1;
    text += '\n';
    text += kLine2;
    text += '\n';
  }
  return text;
}

void BM_ParseTle(benchmark::State& state) {
  std::int64_t lines = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(argus::io::parse_tle(kLine1, kLine2));
    lines += 2;
  }
  state.counters["lines_per_s"] =
      benchmark::Counter(static_cast<double>(lines), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ParseTle);

void BM_TleReader(benchmark::State& state) {
  const std::string text = tle_history(20000);
  std::int64_t lines = 0;
  for (auto _ : state) {
    std::istringstream in(text);
    argus::io::TleReader reader(in);
    while (auto item = reader.next()) {
      benchmark::DoNotOptimize(item);
      lines += 2;
    }
  }
  state.counters["lines_per_s"] =
      benchmark::Counter(static_cast<double>(lines), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TleReader)->Unit(benchmark::kMillisecond);

void BM_ArchiveTle(benchmark::State& state) {
  const std::string text = tle_history(20000);
  std::int64_t lines = 0;
  for (auto _ : state) {
    std::istringstream in(text);
    auto reader = argus::io::open_archive(in, "bench");
    while (auto item = reader->next()) {
      benchmark::DoNotOptimize(item);
      lines += 2;
    }
  }
  state.counters["lines_per_s"] =
      benchmark::Counter(static_cast<double>(lines), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ArchiveTle)->Unit(benchmark::kMillisecond);

std::vector<argus::astro::CartesianState> leo_states(int count) {
  std::vector<argus::astro::CartesianState> states;
  const Epoch start = Epoch::from_utc_iso("2021-12-17T12:00:00Z");
  const double radius_m = 6778137.0;
  const double rate = std::sqrt(3.986004418e14 / (radius_m * radius_m * radius_m));
  for (int i = 0; i < count; ++i) {
    const double t = 60.0 * i;
    argus::astro::CartesianState s;
    s.epoch = start.plus_seconds(t);
    s.position_m = {radius_m * std::cos(rate * t), radius_m * std::sin(rate * t), 0.0};
    s.velocity_mps = {-radius_m * rate * std::sin(rate * t), radius_m * rate * std::cos(rate * t),
                      0.0};
    states.push_back(s);
  }
  return states;
}

void BM_OemKvn(benchmark::State& state) {
  argus::io::OemHeader header{Epoch::from_utc_iso("2026-01-01T00:00:00Z"), "ARGUS", {}};
  argus::io::OemSegment segment;
  segment.object_name = "LEO";
  segment.object_id = "90001";
  segment.frame = argus::astro::Frame::EME2000;
  segment.states = leo_states(20000);
  const std::string text = argus::io::format_oem(header, {segment});
  std::int64_t states = 0;
  for (auto _ : state) {
    const auto oem = argus::io::parse_oem(text);
    states += static_cast<std::int64_t>(oem.segments.front().states.size());
  }
  state.counters["states_per_s"] =
      benchmark::Counter(static_cast<double>(states), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_OemKvn)->Unit(benchmark::kMillisecond);

void BM_OemXml(benchmark::State& state) {
  const auto states = leo_states(20000);
  std::string text =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<ndm>\n<oem id=\"CCSDS_OEM_VERS\" "
      "version=\"2.0\">\n<header>\n<CREATION_DATE>2021-351T18:28:50.585Z</CREATION_DATE>\n"
      "<ORIGINATOR>JSC</ORIGINATOR>\n</header>\n<body>\n<segment>\n<metadata>\n"
      "<OBJECT_NAME>ISS</OBJECT_NAME>\n<OBJECT_ID>1998-067-A</OBJECT_ID>\n"
      "<CENTER_NAME>EARTH</CENTER_NAME>\n<REF_FRAME>EME2000</REF_FRAME>\n"
      "<TIME_SYSTEM>UTC</TIME_SYSTEM>\n<START_TIME>" +
      states.front().epoch.to_utc_iso(3) + "</START_TIME>\n<STOP_TIME>" +
      states.back().epoch.to_utc_iso(3) + "</STOP_TIME>\n</metadata>\n<data>\n";
  for (const auto& s : states) {
    char buffer[512];
    std::snprintf(buffer, sizeof buffer,
                  "<stateVector>\n<EPOCH>%s</EPOCH>\n<X units=\"km\">%.14f</X>\n<Y "
                  "units=\"km\">%.14f</Y>\n<Z units=\"km\">%.14f</Z>\n<X_DOT "
                  "units=\"km/s\">%.16f</X_DOT>\n<Y_DOT units=\"km/s\">%.16f</Y_DOT>\n<Z_DOT "
                  "units=\"km/s\">%.16f</Z_DOT>\n</stateVector>\n",
                  s.epoch.to_utc_iso(3).c_str(), s.position_m[0] * 1e-3, s.position_m[1] * 1e-3,
                  s.position_m[2] * 1e-3, s.velocity_mps[0] * 1e-3, s.velocity_mps[1] * 1e-3,
                  s.velocity_mps[2] * 1e-3);
    text += buffer;
  }
  text += "</data>\n</segment>\n</body>\n</oem>\n</ndm>\n";
  std::int64_t count = 0;
  for (auto _ : state) {
    const auto oem = argus::io::parse_oem(text);
    count += static_cast<std::int64_t>(oem.segments.front().states.size());
  }
  state.counters["states_per_s"] =
      benchmark::Counter(static_cast<double>(count), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_OemXml)->Unit(benchmark::kMillisecond);

}  // namespace

// A state line as argus simulate writes them: 10-character id, full covariance, drag and SRP.
argus::io::StateRecord simulated_state() {
  argus::io::StateRecord r;
  r.object_id = "Q000012345";
  r.state.epoch = Epoch::from_utc_iso("2026-03-01T06:00:00.123456Z");
  r.state.position_m = {6778137.123456789, -12345.678901234, 1234.567890123};
  r.state.velocity_mps = {-1.2345678901, 7612.3456789012, 3.4567890123};
  argus::astro::Matrix6d c = argus::astro::Matrix6d::Zero();
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j <= i; ++j) {
      c(i, j) = c(j, i) = (i == j ? (i < 3 ? 25.0 : 1e-4) : 1e-7 * (i + 1) * (j + 2)) * 1.0000001;
    }
  }
  r.covariance = c;
  r.drag_m2kg = 0.01;
  r.srp_m2kg = 0.01;
  r.source = "argus-simulate";
  return r;
}

void BM_ParseStateLine(benchmark::State& state) {
  const std::string line = argus::io::format_state_line(simulated_state());
  std::int64_t lines = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(argus::io::parse_state_line(line));
    ++lines;
  }
  state.counters["lines_per_s"] =
      benchmark::Counter(static_cast<double>(lines), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ParseStateLine);

void BM_FormatStateLine(benchmark::State& state) {
  const argus::io::StateRecord record = simulated_state();
  std::int64_t lines = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(argus::io::format_state_line(record));
    ++lines;
  }
  state.counters["lines_per_s"] =
      benchmark::Counter(static_cast<double>(lines), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FormatStateLine);

BENCHMARK_MAIN();
