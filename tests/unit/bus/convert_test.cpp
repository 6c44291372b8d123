// Record <-> IDL conversion without DDS: exact round trips, bounds refused on writing, and bad
// received samples turned into ConversionErrors.
#include "argus/bus/convert.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "argus/io/report_jsonl.hpp"
#include "bus_test_records.hpp"
#include "bus_test_support.hpp"

namespace argus::bus {
namespace {

using testing::make_event;
using testing::make_report;
using testing::make_state;

template <class Record>
Record record_of(const Converted<Record>& converted) {
  if (const auto* error = std::get_if<ConversionError>(&converted)) {
    ADD_FAILURE() << "conversion failed: " << error->reason << ": " << error->detail;
    return Record{};
  }
  return std::get<Record>(converted);
}

template <class Record>
ConversionError error_of(const Converted<Record>& converted) {
  if (const auto* error = std::get_if<ConversionError>(&converted)) {
    return *error;
  }
  ADD_FAILURE() << "expected a ConversionError, got a record";
  return {};
}

template <class Enum>
void set_raw_enum(Enum& field, std::int32_t raw) {
  static_assert(sizeof(Enum) == sizeof(raw));
  std::memcpy(&field, &raw, sizeof raw);
}

// A copy of a sample whose sequences may be re-pointed at test storage (the original points
// into its *Sample object).
struct MutableState {
  explicit MutableState(const io::StateRecord& record) : sample(record), wire(sample.get()) {}
  OrbitStateSample sample;
  argus_OrbitState wire;
};

TEST(BusConvert, LowerTriangleIsRowByRow) {
  astro::Matrix6d m;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      m(i, j) = 10.0 * std::max(i, j) + std::min(i, j);  // symmetric, (i,j) -> "ij" with i >= j
    }
  }
  const auto lower = lower_triangle(m);
  // (0,0), (1,0), (1,1), (2,0), (2,1), (2,2), ... (5,5), as DESIGN.md's JSON covariance.
  const double expected[21] = {0,  10, 11, 20, 21, 22, 30, 31, 32, 33, 40,
                               41, 42, 43, 44, 50, 51, 52, 53, 54, 55};
  for (std::size_t k = 0; k < 21; ++k) {
    EXPECT_EQ(lower[k], expected[k]) << k;
  }
  EXPECT_EQ(from_lower_triangle(lower.data()), m);
}

TEST(BusConvert, OrbitStateRoundTripIsBitExact) {
  for (int object = 0; object < 20; ++object) {
    for (int sequence = 0; sequence < 12; ++sequence) {
      const io::StateRecord original = make_state(object, sequence);
      const OrbitStateSample sample(original);
      testing::expect_same_state(original, record_of(to_record(sample.get())));
    }
  }
}

TEST(BusConvert, OrbitStateCarriesSpecialValuesAndExtremes) {
  io::StateRecord r = make_state(1, 0);
  r.state.position_m = {-0.0, std::numeric_limits<double>::denorm_min(),
                        std::numeric_limits<double>::max()};
  r.state.velocity_mps = {std::numeric_limits<double>::lowest(), 0.0, -1e-310};
  r.state.epoch = astro::Epoch::from_tai_ns(std::numeric_limits<std::int64_t>::min());
  r.od_sequence = std::numeric_limits<std::uint64_t>::max();
  r.object_id = std::string(64, 'x');  // exactly the bound
  r.source = std::string(128, 's');
  const OrbitStateSample sample(r);
  testing::expect_same_state(r, record_of(to_record(sample.get())));
  // Absent optionals are empty sequences.
  r.covariance.reset();
  r.drag_m2kg.reset();
  r.srp_m2kg.reset();
  const OrbitStateSample bare(r);
  EXPECT_EQ(bare.get().covariance._length, 0u);
  EXPECT_EQ(bare.get().drag_m2kg._length, 0u);
  EXPECT_EQ(bare.get().srp_m2kg._length, 0u);
  testing::expect_same_state(r, record_of(to_record(bare.get())));
}

