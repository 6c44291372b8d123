// Maneuver report and track event JSON Lines: round trips, extensions, rejections.
#include "argus/io/report_jsonl.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <sstream>
#include <string>

#include "argus/testing/same_bits.hpp"

namespace argus::io {
namespace {

using argus::testing::same_bits;
using astro::Epoch;
using nlohmann::json;

ManeuverReport sample_report() {
  ManeuverReport r;
  r.report_id = "90001-20260301T120000-impulsive-2";
  r.object_id = "90001";
  r.detected_before = Epoch::from_utc_iso("2026-03-01T12:00:00.000000Z");
  r.detected_after = Epoch::from_utc_iso("2026-03-01T18:00:00.250000Z");
  r.model = "impulsive-2";
  Burn impulse;
  impulse.start = Epoch::from_utc_iso("2026-03-01T13:10:11.123456Z");
  impulse.dv_rtn_mps = {0.01, -1.25, 0.003};
  impulse.sigma.start_s = 0.5;
  impulse.sigma.dv_rtn_mps = Eigen::Vector3d(0.001, 0.002, 0.003);
  impulse.sigma.dv_mps = 0.0021;
  Burn finite;
  finite.start = Epoch::from_utc_iso("2026-03-01T15:00:00Z");
  finite.duration_s = 600.0;
  finite.dv_rtn_mps = {0.0, 0.06, 0.0};
  finite.accel_mps2 = 1e-4;
  finite.sigma.duration_s = 2.0;
  finite.sigma.accel_mps2 = 1e-6;
  r.burns = {impulse, finite};
  r.dv_total_mps = 1.31;
  r.sigma.dv_total_mps = 0.0017;
  r.fit = {12345.6, 3.2, 7, "velocity-difference-at-epoch"};
  r.alternatives = {{"impulsive-1", 1.5, 40.2}, {"lowthrust-2", 1.29, 3.5}};
  r.post_state.frame = astro::Frame::EME2000;
  r.post_state.state.epoch = r.detected_after;
  r.post_state.state.position_m = {6778137.0, -12.5, 0.001};
  r.post_state.state.velocity_mps = {0.25, 7668.5, -3.0};
  astro::Matrix6d c = astro::Matrix6d::Identity() * 100.0;
  c(3, 0) = c(0, 3) = -0.5;
  r.post_state.covariance = c;
  r.confirmed = false;
  r.extensions = json::parse(
      R"({"detection":{"mahalanobis":1234.5,"threshold":16.8,"flags":[1,2.0,"x",null,true]},)"
      R"("reentry":{"predicted":"2026-03-05T00:00:00Z"},"z_note":"\u00fcn\u00efcode \u2713"})");
  return r;
}

void expect_same_report(const ManeuverReport& a, const ManeuverReport& b) {
  EXPECT_EQ(a.report_id, b.report_id);
  EXPECT_EQ(a.object_id, b.object_id);
  EXPECT_EQ(a.detected_before, b.detected_before);
  EXPECT_EQ(a.detected_after, b.detected_after);
  EXPECT_EQ(a.model, b.model);
  ASSERT_EQ(a.burns.size(), b.burns.size());
  for (std::size_t i = 0; i < a.burns.size(); ++i) {
    SCOPED_TRACE("burn " + std::to_string(i));
    const Burn& x = a.burns[i];
    const Burn& y = b.burns[i];
    EXPECT_EQ(x.start, y.start);
    EXPECT_TRUE(same_bits(x.duration_s, y.duration_s));
    EXPECT_TRUE(same_bits(x.dv_rtn_mps, y.dv_rtn_mps));
    EXPECT_TRUE(same_bits(x.accel_mps2, y.accel_mps2));
    EXPECT_TRUE(same_bits(x.sigma.start_s, y.sigma.start_s));
    EXPECT_TRUE(same_bits(x.sigma.duration_s, y.sigma.duration_s));
    EXPECT_TRUE(same_bits(x.sigma.accel_mps2, y.sigma.accel_mps2));
    EXPECT_TRUE(same_bits(x.sigma.dv_mps, y.sigma.dv_mps));
    ASSERT_EQ(x.sigma.dv_rtn_mps.has_value(), y.sigma.dv_rtn_mps.has_value());
    if (x.sigma.dv_rtn_mps) {
      EXPECT_TRUE(same_bits(*x.sigma.dv_rtn_mps, *y.sigma.dv_rtn_mps));
    }
  }
  EXPECT_TRUE(same_bits(a.dv_total_mps, b.dv_total_mps));
  EXPECT_TRUE(same_bits(a.sigma.dv_total_mps, b.sigma.dv_total_mps));
  EXPECT_TRUE(same_bits(a.fit.chi2_before, b.fit.chi2_before));
  EXPECT_TRUE(same_bits(a.fit.chi2_after, b.fit.chi2_after));
  EXPECT_EQ(a.fit.iterations, b.fit.iterations);
  EXPECT_EQ(a.fit.method, b.fit.method);
  ASSERT_EQ(a.alternatives.size(), b.alternatives.size());
  for (std::size_t i = 0; i < a.alternatives.size(); ++i) {
    EXPECT_EQ(a.alternatives[i].model, b.alternatives[i].model);
    EXPECT_TRUE(same_bits(a.alternatives[i].dv_total_mps, b.alternatives[i].dv_total_mps));
    EXPECT_TRUE(same_bits(a.alternatives[i].chi2, b.alternatives[i].chi2));
  }
  EXPECT_EQ(a.post_state.frame, b.post_state.frame);
  EXPECT_EQ(a.post_state.state.epoch, b.post_state.state.epoch);
  EXPECT_TRUE(same_bits(a.post_state.state.position_m, b.post_state.state.position_m));
  EXPECT_TRUE(same_bits(a.post_state.state.velocity_mps, b.post_state.state.velocity_mps));
  ASSERT_EQ(a.post_state.covariance.has_value(), b.post_state.covariance.has_value());
  if (a.post_state.covariance) {
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        EXPECT_TRUE(same_bits((*a.post_state.covariance)(i, j), (*b.post_state.covariance)(i, j)));
      }
    }
  }
  EXPECT_EQ(a.confirmed, b.confirmed);
  // Verbatim: the same members, values and spelling (2.0 stays a float, 1 an integer).
  EXPECT_EQ(a.extensions.dump(), b.extensions.dump());
}

