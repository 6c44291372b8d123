// `argus plot OBJECT [--db URL | --api http://HOST:PORT] --out FILE.svg [--since UTC]
//  [--until UTC]`: the object's residual history as an SVG picture, for people: each jump test's
// distance (sigmas) against the OD epoch on a UTC axis, the test's threshold, the points
// coloured by verdict, and every burn of the object's maneuver reports as a vertical line
// labelled with its dv. The SVG is written by hand (plain text, no library): what a browser,
// an image viewer or a report generator can show as it is.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "api_client.hpp"
#include "argus/store/store.hpp"
#include "commands.hpp"

namespace argus::cli {
namespace {

struct PlotOptions {
  std::string object_id;
  std::string db_url = "sqlite://argus.db";
  std::string api_url;
  std::string out_path;
  std::string since_utc;
  std::string until_utc;
};

// What the picture shows, from the store or from the API.
struct PlotData {
  std::vector<store::ResidualRecord> residuals;
  std::vector<io::ManeuverReport> reports;
};

// Text for an SVG text node or attribute value (XML 1.0 sect. 2.4: &, <, > and quotes escaped);
// control characters, which XML 1.0 cannot hold, become '?'.
std::string xml_text(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' ? '?' : c;
    }
  }
  return out;
}

// The colour of a verdict (pipeline::Decision::verdict); unknown verdicts are grey.
const char* verdict_colour(const std::string& verdict) {
  static const std::map<std::string, const char*, std::less<>> kColours = {
      {"consistent", "#2e7d32"},
      {"out-of-order-consistent", "#66bb6a"},
      {"jump-pending", "#ef6c00"},
      {"jump", "#c62828"},
      {"maneuver-confirmed", "#c62828"},
      {"maneuver-second-impulse", "#c62828"},
      {"maneuver-burn-through-od", "#c62828"},
      {"maneuver-confirmed-after-next", "#c62828"},
      {"outlier", "#6a1b9a"},
      {"cross-tag", "#8d6e63"},
      {"not-continued", "#5d4037"},
      {"out-of-order-inconsistent", "#ad1457"}};
  const auto found = kColours.find(verdict);
  return found == kColours.end() ? "#757575" : found->second;
}

// Plot geometry, in SVG user units (px).
constexpr double kWidth = 960;
constexpr double kHeight = 520;
constexpr double kLeft = 80;
constexpr double kRight = 24;
constexpr double kTop = 48;
constexpr double kBottom = 96;  // two-line time labels and the legend
constexpr double kPlotWidth = kWidth - kLeft - kRight;
constexpr double kPlotHeight = kHeight - kTop - kBottom;

// UTC nanoseconds since 2000-01-01T00:00:00 UTC (midnight, not J2000's noon), so that tick
// steps of whole days fall on UTC midnights.
std::int64_t utc_ns_since_2000_midnight(astro::Epoch epoch) {
  constexpr std::int64_t kHalfDayNs = 43'200LL * 1'000'000'000LL;
  return epoch.scale_ns(astro::TimeScale::UTC) + kHalfDayNs;
}
astro::Epoch from_utc_ns_since_2000_midnight(std::int64_t ns) {
  constexpr std::int64_t kHalfDayNs = 43'200LL * 1'000'000'000LL;
  return astro::Epoch::from_scale_ns(astro::TimeScale::UTC, ns - kHalfDayNs);
}

// The time axis: ticks on round UTC instants, the step the smallest of the list that gives at
// most 8 ticks over the span.
struct TimeTicks {
  std::vector<astro::Epoch> ticks;
  std::int64_t step_s = 0;
};
TimeTicks time_ticks(astro::Epoch first, astro::Epoch last) {
  static constexpr std::array<std::int64_t, 15> kStepsS = {
      60,    300,       900,       1800,       3600,       3 * 3600,   6 * 3600,   12 * 3600,
      86400, 2 * 86400, 7 * 86400, 14 * 86400, 30 * 86400, 91 * 86400, 365 * 86400};
  const double span_s = last.seconds_since(first);
  TimeTicks result;
  result.step_s = kStepsS.back();
  for (const std::int64_t step : kStepsS) {
    if (span_s / static_cast<double>(step) <= 8.0) {
      result.step_s = step;
      break;
    }
  }
  const std::int64_t step_ns = result.step_s * 1'000'000'000LL;
  const std::int64_t first_ns = utc_ns_since_2000_midnight(first);
  const std::int64_t last_ns = utc_ns_since_2000_midnight(last);
  // The first multiple of the step at or after `first` (floor division for negative values).
  std::int64_t tick = (first_ns / step_ns) * step_ns;
  if (tick < first_ns) {
    tick += step_ns;
  }
  for (; tick <= last_ns; tick += step_ns) {
    result.ticks.push_back(from_utc_ns_since_2000_midnight(tick));
  }
  return result;
}

