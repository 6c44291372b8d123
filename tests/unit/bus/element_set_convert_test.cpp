// ElementSet (TLE / SGP4 OMM on DDS) <-> io::Tle without DDS: an exact round trip of every TLE
// field, and received samples outside SGP4's domain or inconsistent with themselves refused
// with their reason codes (convert.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "argus/bus/convert.hpp"
#include "argus/io/tle.hpp"

namespace argus::bus {
namespace {

// The ISS element set of Vallado's SGP4 verification set (SGP4-VER.TLE, "Revisiting
// Spacetrack Report #3", AIAA 2006-6753), catalog 25544, with a name line.
io::Tle iss_tle() {
  return io::parse_tle("ISS (ZARYA)",
                       "1 25544U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 0  2927",
                       "2 25544  51.6416 247.4627 0006703 130.5360 325.0288 15.72125391563537");
}

ElementSetRecord record_of(const Converted<ElementSetRecord>& converted) {
  if (const auto* error = std::get_if<ConversionError>(&converted)) {
    ADD_FAILURE() << "conversion failed: " << error->reason << ": " << error->detail;
    return {};
  }
  return std::get<ElementSetRecord>(converted);
}

std::string reason_of(const argus_ElementSet& wire) {
  const auto converted = to_record(wire);
  if (const auto* error = std::get_if<ConversionError>(&converted)) {
    EXPECT_EQ(error->object_id, "25544");
    return error->reason;
  }
  return "accepted";
}

TEST(ElementSetConvert, RoundTripKeepsEveryFieldExactly) {
  const ElementSetRecord sent{iss_tle(), "space-track", 42};
  const ElementSetSample sample(sent);
  EXPECT_STREQ(sample.get().object_id, "25544");
  EXPECT_EQ(sample.get().epoch_tai_ns, sent.tle.epoch().tai_ns());
  const ElementSetRecord got = record_of(to_record(sample.get()));
  const io::Tle& a = sent.tle;
  const io::Tle& b = got.tle;
  EXPECT_EQ(b.name, "ISS (ZARYA)");
  EXPECT_EQ(b.catalog_number, 25544U);
  EXPECT_EQ(b.classification, 'U');
  EXPECT_EQ(b.international_designator, a.international_designator);
  EXPECT_EQ(b.epoch_year, 2008);
  // Bit-exact: the subscriber's SGP4 must start from the producer's numbers.
  EXPECT_EQ(b.epoch_day_of_year, a.epoch_day_of_year);
  EXPECT_EQ(b.mean_motion_dot_revpd2, a.mean_motion_dot_revpd2);
  EXPECT_EQ(b.mean_motion_ddot_revpd3, a.mean_motion_ddot_revpd3);
  EXPECT_EQ(b.bstar_per_earth_radii, a.bstar_per_earth_radii);
  EXPECT_EQ(b.ephemeris_type, a.ephemeris_type);
  EXPECT_EQ(b.element_set_number, 292);
  EXPECT_EQ(b.inclination_deg, a.inclination_deg);
  EXPECT_EQ(b.raan_deg, a.raan_deg);
  EXPECT_EQ(b.eccentricity, a.eccentricity);
  EXPECT_EQ(b.arg_perigee_deg, a.arg_perigee_deg);
  EXPECT_EQ(b.mean_anomaly_deg, a.mean_anomaly_deg);
  EXPECT_EQ(b.mean_motion_revpd, a.mean_motion_revpd);
  EXPECT_EQ(b.revolution_number, 56353);
  EXPECT_EQ(got.source, "space-track");
  EXPECT_EQ(got.od_sequence, 42U);
  EXPECT_EQ(b.epoch(), a.epoch());
}

// The reason a received copy of `sample`, changed by `mutate`, is refused with.
template <class Mutate>
std::string reason_after(const ElementSetSample& sample, Mutate mutate) {
  argus_ElementSet wire = sample.get();
  mutate(wire);
  return reason_of(wire);
}

TEST(ElementSetConvert, SamplesOutsideSgp4sDomainAreRefused) {
  const ElementSetSample s(ElementSetRecord{iss_tle(), "", 0});
  using W = argus_ElementSet;
  EXPECT_EQ(reason_after(s, [](W& w) { w.eccentricity = 1.2; }), "bad-elements");
  EXPECT_EQ(reason_after(s, [](W& w) { w.eccentricity = -1e-9; }), "bad-elements");
  EXPECT_EQ(reason_after(s, [](W& w) { w.mean_motion_revpd = 0.0; }), "bad-elements");
  EXPECT_EQ(reason_after(s, [](W& w) { w.inclination_deg = 181.0; }), "bad-elements");
  EXPECT_EQ(reason_after(s, [](W& w) { w.classification = 'X'; }), "bad-elements");
  EXPECT_EQ(reason_after(s, [](W& w) { w.epoch_day_of_year = 0.5; }), "bad-elements");
  EXPECT_EQ(reason_after(s, [](W& w) { w.epoch_year = 1900; }), "bad-elements");
  EXPECT_EQ(
      reason_after(
          s, [](W& w) { w.bstar_per_earth_radii = std::numeric_limits<double>::quiet_NaN(); }),
      "non-finite");
  EXPECT_EQ(reason_after(s, [](W& w) { w.raan_deg = std::numeric_limits<double>::infinity(); }),
            "non-finite");
}

TEST(ElementSetConvert, InconsistentSamplesAreRefused) {
  const ElementSetSample s(ElementSetRecord{iss_tle(), "", 0});
  using W = argus_ElementSet;
  // The key says 25544.
  EXPECT_EQ(reason_after(s, [](W& w) { w.catalog_number = 25545; }), "inconsistent-element-set");
  // 2 ms off the TLE's own epoch; 0.5 ms is within the tolerance (TLE epochs print to 0.86 ms).
  EXPECT_EQ(reason_after(s, [](W& w) { w.epoch_tai_ns += 2'000'000; }), "inconsistent-element-set");
  EXPECT_EQ(reason_after(s, [](W& w) { w.epoch_tai_ns += 500'000; }), "accepted");
  argus_ElementSet w = s.get();
  w.object_id[0] = '\0';
  const auto converted = to_record(w);
  ASSERT_TRUE(std::holds_alternative<ConversionError>(converted));
  EXPECT_EQ(std::get<ConversionError>(converted).reason, "missing-field");
}

}  // namespace
}  // namespace argus::bus