TEST(ReportJsonl, LineRoundTripIsExact) {
  const ManeuverReport r = sample_report();
  const std::string line = format_report_line(r);
  SCOPED_TRACE(line);
  const ManeuverReport back = parse_report_line(line);
  expect_same_report(r, back);
  EXPECT_EQ(format_report_line(back), line);
}

TEST(ReportJsonl, RandomReportsRoundTripBitForBit) {
  std::mt19937_64 rng(31);
  const auto any = [&] {
    for (;;) {
      const double x = std::bit_cast<double>(rng());
      if (std::isfinite(x)) {
        return std::abs(x);
      }
    }
  };
  for (int n = 0; n < 300; ++n) {
    ManeuverReport r = sample_report();
    for (Burn& b : r.burns) {
      b.start = Epoch::from_tai_ns(static_cast<std::int64_t>(rng() % (1LL << 50)) * 1000);
      b.duration_s = any();
      b.dv_rtn_mps = {-any(), any(), any()};
    }
    r.dv_total_mps = any();
    r.sigma.dv_total_mps = any();
    r.fit.chi2_before = any();
    r.fit.chi2_after = any();
    r.alternatives[1].chi2 = any();
    r.post_state.state.position_m = {any(), -any(), any()};
    r.post_state.state.velocity_mps = {-any(), any(), any()};
    (*r.post_state.covariance)(4, 4) = any();
    (*r.post_state.covariance)(5, 1) = (*r.post_state.covariance)(1, 5) = -any();
    r.extensions["detection"]["mahalanobis"] = any();
    const std::string line = format_report_line(r);
    SCOPED_TRACE(line);
    expect_same_report(r, parse_report_line(line));
  }
}