// The distance axis: linear from 0 when every value is within 20 times the threshold, otherwise
// logarithmic (a maneuver is typically thousands of sigmas, the quiet track about one).
struct DistanceAxis {
  bool log = false;
  double low = 0.0;  // the axis' bottom value (log: > 0)
  double high = 1.0;
  double y(double sigma) const {
    double fraction = 0.0;
    if (log) {
      const double clamped = std::clamp(sigma, low, high);
      fraction = (std::log10(clamped) - std::log10(low)) / (std::log10(high) - std::log10(low));
    } else {
      fraction = std::clamp(sigma, low, high) / high;
    }
    return kTop + kPlotHeight * (1.0 - fraction);
  }
};
DistanceAxis distance_axis(const std::vector<store::ResidualRecord>& residuals) {
  double max_value = 0.0;
  double max_threshold = 0.0;
  double min_positive = std::numeric_limits<double>::infinity();
  for (const auto& r : residuals) {
    if (std::isfinite(r.distance_sigma)) {
      max_value = std::max(max_value, r.distance_sigma);
      if (r.distance_sigma > 0) {
        min_positive = std::min(min_positive, r.distance_sigma);
      }
    }
    if (std::isfinite(r.threshold_sigma)) {
      max_threshold = std::max(max_threshold, r.threshold_sigma);
    }
  }
  DistanceAxis axis;
  const double reference = std::max(max_threshold, 1.0);
  max_value = std::max(max_value, max_threshold);
  if (max_value > 20.0 * reference) {
    axis.log = true;
    // Whole decades around the data: from the decade below the smallest value (at most 0.1
    // sigma below the threshold's decade) to the decade above the largest.
    const double low = std::min(min_positive, reference);
    axis.low = std::pow(10.0, std::floor(std::log10(std::max(low, 1e-3))));
    axis.high = std::pow(10.0, std::ceil(std::log10(max_value * 1.05)));
  } else {
    axis.high = max_value > 0 ? max_value * 1.15 : 1.0;
  }
  return axis;
}

// "1, 2, 5 x 10^k" ticks of a linear axis from 0 to `high`, at most about 6.
std::vector<double> linear_ticks(double high) {
  const double raw = high / 6.0;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  double step = decade;
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * decade >= raw) {
      step = m * decade;
      break;
    }
  }
  std::vector<double> ticks;
  for (double v = 0.0; v <= high * (1 + 1e-9); v += step) {
    ticks.push_back(v);
  }
  return ticks;
}

std::string number_label(double value) {
  if (value != 0.0 && (std::abs(value) >= 1e5 || std::abs(value) < 1e-2)) {
    return fmt::format("{:.0e}", value);
  }
  return fmt::format("{:g}", value);
}

