// State JSON Lines codec: hand values, exact round trips, every rejection reason, the reader.
#include "argus/io/state_jsonl.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "argus/testing/same_bits.hpp"

namespace argus::io {
namespace {

using argus::testing::same_bits;
using astro::Epoch;
using nlohmann::json;

// Any finite double, every exponent equally likely (random bit patterns).
double random_finite(std::mt19937_64& rng) {
  for (;;) {
    const double x = std::bit_cast<double>(rng());
    if (std::isfinite(x)) {
      return x;
    }
  }
}

// Doubles of the size real states have, with random low bits.
double random_everyday(std::mt19937_64& rng, double scale) {
  return std::uniform_real_distribution<double>(-scale, scale)(rng);
}

StateRecord random_record(std::mt19937_64& rng, bool any_bits) {
  const auto value = [&](double scale) {
    return any_bits ? random_finite(rng) : random_everyday(rng, scale);
  };
  StateRecord r;
  r.object_id = std::to_string(rng() % 100000);
  // Whole microseconds between 2000 and 2040: what a line can carry exactly.
  const auto us = static_cast<std::int64_t>(rng() % (40LL * 365 * 86400 * 1000000));
  r.state.epoch = Epoch::from_tai_ns(us * 1000);
  r.frame = static_cast<astro::Frame>(rng() % 4);
  r.state.position_m = {value(4.2e7), value(4.2e7), value(4.2e7)};
  r.state.velocity_mps = {value(8e3), value(8e3), value(8e3)};
  if (rng() % 4 != 0) {
    astro::Matrix6d c;
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j <= i; ++j) {
        const double x = value(i < 3 ? 1e4 : 1e-2);
        c(i, j) = c(j, i) = (i == j) ? std::abs(x) : x;
      }
    }
    r.covariance = c;
  }
  if (rng() % 2 != 0) {
    r.drag_m2kg = std::abs(value(0.1));
  }
  if (rng() % 2 != 0) {
    r.srp_m2kg = std::abs(value(0.1));
  }
  if (rng() % 2 != 0) {
    r.source = "od-run \"" + std::to_string(rng() % 1000) + "\"\t\\ é";
  }
  r.od_sequence = rng() % 3 == 0 ? 0 : rng();
  r.epoch_scale = static_cast<astro::TimeScale>(rng() % 4);
  return r;
}

void expect_same_record(const StateRecord& a, const StateRecord& b) {
  EXPECT_EQ(a.object_id, b.object_id);
  EXPECT_EQ(a.state.epoch.tai_ns(), b.state.epoch.tai_ns());
  EXPECT_EQ(a.frame, b.frame);
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(same_bits(a.state.position_m[i], b.state.position_m[i])) << "position " << i;
    EXPECT_TRUE(same_bits(a.state.velocity_mps[i], b.state.velocity_mps[i])) << "velocity " << i;
  }
  ASSERT_EQ(a.covariance.has_value(), b.covariance.has_value());
  if (a.covariance) {
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        EXPECT_TRUE(same_bits((*a.covariance)(i, j), (*b.covariance)(i, j)))
            << "covariance " << i << "," << j;
      }
    }
  }
  ASSERT_EQ(a.drag_m2kg.has_value(), b.drag_m2kg.has_value());
  if (a.drag_m2kg) {
    EXPECT_TRUE(same_bits(*a.drag_m2kg, *b.drag_m2kg));
  }
  ASSERT_EQ(a.srp_m2kg.has_value(), b.srp_m2kg.has_value());
  if (a.srp_m2kg) {
    EXPECT_TRUE(same_bits(*a.srp_m2kg, *b.srp_m2kg));
  }
  EXPECT_EQ(a.source, b.source);
  EXPECT_EQ(a.od_sequence, b.od_sequence);
  EXPECT_EQ(a.epoch_scale, b.epoch_scale);
}

// The line of the tests below, member by member, so that a test can change one member.
using Members = std::vector<std::pair<std::string, std::string>>;

Members base_members() {
  return {{"object_id", R"("90001")"},
          {"epoch", R"("2026-03-01T12:00:00.000000Z")"},
          {"frame", R"("GCRF")"},
          {"position_km", "[6778.137,0.0,0.0]"},
          {"velocity_kms", "[0.0,7.6685,0.0]"}};
}

std::string line_of(const Members& members) {
  std::string out = "{";
  for (const auto& [key, value] : members) {
    out += (out.size() > 1 ? "," : "") + json(key).dump() + ":" + value;
  }
  return out + "}";
}