TEST(ReportJsonl, LineHasTheContractShape) {
  const ManeuverReport r = sample_report();
  const json j = json::parse(format_report_line(r));
  EXPECT_EQ(j["detected_between"],
            json::array({"2026-03-01T12:00:00.000000Z", "2026-03-01T18:00:00.250000Z"}));
  ASSERT_EQ(j["burns"].size(), 2u);
  EXPECT_EQ(j["burns"][0]["start"], "2026-03-01T13:10:11.123456Z");
  EXPECT_TRUE(j["burns"][0]["accel_mps2"].is_null());
  EXPECT_EQ(j["burns"][0]["sigma"],
            json::parse(R"({"start_s":0.5,"dv_rtn_mps":[0.001,0.002,0.003],"dv_mps":0.0021})"));
  EXPECT_EQ(j["burns"][1]["accel_mps2"].get<double>(), 1e-4);
  EXPECT_EQ(j["burns"][1]["sigma"], json::parse(R"({"duration_s":2.0,"accel_mps2":1e-6})"));
  EXPECT_EQ(j["sigma"], json::parse(R"({"dv_total_mps":0.0017})"));
  EXPECT_EQ(j["fit"]["iterations"], 7);
  EXPECT_EQ(j["fit"]["method"], "velocity-difference-at-epoch");
  EXPECT_EQ(j["alternatives"][1]["model"], "lowthrust-2");
  // post_state in km and km/s, covariance in km^2...: 100 m^2 = 1e-4 km^2, -0.5 m^2/s at (3,0),
  // which is element 6 of the lower triangle.
  EXPECT_EQ(j["post_state"]["frame"], "EME2000");
  EXPECT_EQ(j["post_state"]["position_km"], json::parse("[6778.137,-0.0125,0.000001]"));
  EXPECT_EQ(j["post_state"]["velocity_kms"], json::parse("[0.00025,7.6685,-0.003]"));
  EXPECT_EQ(j["post_state"]["covariance"][0].get<double>(), 1e-4);
  EXPECT_EQ(j["post_state"]["covariance"][6].get<double>(), -5e-7);
  EXPECT_FALSE(j["post_state"].contains("object_id"));
  EXPECT_EQ(j["confirmed"], false);
  // Extensions sit at the top level, not under a member of their own.
  EXPECT_FALSE(j.contains("extensions"));
  EXPECT_EQ(j["detection"]["threshold"].get<double>(), 16.8);
  EXPECT_EQ(j["z_note"], "\u00fcn\u00efcode \u2713");
}

const char* const kDesignExample =
    R"({"report_id":"r1","object_id":"90001",)"
    R"("detected_between":["2026-03-01T12:00:00.000000Z","2026-03-01T18:00:00.000000Z"],)"
    R"("model":"impulsive-1",)"
    R"("burns":[{"start":"2026-03-01T14:00:00.000000Z","duration_s":0.0,)"
    R"("dv_rtn_mps":[0.1,1.2,-0.05],"accel_mps2":null,"sigma":{},"note":"ignored"}],)"
    R"("dv_total_mps":1.2051,"fit":{"chi2_before":5000.5,"chi2_after":4.25,"iterations":12},)"
    R"("alternatives":[{"model":"lowthrust-1","dv_total_mps":1.3,"chi2":9.5}],)"
    R"("post_state":{"epoch":"2026-03-01T18:00:00.000000Z","frame":"GCRF",)"
    R"("position_km":[7000.0,-0.5,12.25],"velocity_kms":[0.001,7.5,-0.25],"extra":1},)"
    R"("reentry":{"perigee_km":110.0},"detection":{"statistic":[1.0,2]}})";