TEST(BusConvert, OrbitStateEnumsMapOneToOne) {
  io::StateRecord r = make_state(0, 0);
  r.frame = astro::Frame::ITRF;
  r.epoch_scale = astro::TimeScale::GPS;
  const OrbitStateSample sample(r);
  EXPECT_EQ(sample.get().frame, argus_FRAME_ITRF);
  EXPECT_EQ(sample.get().epoch_scale, argus_SCALE_GPS);
  r.frame = astro::Frame::EME2000;
  r.epoch_scale = astro::TimeScale::TT;
  const OrbitStateSample other(r);
  EXPECT_EQ(other.get().frame, argus_FRAME_EME2000);
  EXPECT_EQ(other.get().epoch_scale, argus_SCALE_TT);
}

TEST(BusConvert, OverlongStringsAreRefusedBeforeWriting) {
  io::StateRecord r = make_state(0, 0);
  r.object_id = std::string(65, 'x');
  try {
    const OrbitStateSample sample(r);
    FAIL() << "a 65-byte object_id was accepted";
  } catch (const EncodeError& e) {
    EXPECT_EQ(e.reason(), "too-long");
    EXPECT_EQ(e.field(), "object_id");
    EXPECT_NE(std::string(e.what()).find("65"), std::string::npos);
  }
  r.object_id = "ok";
  r.source = std::string(129, 's');
  EXPECT_THROW(OrbitStateSample{r}, EncodeError);
  r.source = std::string("a\0b", 3);
  try {
    const OrbitStateSample sample(r);
    FAIL() << "a source with a NUL byte was accepted";
  } catch (const EncodeError& e) {
    EXPECT_EQ(e.reason(), "embedded-nul");
  }
  r.source.clear();
  r.object_id.clear();
  try {
    const OrbitStateSample sample(r);
    FAIL() << "an empty key was accepted";
  } catch (const EncodeError& e) {
    EXPECT_EQ(e.reason(), "missing-field");
  }
}

TEST(BusConvert, BadOrbitStatesBecomeConversionErrors) {
  const io::StateRecord good = make_state(3, 0);  // has a covariance and drag
  ASSERT_TRUE(good.covariance && good.drag_m2kg);
  {
    MutableState m(good);
    set_raw_enum(m.wire.frame, 17);
    const ConversionError e = error_of(to_record(m.wire));
    EXPECT_EQ(e.reason, "unknown-frame");
    EXPECT_EQ(e.object_id, good.object_id);
    EXPECT_NE(e.detail.find("17"), std::string::npos);
  }
  {
    MutableState m(good);
    set_raw_enum(m.wire.epoch_scale, -1);
    EXPECT_EQ(error_of(to_record(m.wire)).reason, "unknown-time-scale");
  }
  {
    MutableState m(good);
    m.wire.position_m[1] = std::nan("");
    const ConversionError e = error_of(to_record(m.wire));
    EXPECT_EQ(e.reason, "non-finite");
    EXPECT_NE(e.detail.find("position_m[1]"), std::string::npos);
  }
  {
    MutableState m(good);
    m.wire.velocity_mps[2] = -std::numeric_limits<double>::infinity();
    EXPECT_EQ(error_of(to_record(m.wire)).reason, "non-finite");
  }
  {
    MutableState m(good);
    m.wire.covariance._length = 20;
    EXPECT_EQ(error_of(to_record(m.wire)).reason, "bad-covariance");
  }
  {
    MutableState m(good);
    double covariance[21];
    std::memcpy(covariance, m.wire.covariance._buffer, sizeof covariance);
    covariance[9] = -1.0;  // (3,3)
    m.wire.covariance._buffer = covariance;
    const ConversionError e = error_of(to_record(m.wire));
    EXPECT_EQ(e.reason, "bad-covariance");
    EXPECT_NE(e.detail.find("diagonal 3"), std::string::npos);
  }
  {
    MutableState m(good);
    double covariance[21] = {};
    covariance[4] = std::nan("");
    m.wire.covariance._buffer = covariance;
    EXPECT_EQ(error_of(to_record(m.wire)).reason, "non-finite");
  }
  {
    MutableState m(good);
    double drag[2] = {0.01, 0.02};
    m.wire.drag_m2kg._buffer = drag;
    m.wire.drag_m2kg._length = 2;
    EXPECT_EQ(error_of(to_record(m.wire)).reason, "bad-sequence");
  }
  {
    MutableState m(good);
    m.wire.srp_m2kg._length = 1;
    m.wire.srp_m2kg._buffer = nullptr;
    EXPECT_EQ(error_of(to_record(m.wire)).reason, "bad-sequence");
  }
  {
    MutableState m(good);
    std::memset(m.wire.source, 'z', sizeof m.wire.source);  // no terminating NUL
    EXPECT_EQ(error_of(to_record(m.wire)).reason, "bad-string");
  }
  {
    MutableState m(good);
    m.wire.object_id[0] = '\0';
    EXPECT_EQ(error_of(to_record(m.wire)).reason, "missing-field");
  }
}