std::string with(const std::string& key, const std::string& value) {
  Members m = base_members();
  bool replaced = false;
  for (auto& [k, v] : m) {
    if (k == key) {
      v = value;
      replaced = true;
    }
  }
  if (!replaced) {
    m.emplace_back(key, value);
  }
  return line_of(m);
}

std::string without(const std::string& key) {
  Members m = base_members();
  std::erase_if(m, [&](const auto& kv) { return kv.first == key; });
  return line_of(m);
}

std::string covariance_text(int bad_index = -1, const std::string& bad_value = "") {
  std::string out = "[";
  for (int k = 0; k < 21; ++k) {
    out += (k > 0 ? "," : "") + (k == bad_index ? bad_value : std::to_string(k + 1) + "e-6");
  }
  return out + "]";
}

TEST(StateJsonl, ReadsHandValuesInSiUnits) {
  const std::string line =
      R"({"object_id":"90001","epoch":"2000-01-01T11:58:55.816000Z","frame":"GCRF",)"
      R"("position_km":[6778.137,-1.5,0.001],"velocity_kms":[0,7.6685,-0.0001],)"
      R"("covariance":)" +
      covariance_text() +
      R"(,"drag_m2kg":0.0123,"srp_m2kg":0.02,"source":"od \"A\"",)"
      R"("od_sequence":42,"time_scale":"GPS"})";
  const StateRecord r = parse_state_line(line);
  EXPECT_EQ(r.object_id, "90001");
  // J2000.0 = 2000-01-01T12:00:00 TT = 11:59:27.816 TAI = 11:58:55.816 UTC (TAI - UTC = 32 s).
  EXPECT_EQ(r.state.epoch.tai_ns(), 0);
  EXPECT_EQ(r.frame, astro::Frame::GCRF);
  // Exact: the decimal point moves, so each value is the double nearest the SI decimal.
  EXPECT_EQ(r.state.position_m.x(), 6778137.0);
  EXPECT_EQ(r.state.position_m.y(), -1500.0);
  EXPECT_EQ(r.state.position_m.z(), 1.0);
  EXPECT_EQ(r.state.velocity_mps.x(), 0.0);
  EXPECT_EQ(r.state.velocity_mps.y(), 7668.5);
  EXPECT_EQ(r.state.velocity_mps.z(), -0.1);
  ASSERT_TRUE(r.covariance.has_value());
  // Lower triangle row by row: element k of the list is (i, j), k = i (i + 1) / 2 + j, and
  // (k + 1) 1e-6 km^2 = (k + 1) m^2 (same factor 1e6 for km^2/s and km^2/s^2).
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j <= i; ++j) {
      const double expected = i * (i + 1) / 2 + j + 1;
      EXPECT_EQ((*r.covariance)(i, j), expected) << i << "," << j;
      EXPECT_EQ((*r.covariance)(j, i), expected) << j << "," << i;
    }
  }
  EXPECT_EQ(r.drag_m2kg, 0.0123);
  EXPECT_EQ(r.srp_m2kg, 0.02);
  EXPECT_EQ(r.source, "od \"A\"");
  EXPECT_EQ(r.od_sequence, 42u);
  EXPECT_EQ(r.epoch_scale, astro::TimeScale::GPS);
}

TEST(StateJsonl, EpochIsUtc) {
  // 2017-01-01T00:00:00 UTC = 00:00:37 TAI (TAI - UTC = 37 s since 2017-01-01, IERS Bulletin C
  // 52), 6210 days minus 11:59:27.816 after J2000.0's TAI reading: 536500869.184 s.
  const StateRecord r = parse_state_line(with("epoch", R"("2017-01-01T00:00:00.000000Z")"));
  EXPECT_EQ(r.state.epoch.tai_ns(), 536500869184000000);
}

TEST(StateJsonl, OptionalMembersMayBeAbsentOrNull) {
  for (const std::string& line :
       {line_of(base_members()), line_of({{"object_id", R"("90001")"},
                                          {"epoch", R"("2026-03-01T12:00:00.000000Z")"},
                                          {"frame", R"("GCRF")"},
                                          {"position_km", "[6778.137,0.0,0.0]"},
                                          {"velocity_kms", "[0.0,7.6685,0.0]"},
                                          {"covariance", "null"},
                                          {"drag_m2kg", "null"},
                                          {"srp_m2kg", "null"},
                                          {"source", "null"},
                                          {"od_sequence", "null"},
                                          {"time_scale", "null"}})}) {
    const StateRecord r = parse_state_line(line);
    EXPECT_FALSE(r.covariance.has_value());
    EXPECT_FALSE(r.drag_m2kg.has_value());
    EXPECT_FALSE(r.srp_m2kg.has_value());
    EXPECT_EQ(r.source, "");
    EXPECT_EQ(r.od_sequence, 0u);
    EXPECT_EQ(r.epoch_scale, astro::TimeScale::UTC);
  }
}