std::string render_svg(const std::string& object_id, const PlotData& data) {
  const auto& residuals = data.residuals;
  // The time span: every residual and every burn, padded by 3 % (a single instant: +-1 h).
  astro::Epoch first = residuals.front().epoch;
  astro::Epoch last = residuals.front().epoch;
  for (const auto& r : residuals) {
    first = std::min(first, r.epoch);
    last = std::max(last, r.epoch);
  }
  for (const auto& report : data.reports) {
    for (const auto& burn : report.burns) {
      first = std::min(first, burn.start);
      last = std::max(last, burn.start);
    }
  }
  const double span_s = last.seconds_since(first);
  const double pad_s = span_s > 0 ? 0.03 * span_s : 3600.0;
  first = first.plus_seconds(-pad_s);
  last = last.plus_seconds(pad_s);
  const double total_s = last.seconds_since(first);
  const auto x = [&](astro::Epoch t) {
    return kLeft + kPlotWidth * t.seconds_since(first) / total_s;
  };
  const DistanceAxis axis = distance_axis(residuals);

  std::ostringstream svg;
  svg << fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" "
      "viewBox=\"0 0 {0} {1}\" font-family=\"sans-serif\" font-size=\"12\">\n",
      kWidth, kHeight);
  svg << fmt::format("<title>Residual history of object {}</title>\n", xml_text(object_id));
  svg << fmt::format("<rect x=\"0\" y=\"0\" width=\"{}\" height=\"{}\" fill=\"white\"/>\n", kWidth,
                     kHeight);
  svg << fmt::format(
      "<text class=\"title\" x=\"{}\" y=\"28\" text-anchor=\"middle\" font-size=\"16\" "
      "font-weight=\"bold\">Object {}: residual distance of each new OD from its "
      "prediction</text>\n",
      kWidth / 2, xml_text(object_id));

  // Axes, grid and ticks.
  svg << "<g class=\"axes\" stroke=\"#bdbdbd\" stroke-width=\"1\">\n";
  svg << fmt::format(
      "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#424242\"/>\n",
      kLeft, kTop, kPlotWidth, kPlotHeight);
  const TimeTicks time_axis = time_ticks(first, last);
  for (const auto& tick : time_axis.ticks) {
    const double tx = x(tick);
    svg << fmt::format("<line x1=\"{0:.2f}\" y1=\"{1}\" x2=\"{0:.2f}\" y2=\"{2}\"/>\n", tx, kTop,
                       kTop + kPlotHeight);
  }
  std::vector<double> distance_ticks;
  if (axis.log) {
    for (double v = axis.low; v <= axis.high * (1 + 1e-9); v *= 10.0) {
      distance_ticks.push_back(v);
    }
  } else {
    distance_ticks = linear_ticks(axis.high);
  }
  for (const double v : distance_ticks) {
    svg << fmt::format("<line x1=\"{0}\" y1=\"{1:.2f}\" x2=\"{2}\" y2=\"{1:.2f}\"/>\n", kLeft,
                       axis.y(v), kLeft + kPlotWidth);
  }
  svg << "</g>\n<g class=\"tick-labels\" fill=\"#212121\">\n";
  for (const auto& tick : time_axis.ticks) {
    const std::string iso = tick.to_utc_iso(0);  // YYYY-MM-DDTHH:MM:SSZ
    const double tx = x(tick);
    const double below = kTop + kPlotHeight + 16;
    svg << fmt::format("<text x=\"{:.2f}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", tx, below,
                       iso.substr(0, 10));
    if (time_axis.step_s < 86400) {
      svg << fmt::format("<text x=\"{:.2f}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", tx,
                         below + 14, iso.substr(11, 5));
    }
  }
  for (const double v : distance_ticks) {
    svg << fmt::format("<text x=\"{}\" y=\"{:.2f}\" text-anchor=\"end\">{}</text>\n", kLeft - 6,
                       axis.y(v) + 4, number_label(v));
  }
  svg << "</g>\n";
  svg << fmt::format(
      "<text x=\"18\" y=\"{0}\" transform=\"rotate(-90 18 {0})\" text-anchor=\"middle\">distance "
      "(sigma{1})</text>\n",
      kTop + kPlotHeight / 2, axis.log ? ", log scale" : "");
  svg << fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">OD epoch (UTC)</text>\n",
                     kLeft + kPlotWidth / 2, kTop + kPlotHeight + 48);

  // The threshold: a step line through each test's threshold, in epoch order (it changes only
  // when the test does: state pairs vs TLE pairs, another false-alarm setting).
  std::string threshold_path;
  for (const auto& r : residuals) {
    if (r.threshold_sigma <= 0 || !std::isfinite(r.threshold_sigma)) {
      continue;
    }
    const double ty = axis.y(r.threshold_sigma);
    threshold_path +=
        fmt::format("{}{:.2f},{:.2f} ", threshold_path.empty() ? "M" : "L", x(r.epoch), ty);
  }
  if (!threshold_path.empty()) {
    // Extend to the plot's edges at the first and last threshold.
    double first_threshold = 0.0;
    double last_threshold = 0.0;
    for (const auto& r : residuals) {
      if (r.threshold_sigma > 0 && std::isfinite(r.threshold_sigma)) {
        last_threshold = r.threshold_sigma;
        if (first_threshold == 0.0) {
          first_threshold = r.threshold_sigma;
        }
      }
    }
    threshold_path = fmt::format("M{:.2f},{:.2f} L", kLeft, axis.y(first_threshold)) +
                     threshold_path.substr(1) +
                     fmt::format("L{:.2f},{:.2f}", kLeft + kPlotWidth, axis.y(last_threshold));
    svg << fmt::format(
        "<path class=\"threshold\" d=\"{}\" fill=\"none\" stroke=\"#d32f2f\" stroke-width=\"1.5\" "
        "stroke-dasharray=\"6 4\"/>\n",
        threshold_path);
    svg << fmt::format(
        "<text class=\"threshold-label\" x=\"{}\" y=\"{:.2f}\" text-anchor=\"end\" "
        "fill=\"#d32f2f\">threshold {:.2f} sigma</text>\n",
        kLeft + kPlotWidth - 4, axis.y(last_threshold) - 5, last_threshold);
  }

  // Burns: a vertical line at each burn's start, labelled with its dv.
  svg << "<g class=\"burns\">\n";
  for (const auto& report : data.reports) {
    for (const auto& burn : report.burns) {
      const double bx = x(burn.start);
      const double dv_mps = burn.dv_rtn_mps.norm();
      svg << fmt::format(
          "<line class=\"burn\" x1=\"{0:.2f}\" y1=\"{1}\" x2=\"{0:.2f}\" y2=\"{2}\" "
          "stroke=\"#1565c0\" stroke-width=\"2\"><title>{3} burn at {4}: dv {5:.4g} m/s "
          "({6})</title></line>\n",
          bx, kTop, kTop + kPlotHeight, xml_text(report.report_id), burn.start.to_utc_iso(0),
          dv_mps, xml_text(report.model));
      svg << fmt::format(
          "<text class=\"burn-label\" x=\"{:.2f}\" y=\"{}\" fill=\"#1565c0\">dv {:.3g} "
          "m/s</text>\n",
          bx + 4, kTop + 14, dv_mps);
    }
  }
  svg << "</g>\n";

  // The points, coloured by verdict; an infinite distance (singular covariance) is a triangle
  // at the top edge.
  svg << "<g class=\"residuals\">\n";
  for (const auto& r : residuals) {
    const double px = x(r.epoch);
    const char* colour = verdict_colour(r.verdict);
    const std::string tooltip = fmt::format(
        "<title>{} {} ({} from {}): {:.3g} sigma, {} {}</title>", r.epoch.to_utc_iso(0),
        xml_text(r.verdict), xml_text(r.comparison), r.previous_epoch.to_utc_iso(0),
        r.distance_sigma, xml_text(r.test),
        fmt::format("dr {:.1f} m, dv {:.4f} m/s", r.position_residual_m, r.velocity_residual_mps));
    if (std::isfinite(r.distance_sigma)) {
      svg << fmt::format(
          "<circle class=\"point\" cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"3.5\" "
          "fill=\"{}\" data-verdict=\"{}\">{}</circle>\n",
          px, axis.y(r.distance_sigma), colour, xml_text(r.verdict), tooltip);
    } else {
      svg << fmt::format(
          "<path class=\"point\" d=\"M{0:.2f},{1} l-5,9 h10 z\" fill=\"{2}\" "
          "data-verdict=\"{3}\">{4}</path>\n",
          px, kTop + 1, colour, xml_text(r.verdict), tooltip);
    }
  }
  svg << "</g>\n";

  // Legend: the verdicts present, in order of first appearance, then the threshold and burns.
  std::vector<std::string> verdicts;
  for (const auto& r : residuals) {
    if (std::find(verdicts.begin(), verdicts.end(), r.verdict) == verdicts.end()) {
      verdicts.push_back(r.verdict);
    }
  }
  svg << "<g class=\"legend\">\n";
  double lx = kLeft;
  const double ly = kHeight - 16;
  for (const auto& verdict : verdicts) {
    svg << fmt::format("<circle cx=\"{:.1f}\" cy=\"{}\" r=\"4\" fill=\"{}\"/>\n", lx + 4, ly - 4,
                       verdict_colour(verdict));
    svg << fmt::format("<text x=\"{:.1f}\" y=\"{}\">{}</text>\n", lx + 12, ly, xml_text(verdict));
    lx += 24 + 7.0 * static_cast<double>(verdict.size());
  }
  if (!threshold_path.empty()) {
    svg << fmt::format(
        "<line x1=\"{0:.1f}\" y1=\"{1}\" x2=\"{2:.1f}\" y2=\"{1}\" stroke=\"#d32f2f\" "
        "stroke-dasharray=\"6 4\"/>\n",
        lx, ly - 4, lx + 22);
    svg << fmt::format("<text x=\"{:.1f}\" y=\"{}\">threshold</text>\n", lx + 26, ly);
    lx += 100;
  }
  if (!data.reports.empty()) {
    svg << fmt::format(
        "<line x1=\"{0:.1f}\" y1=\"{1}\" x2=\"{0:.1f}\" y2=\"{2}\" stroke=\"#1565c0\" "
        "stroke-width=\"2\"/>\n",
        lx + 4, ly - 12, ly + 2);
    svg << fmt::format("<text x=\"{:.1f}\" y=\"{}\">detected burn</text>\n", lx + 12, ly);
  }
  svg << "</g>\n</svg>\n";
  return svg.str();
}