TEST(BusConvert, ManeuverReportRoundTripIsBitExact) {
  for (int index = 0; index < 8; ++index) {
    const io::ManeuverReport original = make_report(index);
    const ManeuverReportSample sample(original);
    bool used_json = false;
    const io::ManeuverReport back = record_of(to_record(sample.get(), &used_json));
    EXPECT_TRUE(used_json) << "report_json did not parse back: " << sample.get().report_json;
    testing::expect_same_report(original, back);
  }
}

TEST(BusConvert, ManeuverReportJsonIsTheFullReport) {
  const io::ManeuverReport original = make_report(1);
  const ManeuverReportSample sample(original);
  const nlohmann::json json = nlohmann::json::parse(sample.get().report_json);
  EXPECT_EQ(json.at("report_id"), original.report_id);
  EXPECT_EQ(json.at("model"), original.model);
  EXPECT_EQ(json.at("burns").size(), 2u);
  EXPECT_TRUE(json.contains("detection"));  // extension members travel too
  // The very line the store holds, bit for bit.
  EXPECT_EQ(std::string(sample.get().report_json), io::format_report_line(original));
}

TEST(BusConvert, ManeuverReportFallsBackToTypedFields) {
  const io::ManeuverReport original = make_report(2);
  const ManeuverReportSample sample(original);
  for (const char* json : {"", "{not json", "{\"report_id\": 5}"}) {
    argus_ManeuverReport wire = sample.get();
    std::string text = json;
    wire.report_json = text.data();
    bool used_json = true;
    io::ManeuverReport back = record_of(to_record(wire, &used_json));
    EXPECT_FALSE(used_json) << json;
    // Only what the JSON alone carries is missing.
    EXPECT_TRUE(back.fit.method.empty());
    EXPECT_TRUE(back.extensions.empty());
    EXPECT_FALSE(back.sigma.dv_total_mps.has_value());
    back.fit.method = original.fit.method;
    back.extensions = original.extensions;
    back.sigma = original.sigma;
    for (std::size_t b = 0; b < back.burns.size(); ++b) {
      EXPECT_FALSE(back.burns[b].sigma.dv_mps.has_value());
      back.burns[b].sigma.dv_mps = original.burns[b].sigma.dv_mps;
    }
    testing::expect_same_report(original, back);
  }
  argus_ManeuverReport wire = sample.get();
  wire.report_json = nullptr;
  EXPECT_TRUE(std::holds_alternative<io::ManeuverReport>(to_record(wire)));
}

TEST(BusConvert, ManeuverReportWithAnotherReportsJsonIsInconsistent) {
  const ManeuverReportSample first(make_report(0));
  const ManeuverReportSample second(make_report(1));
  argus_ManeuverReport wire = first.get();
  wire.report_json = second.get().report_json;
  EXPECT_EQ(error_of(to_record(wire)).reason, "inconsistent-report");
}