TEST(StateJsonl, FrameNamesAndAliases) {
  EXPECT_EQ(parse_state_line(with("frame", R"("EME2000")")).frame, astro::Frame::EME2000);
  EXPECT_EQ(parse_state_line(with("frame", R"("J2000")")).frame, astro::Frame::EME2000);
  EXPECT_EQ(parse_state_line(with("frame", R"("TEME")")).frame, astro::Frame::TEME);
  EXPECT_EQ(parse_state_line(with("frame", R"("itrf")")).frame, astro::Frame::ITRF);
}

TEST(StateJsonl, UnknownMembersAreIgnored) {
  const StateRecord plain = parse_state_line(line_of(base_members()));
  Members m = base_members();
  m.emplace(m.begin(), "comment", R"({"nested":[1,{"a":null}],"x":"y"})");
  m.emplace_back("position_m", "[1,2,3]");
  m.emplace_back("covariance_rtn", "\"unused\"");
  expect_same_record(plain, parse_state_line(line_of(m)));
}

TEST(StateJsonl, WritesKilometresExactly) {
  StateRecord r;
  r.object_id = "90001";
  r.state.epoch = Epoch::from_utc_iso("2026-03-01T12:00:00Z");
  r.state.position_m = {6778137.0, 0.0, -1.0};
  r.state.velocity_mps = {-0.0, 7668.5, 1e-3};
  r.drag_m2kg = 0.01;
  EXPECT_EQ(format_state_line(r),
            R"({"object_id":"90001","epoch":"2026-03-01T12:00:00.000000Z","frame":"GCRF",)"
            R"("position_km":[6778.137,0.0,-0.001],"velocity_kms":[-0.0,7.6685,0.000001],)"
            R"("drag_m2kg":0.01})");
}

TEST(StateJsonl, WritesEveryMember) {
  StateRecord r;
  r.object_id = "A";
  r.state.epoch = Epoch::from_utc_iso("2026-03-01T12:00:00.5Z");
  r.frame = astro::Frame::TEME;
  astro::Matrix6d c = astro::Matrix6d::Zero();
  c(0, 0) = 1.0;    // 1 m^2 = 1e-6 km^2
  c(5, 4) = -2e-6;  // m^2/s^2 -> km^2/s^2; only the lower triangle is written
  c(4, 5) = 99.0;
  r.covariance = c;
  r.srp_m2kg = 0.02;
  r.source = "x";
  r.od_sequence = 18446744073709551615u;
  r.epoch_scale = astro::TimeScale::TT;
  const json j = json::parse(format_state_line(r));
  EXPECT_EQ(j["epoch"], "2026-03-01T12:00:00.500000Z");
  EXPECT_EQ(j["frame"], "TEME");
  ASSERT_EQ(j["covariance"].size(), 21u);
  EXPECT_EQ(j["covariance"][0].get<double>(), 1e-6);
  EXPECT_EQ(j["covariance"][19].get<double>(), -2e-12);  // (5,4): 15 + 4
  EXPECT_EQ(j["covariance"][20].get<double>(), 0.0);
  EXPECT_EQ(j["srp_m2kg"].get<double>(), 0.02);
  EXPECT_FALSE(j.contains("drag_m2kg"));
  EXPECT_EQ(j["source"], "x");
  EXPECT_EQ(j["od_sequence"].get<std::uint64_t>(), 18446744073709551615u);
  EXPECT_EQ(j["time_scale"], "TT");
}

