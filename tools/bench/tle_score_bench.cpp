// TLE maneuver detection scored against operators' maneuver lists (issue 4), on the full
// histories of the benchmark dataset of D. Shorten et al., "Wide-scale Monitoring of Satellite
// Lifetimes: Pitfalls and a Benchmark Dataset" (arXiv 2212.08662; repository
// dpshorten/TLE_observation_benchmark_dataset), kept in shared/data/tle-maneuvers/.
//
// Runs the pipeline's TLE path (CatalogPipeline::ingest_tle, the code argusd and `argus detect`
// run) over each history and scores its reports with maneuver::score_detections; beside it, the
// naive baseline of the literature: a jump in mean semi-major axis above one robust threshold
// (k times the satellite's own 1.4826 MAD of |da|, one k for all four satellites, chosen as the
// smallest k whose pooled false alarms are <= 1 per satellite-year).
//
// Then (issue 5) the estimated dv against the operators' for the three IDS satellites: labels and
// reports that the matching rule connects form windows; per window of operator dv >= 0.1 m/s,
// the relative error of the reports' summed dv, and its distribution per satellite and pooled
// (--list also prints every window).
//
// Columns: ODs = element sets in the scored period, years = its length, labels = maneuvers
// recall counts, detect = detections scored, found = counted labels some detection matches,
// det-ok = detections near some label (any size), FA = the others.
//
// Usage: tle_score_bench [DATA_DIR] [--config PIPELINE.yaml] [--list SATELLITE]
//                        [--label-shift-days D]
//   DATA_DIR defaults to ../shared/data/tle-maneuvers next to the source tree.
//   --list prints every label and detection of one satellite with its verdict.
#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "argus/io/archive.hpp"
#include "argus/maneuver/detection_score.hpp"
#include "argus/pipeline/catalog_pipeline.hpp"
#include "argus/pipeline/config.hpp"

#ifndef ARGUS_SOURCE_DIR
#define ARGUS_SOURCE_DIR "."
#endif

