// Label readers and the matching rule of the TLE-detection score (detection_score.hpp). The
// label lines are taken from the benchmark dataset of D. Shorten et al. (arXiv 2212.08662,
// repository dpshorten/TLE_observation_benchmark_dataset): CryoSat-2's IDS file cs2man.txt, its
// manoeuvres_CryoSat-2.yaml, and Fengyun-2F's lists.
#include "argus/maneuver/detection_score.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace argus::maneuver {
namespace {

constexpr double kDay = 86400.0;

// cs2man.txt, lines 1 and 2: a one-burn and a two-burn record (type 006: radial, along, cross).
constexpr const char* kCryoSatIds =
    "CRYO2 2010 105 17 47 2010 105 17 48     006 1 2010 105 17 47 34.000 06.0000000000000e+01 "
    "-7.5198384000000e-05 05.4942759419504e-03 06.5731134000000e-05 -1.2533064000000e+00 "
    "09.1571265699173e+01 01.0955189000000e+00 00.0000000000000e+00 00.0000000000000e+00 "
    "00.0000000000000e+00\n"
    "CRYO2 2010 123 17 55 2010 124 00 35     006 2 2010 123 17 56 05.000 01.2000000000000e+02 "
    "06.5371154400000e-09 -1.1612185775596e-02 02.7189757200000e-18 05.4475962000000e-05 "
    "-9.6768214796631e+01 02.2658131000000e-14 00.0000000000000e+00 00.0000000000000e+00 "
    "00.0000000000000e+00 2010 124 00 32 47.000 03.0000000000000e+02 01.6343265300000e-08 "
    "-2.8076256438533e-02 06.7339119000000e-18 05.4477551000000e-05 -9.3587521461777e+01 "
    "02.2446373000000e-14 00.0000000000000e+00 00.0000000000000e+00 00.0000000000000e+00\n";

TEST(LabelReaders, IdsRecordsGiveTaiStartsAndPerBurnDv) {
  std::istringstream in(kCryoSatIds);
  const auto records = read_ids_maneuver_file(in, "cs2man.txt");
  ASSERT_EQ(records.size(), 2u);
  // Day 105 of 2010 is April 15; 17:47 TAI is 17:46:26 UTC (TAI - UTC = 34 s in 2010).
  EXPECT_EQ(records[0].start.to_utc_iso(0), "2010-04-15T17:46:26Z");
  EXPECT_EQ(records[0].end.to_utc_iso(0), "2010-04-15T17:47:26Z");
  EXPECT_EQ(records[0].satellite, "CRYO2");
  EXPECT_EQ(records[0].type_code, 6);
  ASSERT_EQ(records[0].burns.size(), 1u);
  const IdsBurn& burn = records[0].burns[0];
  EXPECT_EQ(burn.median.to_utc_iso(0), "2010-04-15T17:47:00Z");
  EXPECT_DOUBLE_EQ(burn.duration_s, 60.0);
  EXPECT_DOUBLE_EQ(burn.dv_mps.y(), 5.4942759419504e-03);
  // The readme's acceleration unit, 1e-6 m/s^2, checked against dv / duration.
  EXPECT_NEAR(burn.acceleration_umps2.y() * 1e-6, burn.dv_mps.y() / burn.duration_s, 1e-9);
  // Two burns: the record's dv is the sum of both magnitudes.
  ASSERT_EQ(records[1].burns.size(), 2u);
  EXPECT_NEAR(records[1].dv_total_mps(), 1.1612185775596e-02 + 2.8076256438533e-02, 1e-9);
  EXPECT_EQ(records[1].burns[1].median.to_utc_iso(0), "2010-05-04T00:32:13Z");
  const auto labels = to_labels(records, "cs2man.txt");
  ASSERT_EQ(labels.size(), 2u);
  EXPECT_NEAR(*labels[0].dv_mps, burn.dv_mps.norm(), 1e-15);
  EXPECT_EQ(labels[1].origin, "cs2man.txt:2");
}

TEST(LabelReaders, ZeroBasedDaysGiveTheYamlListsDates) {
  // manoeuvres_CryoSat-2.yaml, derived from the same file, lists these two records as
  // 2010-04-16 17:47:00 and 2010-05-04 17:55:00 (TAI): day 105 counted from day 0 = January 1.
  std::istringstream in(kCryoSatIds);
  const auto records = read_ids_maneuver_file(in, "cs2man.txt", IdsDayCount::ZeroBased);
  ASSERT_EQ(records.size(), 2u);
  std::istringstream yaml("manoeuvre_timestamps:\n- 2010-04-16 17:47:00\n- 2010-05-04 17:55:00\n");
  const auto labels = read_maneuver_timestamps_yaml(yaml, LabelTimeScale::TaiAsPrinted, "cs2");
  ASSERT_EQ(labels.size(), 2u);
  EXPECT_EQ(records[0].start, labels[0].start);
  EXPECT_EQ(records[1].start, labels[1].start);
  EXPECT_EQ(records[1].burns[1].median.to_utc_iso(0), "2010-05-05T00:32:13Z");
  // The last day of a zero-based count is the next year's January 1.
  std::istringstream last_day("JASO2 2010 365 23 47 2010 365 23 48 007 0\n");
  const auto wrapped = read_ids_maneuver_file(last_day, "ja2man.txt", IdsDayCount::ZeroBased);
  ASSERT_EQ(wrapped.size(), 1u);
  EXPECT_EQ(wrapped[0].start.to_utc_iso(0), "2011-01-01T23:46:26Z");  // TAI - UTC = 34 s
  EXPECT_TRUE(wrapped[0].burns.empty());
  EXPECT_FALSE(to_labels(wrapped, "ja2man.txt")[0].dv_mps);  // no burns: dv unknown, counted
}

TEST(LabelReaders, IdsRecordWithMissingBurnFieldsThrows) {
  // The first record with its last field cut off: 25 fields where one burn needs 26.
  std::string line = std::string(kCryoSatIds).substr(0, std::string(kCryoSatIds).find('\n'));
  line.resize(line.rfind(' '));
  std::istringstream in(line + "\n");
  EXPECT_THROW(read_ids_maneuver_file(in, "cs2man.txt"), LabelFileError);
  std::istringstream bad_day("CRYO2 2010 366 17 47 2010 105 17 48 006 0\n");
  EXPECT_THROW(read_ids_maneuver_file(bad_day, "x"), LabelFileError);
}

// The fuzz target found a record with a negative duration read as a burn. A duration below
// zero or not finite, and a dv or acceleration that is not finite, refuse the record.
TEST(LabelReaders, IdsBurnWithANegativeOrNonFiniteValueThrows) {
  const std::string good = std::string(kCryoSatIds).substr(0, std::string(kCryoSatIds).find('\n'));
  // Fields 17 (duration) and 18 (the first dv component) of the first burn, 1-based.
  const auto with_field = [&](std::size_t field, const std::string& value) {
    std::istringstream tokens(good);
    std::vector<std::string> fields;
    for (std::string token; tokens >> token;) {
      fields.push_back(token);
    }
    fields.at(field - 1) = value;
    std::string line;
    for (const auto& f : fields) {
      line += (line.empty() ? "" : " ") + f;
    }
    return line + "\n";
  };
  std::istringstream control(with_field(17, "06.0000000000000e+01"));
  EXPECT_EQ(read_ids_maneuver_file(control, "x").size(), 1u);
  for (const auto& [field, value] : std::vector<std::pair<std::size_t, std::string>>{
           {17, "-1.7100000000000e+02"}, {17, "inf"}, {17, "nan"}, {18, "nan"}, {21, "-inf"}}) {
    std::istringstream in(with_field(field, value));
    EXPECT_THROW(read_ids_maneuver_file(in, "x"), LabelFileError) << field << " " << value;
  }
}

TEST(LabelReaders, YamlTimesFollowTheirSatellitesTimeScale) {
  // manoeuvres_CryoSat-2.yaml prints TAI readings.
  std::istringstream doris(
      "SATCAT number: 36508\nmanoeuvre_timestamps:\n- 2010-04-16 17:47:00\n"
      "- 2022-10-06 19:26:00\nname: CryoSat-2\n");
  const auto cryosat = read_maneuver_timestamps_yaml(doris, LabelTimeScale::TaiAsPrinted, "cs2");
  ASSERT_EQ(cryosat.size(), 2u);
  EXPECT_EQ(cryosat[0].start.to_utc_iso(0), "2010-04-16T17:46:26Z");  // TAI - UTC = 34 s
  EXPECT_EQ(cryosat[1].start.to_utc_iso(0), "2022-10-06T19:25:23Z");  // 37 s since 2017
  EXPECT_FALSE(cryosat[0].dv_mps);
  EXPECT_EQ(cryosat[0].origin, "cs2:3");
  // manoeuvres_Fengyun-2F.yaml prints China Standard Time (UTC+8) as if UTC.
  std::istringstream fengyun(
      "SATCAT number: 38049\nmanoeuvre_timestamps:\n"
      "- 2013-01-15 02:30:00\n");
  const auto fy =
      read_maneuver_timestamps_yaml(fengyun, LabelTimeScale::ChinaStandardTimeAsUtc, "fy");
  ASSERT_EQ(fy.size(), 1u);
  EXPECT_EQ(fy[0].start.to_utc_iso(0), "2013-01-14T18:30:00Z");
  std::istringstream broken("manoeuvre_timestamps:\n- 2013-01-15 2:30\n");
  EXPECT_THROW(read_maneuver_timestamps_yaml(broken, LabelTimeScale::Utc, "b"), LabelFileError);
}

TEST(LabelReaders, FengyunWindowsAgreeWithTheYamlList) {
  std::istringstream windows(
      "GEO-EW-STATION-KEEPING 2012-002A \"2013-01-15T02:30:00 CST\" \"2013-01-15T03:30:00 CST\"\n"
      "GEO-NS-STATION-KEEPING 2012-002A \"2013-03-04T22:30:00 CST\" \"2013-03-04T23:30:00 CST\"\n");
  const auto labels = read_fengyun_maneuver_file(windows, "manFY2F.txt.fy");
  ASSERT_EQ(labels.size(), 2u);
  EXPECT_EQ(labels[0].start.to_utc_iso(0), "2013-01-14T18:30:00Z");
  EXPECT_EQ(labels[1].start.to_utc_iso(0), "2013-03-04T14:30:00Z");
  EXPECT_FALSE(labels[1].dv_mps);
  std::istringstream utc_window("GEO-EW-STATION-KEEPING 2012-002A \"2013-01-15T02:30:00Z\"\n");
  EXPECT_THROW(read_fengyun_maneuver_file(utc_window, "f"), LabelFileError);
}

// Element sets once a day at noon, days 0..20 from 2015-01-01.
std::vector<astro::Epoch> daily_sets() {
  std::vector<astro::Epoch> epochs;
  const auto t0 = astro::Epoch::from_calendar(2015, 1, 1, 12, 0, 0.0);
  for (int day = 0; day <= 20; ++day) {
    epochs.push_back(t0.plus_seconds(day * kDay));
  }
  return epochs;
}

astro::Epoch day(double d) {
  return astro::Epoch::from_calendar(2015, 1, 1, 12, 0, 0.0).plus_seconds(d * kDay);
}

LabelledManeuver label(double d, std::optional<double> dv_mps) {
  return {day(d), dv_mps, "test"};
}

TEST(DetectionScore, MatchesTheLabelledGapPlusOrMinusOne) {
  // One label in gap 10 (day 10.5). The period is set by two more labels on days 2.5 and 18.5.
  const std::vector<LabelledManeuver> labels = {label(2.5, 0.1), label(10.5, 0.1),
                                                label(18.5, 0.1)};
  for (int first = 7; first <= 13; ++first) {
    const std::vector<ScoredDetection> detections = {{day(first), day(first + 1)}};
    const auto score = score_detections(daily_sets(), labels, detections);
    const bool within_one_gap = first >= 9 && first <= 11;
    EXPECT_EQ(score.label_matched[1], within_one_gap) << "detection on gap " << first;
    EXPECT_EQ(score.labels_of_detection[0],
              within_one_gap ? std::vector<std::size_t>{1} : std::vector<std::size_t>{})
        << "detection on gap " << first;
    EXPECT_EQ(score.false_alarms, within_one_gap ? 0u : 1u) << "detection on gap " << first;
    EXPECT_EQ(score.labels_counted, 3u);
    EXPECT_NEAR(score.recall, within_one_gap ? 1.0 / 3.0 : 0.0, 1e-12);
  }
  // A pair that skips sets (an outlier set between) spans its gaps: 6 -> 9 reaches gap 9.
  const auto spanning = score_detections(daily_sets(), labels, {{day(6), day(9)}});
  EXPECT_FALSE(spanning.label_matched[1]);  // gaps 6..8, the label's gap is 10
  const auto reaching = score_detections(daily_sets(), labels, {{day(6), day(10)}});
  EXPECT_TRUE(reaching.label_matched[1]);  // gaps 6..9
}

TEST(DetectionScore, SmallBurnsExcuseDetectionsButAreNotCounted) {
  // Day 10.5: a 0.005 m/s trim (below 0.02 m/s); day 14.5: a burn without dv (counted).
  const std::vector<LabelledManeuver> labels = {label(2.5, 0.5), label(10.5, 0.005),
                                                label(14.5, std::nullopt), label(18.5, 0.05)};
  const std::vector<ScoredDetection> detections = {
      {day(10), day(11)},  // near the trim: not a false alarm, not a hit
      {day(14), day(15)},  // the dv-less burn
      {day(5), day(6)},    // nothing near: a false alarm
  };
  const auto score = score_detections(daily_sets(), labels, detections);
  EXPECT_EQ(score.labels_in_period, 4u);
  EXPECT_EQ(score.labels_counted, 3u);
  EXPECT_EQ(score.labels_matched, 1u);
  EXPECT_NEAR(score.recall, 1.0 / 3.0, 1e-12);
  EXPECT_EQ(score.detections, 3u);
  EXPECT_EQ(score.detections_matched, 2u);
  EXPECT_EQ(score.false_alarms, 1u);
  EXPECT_EQ(score.detection_is_false_alarm, (std::vector<bool>{false, false, true}));
  // The period runs from the first label to the last: 16 days.
  EXPECT_NEAR(score.satellite_years, 16.0 / 365.25, 1e-9);
  EXPECT_NEAR(score.false_alarms_per_year, 365.25 / 16.0, 1e-6);
  EXPECT_EQ(score.element_sets, 16u);  // days 3..18
}

TEST(DetectionScore, OnlyThePeriodTheListCoversIsScored) {
  const std::vector<LabelledManeuver> labels = {label(5.5, 0.1), label(12.5, 0.1)};
  const std::vector<ScoredDetection> detections = {
      {day(1), day(2)},    // before the list begins: not scored
      {day(8), day(9)},    // inside, nothing near: a false alarm
      {day(17), day(18)},  // after the list ends: not scored
      {day(13), day(14)},  // after the list ends too, but it still finds the last label
  };
  const auto score = score_detections(daily_sets(), labels, detections);
  EXPECT_EQ(score.detections, 1u);
  EXPECT_EQ(score.false_alarms, 1u);
  EXPECT_EQ(score.labels_matched, 1u);
  EXPECT_TRUE(score.label_matched[1]);
  EXPECT_FALSE(score.detection_is_false_alarm[0]);
  EXPECT_TRUE(score.detection_is_false_alarm[1]);
  // Duplicated epochs (re-issued sets) do not shift the gaps.
  auto epochs = daily_sets();
  epochs.push_back(day(12));
  epochs.push_back(day(13));
  const auto with_duplicates = score_detections(epochs, labels, detections);
  EXPECT_EQ(with_duplicates.label_matched, score.label_matched);
  EXPECT_EQ(with_duplicates.false_alarms, 1u);
  EXPECT_THROW(score_detections({day(1)}, labels, detections), std::invalid_argument);
}

}  // namespace
}  // namespace argus::maneuver