// Printable ASCII is escaped by the writer itself ('"' and '\\' get a backslash), anything else
// by nlohmann: either way the text is what nlohmann writes, and it reads back.
TEST(StateJsonl, WritesStringsAsNlohmannEscapesThem) {
  const std::vector<std::string> sources = {
      "plain file.jsonl:12", "quote \" inside",   "back\\slash", "tab\there",     "\x01", "del\x7f",
      "caf\xc3\xa9",         "\xe2\x82\xac euro", "/slash/",     "bad utf-8 \xff"};
  for (const auto& source : sources) {
    StateRecord r;
    r.object_id = "A";
    r.source = source;
    const std::string line = format_state_line(r);
    const std::string expected = json(source).dump(-1, ' ', false, json::error_handler_t::replace);
    EXPECT_NE(line.find("\"source\":" + expected), std::string::npos) << line;
    if (source != "bad utf-8 \xff") {
      EXPECT_EQ(parse_state_line(line).source, source);
    }
  }
}

TEST(StateJsonl, RefusesToWriteNonFiniteNumbers) {
  StateRecord r;
  r.object_id = "A";
  r.state.position_m.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(format_state_line(r), std::invalid_argument);
}

TEST(StateJsonl, LineRoundTripIsBitExactForEverydayValues) {
  std::mt19937_64 rng(20260301);
  for (int n = 0; n < 2000; ++n) {
    const StateRecord r = random_record(rng, false);
    const std::string line = format_state_line(r);
    SCOPED_TRACE(line);
    const StateRecord back = parse_state_line(line);
    expect_same_record(r, back);
    EXPECT_EQ(format_state_line(back), line);
  }
}

TEST(StateJsonl, LineRoundTripIsBitExactForEveryDouble) {
  // Random bit patterns reach every binade, subnormals and signed zeros included.
  std::mt19937_64 rng(7);
  for (int n = 0; n < 2000; ++n) {
    const StateRecord r = random_record(rng, true);
    const std::string line = format_state_line(r);
    SCOPED_TRACE(line);
    expect_same_record(r, parse_state_line(line));
  }
  StateRecord r = random_record(rng, false);
  r.state.position_m = {std::numeric_limits<double>::max(), -std::numeric_limits<double>::min(),
                        std::numeric_limits<double>::denorm_min()};
  expect_same_record(r, parse_state_line(format_state_line(r)));
}

TEST(StateJsonl, TextRoundTripKeepsTheNumbers) {
  // Text -> record -> text: the same values, in the writer's canonical spelling.
  const std::string line =
      R"({"object_id":"7","epoch":"2026-03-01T12:00:00.123456Z","frame":"ITRF",)"
      R"("position_km":[-4.2e4,1E-3,123456789012345678901234567890],)"
      R"("velocity_kms":[7,-0,3.0e+0],"drag_m2kg":1e-2})";
  const std::string written = format_state_line(parse_state_line(line));
  EXPECT_EQ(written, R"({"object_id":"7","epoch":"2026-03-01T12:00:00.123456Z","frame":"ITRF",)"
                     R"("position_km":[-42000.0,0.001,1.2345678901234569e29],)"
                     R"("velocity_kms":[7.0,0.0,3.0],"drag_m2kg":0.01})");
  EXPECT_EQ(format_state_line(parse_state_line(written)), written);
}

TEST(StateJsonl, EpochsRoundTripToTheMicrosecond) {
  StateRecord r = parse_state_line(line_of(base_members()));
  const std::int64_t whole_us = r.state.epoch.tai_ns();
  r.state.epoch = Epoch::from_tai_ns(whole_us + 123456789);  // 0.123456789 s later
  const StateRecord back = parse_state_line(format_state_line(r));
  EXPECT_LT(std::abs(back.state.epoch.tai_ns() - r.state.epoch.tai_ns()), 1000);
  EXPECT_EQ(back.state.epoch.tai_ns() % 1000, whole_us % 1000);
}

TEST(StateJsonl, DomRoundTripIsWithinOneUlp) {
  std::mt19937_64 rng(99);
  for (int n = 0; n < 500; ++n) {
    const StateRecord r = random_record(rng, false);
    // Through text as well, as a program using nlohmann directly would.
    const StateRecord back = state_from_json(json::parse(state_to_json(r).dump()));
    EXPECT_EQ(back.object_id, r.object_id);
    EXPECT_EQ(back.state.epoch, r.state.epoch);
    for (int i = 0; i < 3; ++i) {
      const double x = r.state.position_m[i];
      EXPECT_LE(std::abs(back.state.position_m[i] - x),
                std::nextafter(std::abs(x), INFINITY) - std::abs(x));
    }
  }
  // Decimal inputs still give the double nearest the SI decimal.
  const StateRecord hand = state_from_json(json::parse(line_of(base_members())));
  EXPECT_EQ(hand.state.position_m.x(), 6778137.0);
  EXPECT_EQ(hand.state.velocity_mps.y(), 7668.5);
}