TEST(ReportJsonl, ReadsTheDesignExample) {
  const ManeuverReport r = parse_report_line(kDesignExample);
  EXPECT_EQ(r.report_id, "r1");
  EXPECT_EQ(r.detected_after.seconds_since(r.detected_before), 6.0 * 3600.0);
  EXPECT_EQ(r.model, "impulsive-1");
  ASSERT_EQ(r.burns.size(), 1u);
  EXPECT_EQ(r.burns[0].start.seconds_since(r.detected_before), 2.0 * 3600.0);
  EXPECT_EQ(r.burns[0].dv_rtn_mps, Eigen::Vector3d(0.1, 1.2, -0.05));
  EXPECT_FALSE(r.burns[0].accel_mps2.has_value());
  EXPECT_FALSE(r.burns[0].sigma.start_s.has_value());
  EXPECT_FALSE(r.burns[0].sigma.dv_rtn_mps.has_value());
  EXPECT_EQ(r.dv_total_mps, 1.2051);
  EXPECT_FALSE(r.sigma.dv_total_mps.has_value());
  EXPECT_FALSE(json::parse(format_report_line(r)).contains("sigma")) << "written only when known";
  EXPECT_EQ(r.fit.chi2_before, 5000.5);
  EXPECT_EQ(r.fit.iterations, 12);
  EXPECT_EQ(r.fit.method, "");
  ASSERT_EQ(r.alternatives.size(), 1u);
  EXPECT_EQ(r.alternatives[0].chi2, 9.5);
  EXPECT_EQ(r.post_state.state.position_m, Eigen::Vector3d(7000000.0, -500.0, 12250.0));
  EXPECT_EQ(r.post_state.state.velocity_mps, Eigen::Vector3d(1.0, 7500.0, -250.0));
  EXPECT_FALSE(r.post_state.covariance.has_value());
  EXPECT_TRUE(r.confirmed);  // absent: confirmed
  // Unknown top-level members are extensions, verbatim; unknown nested ones are dropped.
  EXPECT_EQ(r.extensions.dump(),
            R"({"detection":{"statistic":[1.0,2]},"reentry":{"perigee_km":110.0}})");
  const std::string written = format_report_line(r);
  EXPECT_NE(written.find(R"("detection":{"statistic":[1.0,2]})"), std::string::npos) << written;
  EXPECT_EQ(written.find("ignored"), std::string::npos);
  EXPECT_EQ(written.find("extra"), std::string::npos);
}

TEST(ReportJsonl, ExtensionsNamedLikeModelledMembersAreNotDuplicated) {
  ManeuverReport r = sample_report();
  r.extensions["model"] = "shadow";
  const std::string line = format_report_line(r);
  EXPECT_EQ(line.find("shadow"), std::string::npos);
  EXPECT_EQ(parse_report_line(line).model, "impulsive-2");
}

TEST(ReportJsonl, DomRoundTrip) {
  const ManeuverReport r = sample_report();
  const ManeuverReport back = report_from_json(json::parse(report_to_json(r).dump()));
  // The hand values of sample_report() are short decimals, which the DOM carries exactly.
  expect_same_report(r, back);
  EXPECT_EQ(report_to_json(r), json::parse(format_report_line(r)));
}

struct Rejection {
  std::function<void(json&)> change;
  std::string reason;
  std::string field;
  std::string in_message;
};

class ReportRejection : public ::testing::TestWithParam<Rejection> {};

// 12345.678 in a changed report is replaced by the text 1e999 (which a DOM cannot hold).
constexpr const char* kMarker = "12345.678";

TEST_P(ReportRejection, NamesReasonFieldAndValue) {
  const Rejection& expected = GetParam();
  json j = json::parse(kDesignExample);
  expected.change(j);
  std::string line = j.dump();
  if (const auto at = line.find(kMarker); at != std::string::npos) {
    line.replace(at, std::string(kMarker).size(), "1e999");
  }
  SCOPED_TRACE(line);
  try {
    parse_report_line(line);
    FAIL() << "accepted";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.reason(), expected.reason) << e.what();
    EXPECT_EQ(e.field(), expected.field) << e.what();
    const std::string message = e.what();
    EXPECT_NE(message.find(expected.in_message), std::string::npos) << message;
  }
}