TEST(BusConvert, ManeuverReportBoundsAreRefusedBeforeWriting) {
  io::ManeuverReport r = make_report(1);
  r.burns.push_back(r.burns.front());
  try {
    const ManeuverReportSample sample(r);
    FAIL() << "three burns were accepted";
  } catch (const EncodeError& e) {
    EXPECT_EQ(e.reason(), "too-many");
    EXPECT_EQ(e.field(), "burns");
  }
  r = make_report(1);
  r.alternatives.resize(9);
  EXPECT_THROW(ManeuverReportSample{r}, EncodeError);
  r = make_report(1);
  r.model = std::string(33, 'm');
  EXPECT_THROW(ManeuverReportSample{r}, EncodeError);
  r = make_report(1);
  r.report_id.clear();
  EXPECT_THROW(ManeuverReportSample{r}, EncodeError);
}

TEST(BusConvert, BadManeuverReportsBecomeConversionErrors) {
  const io::ManeuverReport good = make_report(1);
  const ManeuverReportSample sample(good);
  {
    argus_ManeuverReport wire = sample.get();
    set_raw_enum(wire.post_frame, 9);
    const ConversionError e = error_of(to_record(wire));
    EXPECT_EQ(e.reason, "unknown-frame");
    EXPECT_EQ(e.object_id, good.object_id);
  }
  {
    argus_ManeuverReport wire = sample.get();
    wire.dv_total_mps = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(error_of(to_record(wire)).reason, "non-finite");
  }
  {
    argus_ManeuverReport wire = sample.get();
    argus_Burn burns[3] = {wire.burns._buffer[0], wire.burns._buffer[1], wire.burns._buffer[1]};
    wire.burns._buffer = burns;
    wire.burns._length = 3;
    EXPECT_EQ(error_of(to_record(wire)).reason, "bad-sequence");
  }
  {
    argus_ManeuverReport wire = sample.get();
    argus_Burn burns[2] = {wire.burns._buffer[0], wire.burns._buffer[1]};
    burns[1].sigma.dv_rtn_mps._length = 2;
    wire.burns._buffer = burns;
    EXPECT_EQ(error_of(to_record(wire)).reason, "bad-sequence");
  }
  {
    argus_ManeuverReport wire = sample.get();
    argus_Burn burns[2] = {wire.burns._buffer[0], wire.burns._buffer[1]};
    burns[0].dv_rtn_mps[1] = std::numeric_limits<double>::infinity();
    wire.burns._buffer = burns;
    const ConversionError e = error_of(to_record(wire));
    EXPECT_EQ(e.reason, "non-finite");
    EXPECT_NE(e.detail.find("burns[0].dv_rtn_mps[1]"), std::string::npos);
  }
  {
    argus_ManeuverReport wire = sample.get();
    wire.post_covariance._length = 6;
    EXPECT_EQ(error_of(to_record(wire)).reason, "bad-covariance");
  }
  {
    argus_ManeuverReport wire = sample.get();
    wire.report_id[0] = '\0';
    EXPECT_EQ(error_of(to_record(wire)).reason, "missing-field");
  }
}

TEST(BusConvert, TrackEventRoundTripIsExact) {
  for (int index = 0; index < 10; ++index) {
    const io::TrackEvent original = make_event(index);
    const TrackEventSample sample(original);
    testing::expect_same_event(original, record_of(to_record(sample.get())));
  }
}

TEST(BusConvert, TrackEventBoundsAndBadSamples) {
  io::TrackEvent e = make_event(0);
  e.source = std::string(257, 's');
  EXPECT_THROW(TrackEventSample{e}, EncodeError);
  e.source = std::string(256, 's');
  EXPECT_NO_THROW(TrackEventSample{e});
  e.reason = std::string(65, 'r');
  EXPECT_THROW(TrackEventSample{e}, EncodeError);

  const TrackEventSample sample(make_event(0));
  argus_TrackEvent wire = sample.get();
  std::int64_t epochs[2] = {1, 2};
  wire.epoch_tai_ns._buffer = epochs;
  wire.epoch_tai_ns._length = 2;
  EXPECT_EQ(error_of(to_record(wire)).reason, "bad-sequence");
  wire = sample.get();
  wire.detail = nullptr;  // an unset unbounded string reads as empty
  EXPECT_EQ(record_of(to_record(wire)).detail, "");
}

}  // namespace
}  // namespace argus::bus
