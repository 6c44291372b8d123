#pragma once
// Scoring maneuver detections on an element-set history against an operator's maneuver list,
// the way the TLE-detection literature does (D. Shorten et al., "Wide-scale Monitoring of
// Satellite Lifetimes: Pitfalls and a Benchmark Dataset", arXiv 2212.08662; their benchmark
// repository dpshorten/TLE_observation_benchmark_dataset holds the label files read here).
//
// The matching rule (issue 4): the element sets cut time into gaps; a labelled maneuver lies in
// one gap, and a detection (a pair of element sets the detector called a jump) spans the gaps
// between its two sets. The detection matches the maneuver when one of its gaps is the labelled
// gap or one of the two gaps beside it (a first TLE after a burn is often fitted across it, so
// the jump may show one set late; a set issued minutes after the burn may show none until the
// next). Recall counts the labels of at least min_dv_mps where the label gives dv (labels
// without dv all count); a detection near any label, however small the burn, is not a false
// alarm; only the period the operator's list covers is scored.
//
// Label readers (all times converted to instants; see shared/data/README.md for the traps):
//  * manoeuvres_*.yaml: "- YYYY-MM-DD HH:MM:SS" start minutes. The DORIS satellites' are the
//    operator's TAI as printed (34-37 s off UTC); Fengyun's are China Standard Time (UTC+8)
//    printed as if UTC. The caller says which (LabelTimeScale).
//  * *man.txt: the International DORIS Service maneuver files (format of
//    ids-doris.org/documents/BC/satellites/man.readme): satellite, start and end (year, day of
//    year, hour, minute, TAI), type code, number of burns, then 15 fields per burn: median epoch
//    (year, doy, hour, minute, second), duration [s], dv (3 components, m/s), acceleration
//    (3 components, 1e-6 m/s^2) and three further fields.
//  * manFY2F.txt.fy: type, designator, a one-hour window in CST; no dv.
#include <Eigen/Dense>
#include <cstddef>
#include <istream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "argus/astro/time.hpp"

namespace argus::maneuver {

// A label file line that cannot be read (the message names the file and line).
class LabelFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LabelledManeuver {
  astro::Epoch start;            // the maneuver's start, as an instant
  std::optional<double> dv_mps;  // total |dv| over its burns, when the label file gives it
  std::string origin;            // "name:line"
};

// How the times of a manoeuvres_*.yaml file were printed.
enum class LabelTimeScale {
  Utc,
  TaiAsPrinted,            // the DORIS satellites' lists: TAI readings
  ChinaStandardTimeAsUtc,  // Fengyun's: UTC+8 readings
};

std::vector<LabelledManeuver> read_maneuver_timestamps_yaml(std::istream& in, LabelTimeScale scale,
                                                            const std::string& name);

struct IdsBurn {
  astro::Epoch median;  // median epoch of the burn (TAI in the file)
  double duration_s = 0.0;
  Eigen::Vector3d dv_mps = Eigen::Vector3d::Zero();  // in the frame of the record's type code
  Eigen::Vector3d acceleration_umps2 = Eigen::Vector3d::Zero();  // 1e-6 m/s^2
};

struct IdsManeuverRecord {
  std::string satellite;  // "CRYO2", "JASO2", "SARAL"
  astro::Epoch start;     // TAI in the file, to the minute
  astro::Epoch end;
  int type_code = 0;  // 005 SPOT, 006 ENVISAT/CryoSat/Sentinel, 007 Jason: the dv frame
  std::vector<IdsBurn> burns;
  std::size_t line_number = 0;
  // Sum of the burns' |dv|.
  double dv_total_mps() const;
};

// How the file's day-of-year field counts. The readme says "day of year" (1 = January 1), but
// the CryoSat-2, Jason-2 and SARAL files of the benchmark read that way put every burn one day
// before the element sets show it (e.g. CryoSat-2 2010 "123 17 55", two lowering burns of
// 0.04 m/s: the sets of May 4 21:08 and May 5 00:27 UTC still show the old mean motion, the set
// of May 6 the new one), and the dataset's manoeuvres_*.yaml, derived from the same files,
// counts day 0 = January 1. ZeroBased reads them that way.
enum class IdsDayCount { OneBased, ZeroBased };

std::vector<IdsManeuverRecord> read_ids_maneuver_file(
    std::istream& in, const std::string& name, IdsDayCount day_count = IdsDayCount::OneBased);
// One label per record: its start, dv the sum of its burns' |dv| (unknown for a record that
// lists no burns).
std::vector<LabelledManeuver> to_labels(const std::vector<IdsManeuverRecord>& records,
                                        const std::string& name);
// The window starts of a Fengyun station-keeping file (CST -> UTC), dv unknown.
std::vector<LabelledManeuver> read_fengyun_maneuver_file(std::istream& in, const std::string& name);

// One detection: the two element-set epochs of the pair the detector called a jump.
struct ScoredDetection {
  astro::Epoch before;
  astro::Epoch after;
};

struct ScoreSettings {
  double min_dv_mps = 0.02;       // labels with a smaller dv are not counted in recall
  std::ptrdiff_t gap_margin = 1;  // gaps either side of the labelled gap that still match
};

struct DetectionScore {
  astro::Epoch period_start;  // the scored period: the label list's span within the sets'
  astro::Epoch period_end;
  double satellite_years = 0.0;        // its length / 365.25 days
  std::size_t element_sets = 0;        // distinct epochs within the period
  std::size_t labels_in_period = 0;    // every label within the period
  std::size_t labels_counted = 0;      // those recall counts (dv >= min, or dv unknown)
  std::size_t labels_matched = 0;      // counted labels that some detection matches
  std::size_t detections = 0;          // detections that end within the period
  std::size_t detections_matched = 0;  // of those, the ones that match some label
  std::size_t false_alarms = 0;        // detections - detections_matched
  double recall = 0.0;                 // labels_matched / labels_counted (0 when none)
  double false_alarms_per_year = 0.0;
  std::vector<bool> label_matched;             // per input label (false outside the period)
  std::vector<bool> detection_is_false_alarm;  // per input detection
  // Per input detection, the input labels it matches (any dv, in or out of the period), in
  // label order: what a detection's estimate is compared with.
  std::vector<std::vector<std::size_t>> labels_of_detection;
};

// `element_set_epochs`: the epochs of the history the detector saw (any order, duplicates
// allowed); `labels` and `detections` in any order. Throws std::invalid_argument when there are
// fewer than two distinct epochs.
DetectionScore score_detections(std::vector<astro::Epoch> element_set_epochs,
                                const std::vector<LabelledManeuver>& labels,
                                const std::vector<ScoredDetection>& detections,
                                const ScoreSettings& settings = {});

}  // namespace argus::maneuver