INSTANTIATE_TEST_SUITE_P(
    EveryReason, ReportRejection,
    ::testing::Values(
        Rejection{[](json& j) { j.erase("report_id"); }, "missing-field", "report_id", "absent"},
        Rejection{[](json& j) { j["report_id"] = ""; }, "bad-value", "report_id", "got 0"},
        Rejection{[](json& j) { j["object_id"] = std::string(65, 'x'); }, "object-id-too-long",
                  "object_id", "65 bytes"},
        Rejection{[](json& j) { j["object_id"] = ""; }, "empty-object-id", "object_id", "empty"},
        Rejection{[](json& j) { j["detected_between"].erase(1); }, "bad-value", "detected_between",
                  "1 elements"},
        Rejection{[](json& j) { std::swap(j["detected_between"][0], j["detected_between"][1]); },
                  "bad-value", "detected_between", "precedes"},
        Rejection{[](json& j) { j["detected_between"][0] = 1; }, "wrong-type",
                  "detected_between[0]", "number"},
        Rejection{[](json& j) { j["detected_between"][1] = "2026-02-30T00:00:00Z"; }, "bad-epoch",
                  "detected_between[1]", "2026-02-30"},
        Rejection{[](json& j) { j["model"] = "impulsive-3"; }, "bad-value", "model",
                  "\"impulsive-3\""},
        Rejection{[](json& j) { j["burns"] = json::array(); }, "bad-value", "burns", "got 0"},
        Rejection{[](json& j) {
                    j["burns"] = json::array({j["burns"][0], j["burns"][0], j["burns"][0]});
                  },
                  "bad-value", "burns", "got 3"},
        Rejection{[](json& j) { j["burns"][0] = 5; }, "wrong-type", "burns[0]", "number"},
        Rejection{[](json& j) {
                    j["burns"].push_back(j["burns"][0]);
                    j["burns"][1]["start"] = "soon";
                  },
                  "bad-epoch", "burns[1].start", "soon"},
        Rejection{[](json& j) { j["burns"][0].erase("dv_rtn_mps"); }, "missing-field",
                  "burns[0].dv_rtn_mps", "absent"},
        Rejection{[](json& j) { j["burns"][0]["duration_s"] = -1.5; }, "bad-value",
                  "burns[0].duration_s", "-1.5"},
        Rejection{[](json& j) { j["burns"][0]["accel_mps2"] = "fast"; }, "wrong-type",
                  "burns[0].accel_mps2", "string"},
        Rejection{[](json& j) {
                    j["burns"][0]["sigma"]["dv_rtn_mps"] = {0.0, -1.0, 0.0};
                  },
                  "bad-value", "burns[0].sigma.dv_rtn_mps[1]", "-1.0"},
        Rejection{[](json& j) { j["burns"][0]["sigma"]["dv_mps"] = -0.5; }, "bad-value",
                  "burns[0].sigma.dv_mps", "-0.5"},
        Rejection{[](json& j) { j["burns"][0]["sigma"] = json::array(); }, "wrong-type",
                  "burns[0].sigma", "array"},
        Rejection{[](json& j) { j["burns"][0]["dv_rtn_mps"][2] = 12345.678; }, "non-finite",
                  "burns[0].dv_rtn_mps[2]", "1e999"},
        Rejection{[](json& j) { j["dv_total_mps"] = -1; }, "bad-value", "dv_total_mps", "-1"},
        Rejection{[](json& j) { j["sigma"]["dv_total_mps"] = -0.25; }, "bad-value",
                  "sigma.dv_total_mps", "-0.25"},
        Rejection{[](json& j) { j["sigma"] = 0.1; }, "wrong-type", "sigma", "number"},
        Rejection{[](json& j) { j["fit"]["iterations"] = 2.5; }, "wrong-type", "fit.iterations",
                  "2.5"},
        Rejection{[](json& j) { j["fit"].erase("chi2_after"); }, "missing-field", "fit.chi2_after",
                  "absent"},
        Rejection{[](json& j) { j.erase("alternatives"); }, "missing-field", "alternatives",
                  "absent"},
        Rejection{[](json& j) { j["alternatives"][0]["model"] = "x"; }, "bad-value",
                  "alternatives[0].model", "\"x\""},
        Rejection{[](json& j) { j["post_state"]["frame"] = "ECEF"; }, "unknown-frame",
                  "post_state.frame", "\"ECEF\""},
        Rejection{[](json& j) { j["post_state"].erase("epoch"); }, "missing-field",
                  "post_state.epoch", "absent"},
        Rejection{[](json& j) { j["post_state"]["position_km"][0] = 12345.678; }, "non-finite",
                  "post_state.position_km[0]", "1e999"},
        Rejection{[](json& j) {
                    j["post_state"]["covariance"] = json::array({1, 2});
                  },
                  "bad-covariance", "post_state.covariance", "got 2"},
        Rejection{[](json& j) { j["post_state"] = "GCRF"; }, "wrong-type", "post_state", "string"},
        Rejection{[](json& j) { j["confirmed"] = "yes"; }, "wrong-type", "confirmed", "string"},
        Rejection{[](json& j) { j = json::array(); }, "wrong-type", "", "array"}));