namespace {

using argus::maneuver::DetectionScore;
using argus::maneuver::LabelledManeuver;
using argus::maneuver::ScoredDetection;

struct Satellite {
  std::string name;
  std::string tle_file;
  std::string label_file;
  enum class Labels { Ids, FengyunYaml } labels = Labels::Ids;
};

// The labels, and per label the number of burns of >= 1 mm/s its record lists (0 when the list
// gives none)
// and the net dv of its burns, |sum of the burns' dv vectors| in the record's local frame (unset
// when the list gives none): what the orbit keeps of the record, which is all an element set can
// show. A pair of burns that cancel (Jason-2 2018-19: +-2.3 m/s cross-track 5.6 h apart, the same
// argument of latitude) has a large summed |dv| and a net dv near 0.
std::vector<LabelledManeuver> read_labels(const std::string& dir, const Satellite& satellite,
                                          std::vector<std::size_t>& burns_per_label,
                                          std::vector<std::optional<double>>& net_dv_per_label,
                                          std::vector<double>& burn_span_s_per_label) {
  const std::string path = dir + "/" + satellite.label_file;
  std::ifstream in(path);
  if (!in) {
    throw std::runtime_error("cannot open " + path);
  }
  if (satellite.labels == Satellite::Labels::Ids) {
    // Day 0 = January 1: what the element sets say (detection_score.hpp, IdsDayCount).
    const auto records =
        argus::maneuver::read_ids_maneuver_file(in, path, argus::maneuver::IdsDayCount::ZeroBased);
    burns_per_label.clear();
    net_dv_per_label.clear();
    burn_span_s_per_label.clear();
    for (const auto& record : records) {
      // Burns of at least 1 mm/s: some records pad with zero-dv entries (SARAL 2016-07-05).
      std::size_t real_burns = 0;
      Eigen::Vector3d net = Eigen::Vector3d::Zero();
      std::optional<argus::astro::Epoch> first;
      std::optional<argus::astro::Epoch> last;
      for (const auto& burn : record.burns) {
        net += burn.dv_mps;
        if (burn.dv_mps.norm() >= 1e-3) {
          real_burns += 1;
          if (!first || burn.median < *first) {
            first = burn.median;
          }
          if (!last || *last < burn.median) {
            last = burn.median;
          }
        }
      }
      burns_per_label.push_back(real_burns);
      burn_span_s_per_label.push_back(first ? last->seconds_since(*first) : 0.0);
      net_dv_per_label.push_back(record.burns.empty() ? std::nullopt
                                                      : std::optional<double>(net.norm()));
    }
    return argus::maneuver::to_labels(records, path);
  }
  auto labels = argus::maneuver::read_maneuver_timestamps_yaml(
      in, argus::maneuver::LabelTimeScale::ChinaStandardTimeAsUtc, path);
  burns_per_label.assign(labels.size(), 0);
  net_dv_per_label.assign(labels.size(), std::nullopt);
  burn_span_s_per_label.assign(labels.size(), 0.0);
  return labels;
}

std::vector<argus::io::Tle> read_tles(const std::string& path) {
  std::vector<argus::io::Tle> tles;
  auto reader = argus::io::open_archive(path);
  while (auto item = reader->next()) {
    if (const auto* tle = item->tle()) {
      tles.push_back(*tle);
    }
  }
  return tles;
}

struct Run {
  std::vector<ScoredDetection> detections;
  std::vector<std::string> drivers;  // per detection, what flagged it
  std::vector<double> dv_mps;        // per detection, the report's dv_total_mps
  std::vector<std::size_t> burns;    // per detection, the report's burn count
  std::size_t accepted = 0;
  std::size_t outliers = 0;
  std::size_t unconfirmed = 0;
};

Run run_pipeline(const std::vector<argus::io::Tle>& tles,
                 const argus::pipeline::PipelineConfig& config) {
  argus::pipeline::CatalogPipeline pipeline(config);
  Run run;
  auto take = [&run](const argus::pipeline::StepResult& step) {
    for (const auto& report : step.reports) {
      run.detections.push_back({report.detected_before, report.detected_after});
      run.dv_mps.push_back(report.dv_total_mps);
      run.burns.push_back(report.burns.size());
      const auto detection = report.extensions.find("detection");
      run.drivers.push_back(detection == report.extensions.end()
                                ? std::string("?")
                                : detection->value("driver", std::string("?")));
      run.unconfirmed += report.confirmed ? 0 : 1;
    }
    for (const auto& event : step.events) {
      run.outliers += event.kind == "outlier" ? 1 : 0;
    }
  };
  for (std::size_t i = 0; i < tles.size(); ++i) {
    const auto step = pipeline.ingest_tle(tles[i], fmt::format("tle:{}", tles[i].line_number));
    run.accepted += step.accepted ? 1 : 0;
    take(step);
  }
  for (const auto& step : pipeline.finish()) {
    take(step);
  }
  return run;
}

// |da| between consecutive distinct-epoch sets (Brouwer mean a, SGP4's), with the pair.
struct SemiMajorAxisStep {
  ScoredDetection pair;
  double abs_da_m = 0.0;
};

std::vector<SemiMajorAxisStep> semi_major_axis_steps(const std::vector<argus::io::Tle>& tles) {
  std::vector<SemiMajorAxisStep> steps;
  for (std::size_t i = 1; i < tles.size(); ++i) {
    if (!(tles[i].epoch() > tles[i - 1].epoch())) {
      continue;
    }
    const argus::astro::Sgp4 before(argus::io::to_sgp4_elements(tles[i - 1]));
    const argus::astro::Sgp4 after(argus::io::to_sgp4_elements(tles[i]));
    const double da_m = (after.semi_major_axis_er() - before.semi_major_axis_er()) *
                        argus::astro::sgp4_wgs72::kEarthRadius_km * 1e3;
    steps.push_back({{tles[i - 1].epoch(), tles[i].epoch()}, std::abs(da_m)});
  }
  return steps;
}

double median(std::vector<double> values) {
  if (values.empty()) {
    return 0.0;
  }
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

struct SatelliteData {
  Satellite satellite;
  std::vector<argus::io::Tle> tles;
  std::vector<argus::astro::Epoch> epochs;
  std::vector<LabelledManeuver> labels;
  std::vector<std::size_t> burns_per_label;
  std::vector<std::optional<double>> net_dv_per_label;
  // Per label, whether its first and last burn are a whole number of revolutions apart (within
  // 0.15): the same argument of latitude, where the mean elements see one burn of the sum.
  std::vector<bool> burns_in_phase;
  std::vector<SemiMajorAxisStep> steps;
  double robust_scale_m = 0.0;  // 1.4826 MAD of |da| about its median
  double median_m = 0.0;
};

std::vector<ScoredDetection> baseline_detections(const SatelliteData& data, double k) {
  std::vector<ScoredDetection> detections;
  for (const auto& step : data.steps) {
    if (step.abs_da_m > data.median_m + k * data.robust_scale_m) {
      detections.push_back(step.pair);
    }
  }
  return detections;
}

void print_row(const std::string& name, const std::string& method, std::size_t ods,
               const DetectionScore& s) {
  fmt::print("{:<11} {:<9} {:>5} {:>5.2f} {:>6} {:>6} {:>6} {:>7} {:>6.3f} {:>5} {:>7.2f}\n", name,
             method, ods, s.satellite_years, s.labels_counted, s.detections, s.labels_matched,
             s.detections_matched, s.recall, s.false_alarms, s.false_alarms_per_year);
}

// Issue 5: the estimated dv against the operator's. Labels and detections that the matching
// rule connects (directly or through each other: four burns in one TLE gap, one burn seen by
// two pairs) form one window; its operator dv is the sum of its labels' and its estimate the sum
// of its reports'. Windows whose operator dv is at least kMinCompareDv_mps are compared.
constexpr double kMinCompareDv_mps = 0.1;

struct DvWindow {
  argus::astro::Epoch first_label;
  double operator_dv_mps = 0.0;
  double estimated_dv_mps = 0.0;
  std::size_t labels = 0;
  std::size_t operator_burns = 0;      // burns (>= 1 mm/s) the operator's records list
  bool all_records_multi_burn = true;  // every label's record lists >= 2 such burns
  bool any_record_in_phase = false;    // some record's burns are whole revolutions apart
  double operator_net_dv_mps = 0.0;    // sum of the records' net dv
  std::size_t estimated_burns = 0;     // burns the reports give
  double relative_error() const { return (estimated_dv_mps - operator_dv_mps) / operator_dv_mps; }
};

std::vector<DvWindow> dv_windows(const SatelliteData& data, const Run& run,
                                 const DetectionScore& score) {
  const std::size_t n_labels = data.labels.size();
  std::vector<std::size_t> parent(n_labels + run.detections.size());
  for (std::size_t i = 0; i < parent.size(); ++i) {
    parent[i] = i;
  }
  auto find = [&parent](std::size_t i) {
    while (parent[i] != i) {
      i = parent[i] = parent[parent[i]];
    }
    return i;
  };
  for (std::size_t d = 0; d < run.detections.size(); ++d) {
    for (const std::size_t l : score.labels_of_detection[d]) {
      parent[find(n_labels + d)] = find(l);
    }
  }
  std::map<std::size_t, DvWindow> windows;
  for (std::size_t l = 0; l < n_labels; ++l) {
    const auto& label = data.labels[l];
    if (!label.dv_mps || label.start < score.period_start || label.start > score.period_end) {
      continue;
    }
    auto [it, fresh] = windows.try_emplace(find(l));
    if (fresh || label.start < it->second.first_label) {
      it->second.first_label = label.start;
    }
    it->second.operator_dv_mps += *label.dv_mps;
    it->second.labels += 1;
    it->second.operator_burns += data.burns_per_label[l];
    it->second.all_records_multi_burn =
        it->second.all_records_multi_burn && data.burns_per_label[l] >= 2;
    it->second.operator_net_dv_mps += data.net_dv_per_label[l].value_or(0.0);
    it->second.any_record_in_phase = it->second.any_record_in_phase || data.burns_in_phase[l];
  }
  for (std::size_t d = 0; d < run.detections.size(); ++d) {
    const auto it = windows.find(find(n_labels + d));
    if (it == windows.end()) {
      continue;
    }
    it->second.estimated_dv_mps += run.dv_mps[d];
    it->second.estimated_burns += run.burns[d];
  }
  std::vector<DvWindow> out;
  for (const auto& [root, window] : windows) {
    if (window.operator_dv_mps >= kMinCompareDv_mps) {
      out.push_back(window);
    }
  }
  std::sort(out.begin(), out.end(),
            [](const auto& a, const auto& b) { return a.first_label < b.first_label; });
  return out;
}

double quantile(std::vector<double> values, double q) {
  if (values.empty()) {
    return 0.0;
  }
  std::sort(values.begin(), values.end());
  const auto i = static_cast<std::size_t>(std::lround(q * static_cast<double>(values.size() - 1)));
  return values[std::min(i, values.size() - 1)];
}

// One line per satellite (or pooled): windows compared, how many had no report, and the
// distribution of the relative error of those that had one.
void print_dv_row(const std::string& name, const std::vector<DvWindow>& windows) {
  std::vector<double> errors;
  std::size_t missed = 0;
  std::size_t multi_burn = 0;
  std::size_t multi_burn_given = 0;
  for (const auto& w : windows) {
    if (w.estimated_burns == 0) {
      ++missed;
      continue;
    }
    errors.push_back(w.relative_error());
    if (w.all_records_multi_burn && !w.any_record_in_phase && w.operator_net_dv_mps >= 0.02) {
      ++multi_burn;
      multi_burn_given += w.estimated_burns >= 2 ? 1 : 0;
    }
  }
  std::vector<double> magnitudes;
  magnitudes.reserve(errors.size());
  for (const double e : errors) {
    magnitudes.push_back(std::abs(e));
  }
  fmt::print("{:<11} {:>7} {:>6} {:>9.1f} % {:>9.1f} % {:>8.1f} % {:>8.1f} % {:>6}/{:<4}\n", name,
             windows.size(), missed, 100.0 * quantile(magnitudes, 0.5),
             100.0 * quantile(errors, 0.5), 100.0 * quantile(errors, 0.25),
             100.0 * quantile(errors, 0.75), multi_burn_given, multi_burn);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    std::string dir = std::string(ARGUS_SOURCE_DIR) + "/../shared/data/tle-maneuvers";
    std::string config_path;
    std::string list_name;
    double label_shift_days = 0.0;  // diagnostic: shift the DORIS labels (IDS day-of-year check)
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      if (arg == "--config" && i + 1 < argc) {
        config_path = argv[++i];
      } else if (arg == "--label-shift-days" && i + 1 < argc) {
        label_shift_days = std::stod(argv[++i]);
      } else if (arg == "--list" && i + 1 < argc) {
        list_name = argv[++i];
      } else {
        dir = arg;
      }
    }
    const argus::pipeline::PipelineConfig config =
        config_path.empty() ? argus::pipeline::PipelineConfig{}
                            : argus::pipeline::load_pipeline_config_file(config_path);
    const std::vector<Satellite> satellites = {
        {"CryoSat-2", "CryoSat-2.tle", "cs2man.txt", Satellite::Labels::Ids},
        {"Jason-2", "Jason-2.tle", "ja2man.txt", Satellite::Labels::Ids},
        {"SARAL", "SARAL.tle", "srlman.txt", Satellite::Labels::Ids},
        {"Fengyun-2F", "Fengyun-2F.tle", "manoeuvres_Fengyun-2F.yaml",
         Satellite::Labels::FengyunYaml},
    };
    std::vector<SatelliteData> all;
    for (const auto& satellite : satellites) {
      SatelliteData data;
      data.satellite = satellite;
      data.tles = read_tles(dir + "/" + satellite.tle_file);
      for (const auto& tle : data.tles) {
        data.epochs.push_back(tle.epoch());
      }
      std::vector<double> burn_span_s;
      data.labels =
          read_labels(dir, satellite, data.burns_per_label, data.net_dv_per_label, burn_span_s);
      for (std::size_t l = 0; l < data.labels.size(); ++l) {
        // The mean motion of the last set before the label (the first set if none).
        const auto later =
            std::upper_bound(data.epochs.begin(), data.epochs.end(), data.labels[l].start);
        const std::size_t i = later == data.epochs.begin()
                                  ? 0
                                  : static_cast<std::size_t>(later - data.epochs.begin()) - 1;
        const double revolutions = burn_span_s[l] * data.tles[i].mean_motion_revpd / 86400.0;
        data.burns_in_phase.push_back(data.burns_per_label[l] >= 2 &&
                                      std::abs(revolutions - std::round(revolutions)) <= 0.15);
      }
      if (satellite.labels == Satellite::Labels::Ids) {
        for (auto& label : data.labels) {
          label.start = label.start.plus_seconds(label_shift_days * 86400.0);
        }
      }
      data.steps = semi_major_axis_steps(data.tles);
      std::vector<double> abs_da;
      for (const auto& step : data.steps) {
        abs_da.push_back(step.abs_da_m);
      }
      data.median_m = median(abs_da);
      for (double& v : abs_da) {
        v = std::abs(v - data.median_m);
      }
      data.robust_scale_m = 1.4826 * median(abs_da);
      all.push_back(std::move(data));
    }

    // The baseline's one k: the smallest on a grid whose pooled false alarms are <= 1/sat-yr.
    double baseline_k = 0.0;
    for (int step = 0; step <= 267; ++step) {  // k = 1.02^step, 1 .. 198.6 (<= 200)
      const double k = std::pow(1.02, step);
      double false_alarms = 0.0;
      double years = 0.0;
      for (const auto& data : all) {
        const auto s = argus::maneuver::score_detections(data.epochs, data.labels,
                                                         baseline_detections(data, k));
        false_alarms += static_cast<double>(s.false_alarms);
        years += s.satellite_years;
      }
      if (false_alarms <= years) {
        baseline_k = k;
        break;
      }
    }

    fmt::print(
        "TLE maneuver detection against operator lists ({}), match: labelled gap +-1,\n"
        "recall over labels >= 0.02 m/s (all for Fengyun), TLE false-alarm p = {:g};\n"
        "'argus net': the same detections, recall over the labels whose burns' net dv (|sum of\n"
        "the dv vectors|, what the orbit keeps) is >= 0.02 m/s\n",
        dir, config.tle.false_alarm_probability);
    fmt::print("{:<11} {:<9} {:>5} {:>5} {:>6} {:>6} {:>6} {:>7} {:>6} {:>5} {:>7}\n", "satellite",
               "method", "ODs", "years", "labels", "detect", "found", "det-ok", "recall", "FA",
               "FA/yr");
    std::vector<std::pair<std::string, std::vector<DvWindow>>> dv_by_satellite;
    for (const auto& data : all) {
      const Run run = run_pipeline(data.tles, config);
      const auto score =
          argus::maneuver::score_detections(data.epochs, data.labels, run.detections);
      const auto baseline = argus::maneuver::score_detections(
          data.epochs, data.labels, baseline_detections(data, baseline_k));
      print_row(data.satellite.name, "argus", score.element_sets, score);
      if (data.satellite.labels == Satellite::Labels::Ids) {
        dv_by_satellite.emplace_back(data.satellite.name, dv_windows(data, run, score));
      }
      if (data.satellite.labels == Satellite::Labels::Ids) {
        // The same detections, recall over the labels whose net dv is >= 0.02 m/s.
        auto net_labels = data.labels;
        for (std::size_t l = 0; l < net_labels.size(); ++l) {
          net_labels[l].dv_mps = data.net_dv_per_label[l];
        }
        print_row("", "argus net", score.element_sets,
                  argus::maneuver::score_detections(data.epochs, net_labels, run.detections));
      }
      print_row("", fmt::format("da>{:.1f}s", baseline_k), baseline.element_sets, baseline);
      fmt::print(
          "{:<11} period {} .. {}, {} TLEs read, {} accepted, {} outlier events, {} "
          "unconfirmed reports, baseline |da| scale {:.1f} m\n",
          "", score.period_start.to_utc_iso(0), score.period_end.to_utc_iso(0), data.tles.size(),
          run.accepted, run.outliers, run.unconfirmed, data.robust_scale_m);
      if (data.satellite.name == list_name) {
        for (std::size_t l = 0; l < data.labels.size(); ++l) {
          fmt::print("  label {} dv {:.4f} {}\n", data.labels[l].start.to_utc_iso(0),
                     data.labels[l].dv_mps.value_or(-1.0),
                     score.label_matched[l] ? "found" : "missed");
        }
        for (std::size_t d = 0; d < run.detections.size(); ++d) {
          fmt::print("  detection {} -> {} {} dv {:.4f} {}\n",
                     run.detections[d].before.to_utc_iso(0), run.detections[d].after.to_utc_iso(0),
                     run.drivers[d], run.dv_mps[d],
                     score.detection_is_false_alarm[d] ? "FALSE-ALARM" : "ok");
        }
        if (data.satellite.labels == Satellite::Labels::Ids) {
          for (const auto& w : dv_by_satellite.back().second) {
            fmt::print(
                "  dv window {} labels {} ({} burns) operator {:.4f} m/s, estimated {:.4f} "
                "m/s ({} burns)\n",
                w.first_label.to_utc_iso(0), w.labels, w.operator_burns, w.operator_dv_mps,
                w.estimated_dv_mps, w.estimated_burns);
          }
        }
      }
    }
    fmt::print(
        "\nEstimated dv against the operator's (issue 5), windows of operator dv >= {} m/s\n"
        "(labels and reports the matching rule connects; relative error = estimated / operator "
        "- 1;\n target: median |error| <= 10 %; multi-burn: windows whose every record lists >= 2 "
        "burns of\n >= 1 mm/s, not a whole number of revolutions apart, net dv >= 0.02 m/s (a pair "
        "the mean\n elements can tell from one burn), given >= 2 burns)\n",
        kMinCompareDv_mps);
    fmt::print("{:<11} {:>7} {:>6} {:>11} {:>11} {:>10} {:>10} {:>11}\n", "satellite", "windows",
               "no rep", "median|e|", "median e", "p25 e", "p75 e", "multi-burn");
    std::vector<DvWindow> pooled;
    for (const auto& [name, windows] : dv_by_satellite) {
      print_dv_row(name, windows);
      pooled.insert(pooled.end(), windows.begin(), windows.end());
    }
    print_dv_row("all three", pooled);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "tle_score_bench: " << e.what() << "\n";
    return 1;
  }
}