struct Rejection {
  std::string line;
  std::string reason;
  std::string field;
  std::string in_message;  // a substring the message must contain (the offending value)
};

class StateRejection : public ::testing::TestWithParam<Rejection> {};

TEST_P(StateRejection, NamesReasonFieldAndValue) {
  const Rejection& expected = GetParam();
  SCOPED_TRACE(expected.line);
  try {
    parse_state_line(expected.line);
    FAIL() << "accepted";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.reason(), expected.reason) << e.what();
    EXPECT_EQ(e.field(), expected.field) << e.what();
    const std::string message = e.what();
    EXPECT_NE(message.find(expected.in_message), std::string::npos) << message;
    if (!expected.field.empty()) {
      EXPECT_NE(message.find(expected.field), std::string::npos) << message;
    }
  }
}

const std::string kLongId(65, 'x');

INSTANTIATE_TEST_SUITE_P(
    EveryReason, StateRejection,
    ::testing::Values(
        Rejection{"not json", "bad-json", "", "byte 2"}, Rejection{"", "bad-json", "", "byte"},
        Rejection{line_of(base_members()) + " x", "bad-json", "", "byte"},
        Rejection{line_of(base_members()).substr(0, 40), "bad-json", "", "byte"},
        Rejection{with("position_km", "[NaN,0,0]"), "bad-json", "", "byte"},
        Rejection{with("velocity_kms", "[Infinity,0,0]"), "bad-json", "", "byte"},
        Rejection{"[1,2,3]", "wrong-type", "", "array"},
        Rejection{without("object_id"), "missing-field", "object_id", "absent"},
        Rejection{without("epoch"), "missing-field", "epoch", "absent"},
        Rejection{without("frame"), "missing-field", "frame", "absent"},
        Rejection{without("position_km"), "missing-field", "position_km", "absent"},
        Rejection{without("velocity_kms"), "missing-field", "velocity_kms", "absent"},
        Rejection{with("epoch", "null"), "missing-field", "epoch", "null"},
        Rejection{with("position_km", R"("abc")"), "wrong-type", "position_km", "string"},
        Rejection{with("position_km", R"([1,2,"x"])"), "wrong-type", "position_km[2]", "\"x\""},
        Rejection{with("velocity_kms", "[1,true,3]"), "wrong-type", "velocity_kms[1]", "true"},
        Rejection{with("position_km", "[1,2]"), "bad-value", "position_km", "2 elements"},
        Rejection{with("position_km", "[1,2,3,4]"), "bad-value", "position_km", "4 elements"},
        Rejection{with("frame", R"("XYZ")"), "unknown-frame", "frame", "\"XYZ\""},
        Rejection{with("frame", "3"), "wrong-type", "frame", "number"},
        Rejection{with("position_km", "[1e999,0,0]"), "non-finite", "position_km[0]", "1e999"},
        Rejection{with("position_km", "[0,-1E400,0]"), "non-finite", "position_km[1]", "-1E400"},
        // A number no double can hold is refused wherever it stands, ignored members included.
        Rejection{with("extra", R"({"deep":[0,1e999]})"), "non-finite", "extra.deep[1]", "1e999"},
        Rejection{"1e999", "non-finite", "", "1e999"},
        Rejection{with("extra", std::string(200, '[') + std::string(200, ']')), "bad-json", "",
                  "nested deeper than 128"},
        // Finite in km, infinite in m.
        Rejection{with("velocity_kms", "[0,-1e307,0]"), "non-finite", "velocity_kms[1]", "-1e307"},
        Rejection{with("epoch", R"("2026-13-45T00:00:00Z")"), "bad-epoch", "epoch",
                  "2026-13-45T00:00:00Z"},
        Rejection{with("epoch", R"("yesterday")"), "bad-epoch", "epoch", "yesterday"},
        Rejection{with("epoch", "1234"), "wrong-type", "epoch", "number"},
        Rejection{with("covariance", "[1,2,3]"), "bad-covariance", "covariance", "got 3"},
        Rejection{with("covariance", covariance_text(2, "-1e-6")), "bad-covariance",
                  "covariance[2]", "-1e-6"},
        Rejection{with("covariance", covariance_text(4, "1e999")), "non-finite", "covariance[4]",
                  "1e999"},
        Rejection{with("covariance", covariance_text(7, "\"big\"")), "wrong-type", "covariance[7]",
                  "string"},
        Rejection{with("covariance", R"("none")"), "wrong-type", "covariance", "string"},
        Rejection{with("object_id", json(kLongId).dump()), "object-id-too-long", "object_id",
                  "65 bytes"},
        Rejection{with("object_id", R"("")"), "empty-object-id", "object_id", "empty"},
        Rejection{with("object_id", "90001"), "wrong-type", "object_id", "number"},
        Rejection{with("drag_m2kg", "-0.1"), "bad-value", "drag_m2kg", "-0.1"},
        Rejection{with("srp_m2kg", "-1"), "bad-value", "srp_m2kg", "-1"},
        Rejection{with("drag_m2kg", R"("0.01")"), "wrong-type", "drag_m2kg", "string"},
        Rejection{with("od_sequence", "-1"), "bad-value", "od_sequence", "-1"},
        Rejection{with("od_sequence", "1.5"), "wrong-type", "od_sequence", "1.5"},
        Rejection{with("time_scale", R"("UT1")"), "bad-value", "time_scale", "\"UT1\""},
        Rejection{with("source", "5"), "wrong-type", "source", "number"}));