TEST(ReportJsonl, BadJsonGivesTheBytePosition) {
  try {
    parse_report_line(R"({"report_id": "r1", "object_id": NaN})");
    FAIL() << "accepted";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.reason(), "bad-json");
    // 1-based: the 34th byte is the 'N' of NaN.
    EXPECT_NE(std::string(e.what()).find("byte 34"), std::string::npos) << e.what();
  }
}

TEST(TrackEventJsonl, RoundTrips) {
  TrackEvent e;
  e.object_id = "90001";
  e.epoch = Epoch::from_utc_iso("2026-03-01T12:00:00.654321Z");
  e.kind = "rejected";
  e.reason = "non-finite";
  e.detail = "non-finite: position_km[0]: 1e999 is not a finite double";
  e.source = "states.jsonl:17";
  const std::string line = format_event_line(e);
  EXPECT_EQ(line,
            R"({"object_id":"90001","epoch":"2026-03-01T12:00:00.654321Z","kind":"rejected",)"
            R"("reason":"non-finite","detail":"non-finite: position_km[0]: 1e999 is not a finite )"
            R"(double","source":"states.jsonl:17"})");
  for (const TrackEvent& back : {parse_event_line(line), event_from_json(event_to_json(e))}) {
    EXPECT_EQ(back.object_id, e.object_id);
    EXPECT_EQ(back.epoch, e.epoch);
    EXPECT_EQ(back.kind, e.kind);
    EXPECT_EQ(back.reason, e.reason);
    EXPECT_EQ(back.detail, e.detail);
    EXPECT_EQ(back.source, e.source);
  }
}

TEST(TrackEventJsonl, EpochAndObjectMayBeUnknown) {
  TrackEvent e;
  e.kind = "rejected";
  e.reason = "bad-json";
  const std::string line = format_event_line(e);
  EXPECT_EQ(line.find("epoch"), std::string::npos);
  EXPECT_FALSE(event_to_json(e).contains("epoch"));
  const TrackEvent back = parse_event_line(line);
  EXPECT_EQ(back.object_id, "");
  EXPECT_FALSE(back.epoch.has_value());
  EXPECT_EQ(back.reason, "bad-json");
}

TEST(TrackEventJsonl, Rejections) {
  const auto reason_of = [](const std::string& line) {
    try {
      parse_event_line(line);
    } catch (const ParseError& e) {
      return e.reason() + " " + e.field();
    }
    return std::string("accepted");
  };
  EXPECT_EQ(reason_of(R"({"object_id":"1"})"), "missing-field kind");
  EXPECT_EQ(reason_of(R"({"kind":"lost"})"), "missing-field object_id");
  EXPECT_EQ(reason_of(R"({"object_id":"1","kind":""})"), "bad-value kind");
  EXPECT_EQ(reason_of(R"({"object_id":"1","kind":"lost","epoch":"x"})"), "bad-epoch epoch");
  EXPECT_EQ(reason_of(R"({"object_id":")" + std::string(65, 'x') + R"(","kind":"lost"})"),
            "object-id-too-long object_id");
  EXPECT_EQ(reason_of(R"({"object_id":"1","kind":"lost","detail":3})"), "wrong-type detail");
  EXPECT_EQ(reason_of(R"({"object_id":"1","kind":"lost"} trailing)"), "bad-json ");
  EXPECT_EQ(reason_of(R"({"object_id":"1","kind":"lost"})"), "accepted");
}

}  // namespace
}  // namespace argus::io
