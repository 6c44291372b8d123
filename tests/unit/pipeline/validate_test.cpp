#include "argus/pipeline/validate.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>

namespace argus::pipeline {
namespace {

io::StateRecord good_record() {
  io::StateRecord r;
  r.object_id = "90001";
  r.state = {astro::Epoch::from_tai_ns(0), {7000e3, 0.0, 0.0}, {0.0, 7546.0, 0.0}};
  return r;
}

TEST(ValidateState, AcceptsAPlausibleOd) {
  EXPECT_FALSE(validate_state(good_record()));
}

TEST(ValidateState, RejectsEpochsWithoutAUtcDate) {
  // The hostile producer test (tests/integration/durability_test.cpp) found an argusd that died
  // committing the event of such an OD: the store writes epochs as UTC, which starts in 1960.
  for (const std::int64_t tai_ns :
       {std::numeric_limits<std::int64_t>::max(), std::numeric_limits<std::int64_t>::min(),
        std::int64_t{-1'400'000'000} * 1'000'000'000}) {  // ~1955
    auto r = good_record();
    r.state.epoch = astro::Epoch::from_tai_ns(tai_ns);
    EXPECT_FALSE(has_utc_date(r.state.epoch)) << tai_ns;
    const auto rejection = validate_state(r);
    ASSERT_TRUE(rejection) << tai_ns;
    EXPECT_EQ(rejection->reason, "bad-epoch");
    EXPECT_NE(rejection->detail.find(std::to_string(tai_ns)), std::string::npos);
  }
  EXPECT_TRUE(has_utc_date(astro::Epoch::from_utc_iso("1960-01-01T00:00:00Z")));
}

TEST(ValidateState, RejectsNonFinitePositionAndVelocity) {
  auto r = good_record();
  r.state.position_m.y() = std::numeric_limits<double>::quiet_NaN();
  auto rejection = validate_state(r);
  ASSERT_TRUE(rejection);
  EXPECT_EQ(rejection->reason, "non-finite");
  EXPECT_NE(rejection->detail.find("position_m"), std::string::npos);

  r = good_record();
  r.state.velocity_mps.z() = std::numeric_limits<double>::infinity();
  rejection = validate_state(r);
  ASSERT_TRUE(rejection);
  EXPECT_EQ(rejection->reason, "non-finite");
  EXPECT_NE(rejection->detail.find("velocity_mps"), std::string::npos);
}

TEST(ValidateState, RejectsStatesInsideTheEarthOrTooFast) {
  auto r = good_record();
  r.state.position_m = {6000.0, 0.0, 0.0};  // metres, as if km were sent: 6 km from the centre
  auto rejection = validate_state(r);
  ASSERT_TRUE(rejection);
  EXPECT_EQ(rejection->reason, "implausible-state");

  r = good_record();
  r.state.velocity_mps = {0.0, 7546e3, 0.0};  // km/s read as m/s twice over
  rejection = validate_state(r);
  ASSERT_TRUE(rejection);
  EXPECT_EQ(rejection->reason, "implausible-state");
}

TEST(ValidateState, RejectsBadIdsCoefficientsAndCovariances) {
  auto r = good_record();
  r.object_id.clear();
  EXPECT_EQ(validate_state(r)->reason, "empty-object-id");

  r = good_record();
  r.object_id = std::string(65, 'x');
  EXPECT_EQ(validate_state(r)->reason, "object-id-too-long");

  r = good_record();
  r.drag_m2kg = -0.01;
  EXPECT_EQ(validate_state(r)->reason, "bad-value");

  r = good_record();
  astro::Matrix6d c = astro::Matrix6d::Identity();
  c(3, 3) = -1.0;
  r.covariance = c;
  EXPECT_EQ(validate_state(r)->reason, "bad-covariance");
}

}  // namespace
}  // namespace argus::pipeline