TEST(StateJsonl, LongKeysAndDeepPathsDoNotGetInTheWay) {
  // The parser keeps raw number text only under short paths and bounds the nesting; an unknown
  // member with a long key, or nested 100 deep, is still just ignored.
  const std::string long_key(5000, 'k');
  const std::string line = with(long_key, "[0.25,0.5,1e-3]");
  const StateRecord r = parse_state_line(line);
  EXPECT_EQ(r.state.position_m.x(), 6778137.0);
  EXPECT_EQ(r.state.velocity_mps.y(), 7668.5);
  const std::string deep = std::string(100, '[') + "1" + std::string(100, ']');
  EXPECT_EQ(parse_state_line(with("extra", deep)).object_id, "90001");
}

TEST(StateJsonl, ObjectIdOfSixtyFourBytesIsAccepted) {
  const std::string id(64, 'x');
  EXPECT_EQ(parse_state_line(with("object_id", json(id).dump())).object_id, id);
}

TEST(StateJsonlReader, NumbersLinesAndGoesOnAfterBadOnes) {
  const std::string good1 = with("object_id", R"("1")");
  const std::string good2 = with("object_id", R"("2")");
  const std::string good3 = with("object_id", R"("3")");
  std::istringstream in(good1 + "\n" +                 // 1
                        "\n" +                         // 2 blank
                        "# a comment\n" +              // 3
                        "{bad json\n" +                // 4
                        good2 + "\r\n" +               // 5 (CRLF)
                        "   \t\n" +                    // 6 blank
                        without("object_id") + "\n" +  // 7
                        "   # indented comment\n" +    // 8
                        good3);                        // 9, no final newline
  StateJsonlReader reader(in);

  const auto expect_record = [&](std::size_t line, const std::string& id) {
    const auto item = reader.next();
    ASSERT_TRUE(item.has_value());
    EXPECT_EQ(item->line_number, line);
    ASSERT_TRUE(std::holds_alternative<StateRecord>(item->value)) << "line " << line;
    EXPECT_EQ(std::get<StateRecord>(item->value).object_id, id);
  };
  const auto expect_rejected = [&](std::size_t line, const std::string& reason,
                                   const std::string& field) {
    const auto item = reader.next();
    ASSERT_TRUE(item.has_value());
    EXPECT_EQ(item->line_number, line);
    ASSERT_TRUE(std::holds_alternative<StateJsonlReader::Rejected>(item->value)) << "line " << line;
    const auto& rejected = std::get<StateJsonlReader::Rejected>(item->value);
    EXPECT_EQ(rejected.line_number, line);
    EXPECT_EQ(rejected.error.reason(), reason);
    EXPECT_EQ(rejected.error.field(), field);
  };
  expect_record(1, "1");
  expect_rejected(4, "bad-json", "");
  expect_record(5, "2");
  expect_rejected(7, "missing-field", "object_id");
  expect_record(9, "3");
  EXPECT_FALSE(reader.next().has_value());
  EXPECT_FALSE(reader.next().has_value());
}

TEST(StateJsonlReader, EmptyInputHasNoItems) {
  std::istringstream in("");
  StateJsonlReader reader(in);
  EXPECT_FALSE(reader.next().has_value());
}

}  // namespace
}  // namespace argus::io