int run_plot(const PlotOptions& o) {
  std::optional<astro::Epoch> since;
  std::optional<astro::Epoch> until;
  try {
    if (!o.since_utc.empty()) {
      since = astro::Epoch::from_utc_iso(o.since_utc);
    }
    if (!o.until_utc.empty()) {
      until = astro::Epoch::from_utc_iso(o.until_utc);
    }
  } catch (const astro::TimeError& e) {
    spdlog::error("{}", e.what());
    return kExitBadInput;
  }
  store::ReportQuery query;
  query.object_id = o.object_id;
  // A burn is shown when its report's later OD is in the window (the report's time filter).
  query.since = since;
  query.until = until;

  PlotData data;
  try {
    if (o.api_url.empty()) {
      const auto store = store::open_store(o.db_url);
      if (!store->track(o.object_id)) {
        spdlog::error("object '{}' has no track in {}", o.object_id, o.db_url);
        return kExitBadInput;
      }
      data.residuals = store->residuals(o.object_id, since, until, 0);
      data.reports = store->query_reports(query);
    } else {
      data.residuals = api_residuals(o.api_url, o.object_id, since, until);
      data.reports = api_query_reports(o.api_url, query);
    }
  } catch (const ApiError& e) {
    spdlog::error("{}", e.what());
    return e.status() == 404 || e.status() == 400 ? kExitBadInput : kExitRuntimeFailure;
  } catch (const store::StoreError& e) {
    spdlog::error("{}", e.what());
    return kExitRuntimeFailure;
  }
  if (data.residuals.empty()) {
    spdlog::error(
        "object '{}' has no residuals{} (a store written before schema version 3, or "
        "a track of one OD)",
        o.object_id, since || until ? " in the time window" : "");
    return kExitBadInput;
  }
  std::ofstream out(o.out_path);
  out << render_svg(o.object_id, data);
  out.flush();
  if (!out) {
    spdlog::error("cannot write '{}'", o.out_path);
    return kExitRuntimeFailure;
  }
  std::size_t burns = 0;
  for (const auto& report : data.reports) {
    burns += report.burns.size();
  }
  spdlog::info("{}: {} residuals, {} burns of {} reports plotted to {}", o.object_id,
               data.residuals.size(), burns, data.reports.size(), o.out_path);
  return kExitOk;
}

}  // namespace

void add_plot_command(CLI::App& root, int& exit_code) {
  auto o = std::make_shared<PlotOptions>();
  auto* cmd = root.add_subcommand(
      "plot",
      "Draw an object's residual history as SVG: each OD's distance from its prediction "
      "(sigmas) over time, the threshold, points coloured by verdict, detected burns marked");
  cmd->add_option("object", o->object_id, "Object id (as in the reports)")->required();
  auto* db = cmd->add_option("--db", o->db_url,
                             "Store URL: sqlite:///abs/path.db, sqlite://rel/path.db, a path, or "
                             "postgresql://...")
                 ->capture_default_str();
  cmd->add_option("--api", o->api_url,
                  "Read from a running argusd's HTTP API instead (http://HOST:PORT)")
      ->excludes(db);
  cmd->add_option("--out", o->out_path, "SVG file to write")->required();
  cmd->add_option("--since", o->since_utc, "Only ODs at or after this UTC");
  cmd->add_option("--until", o->until_utc, "Only ODs at or before this UTC");
  cmd->callback([o, &exit_code] { exit_code = run_plot(*o); });
}

}  // namespace argus::cli
