// IERS finals2000A reading and interpolation of Earth orientation parameters.
#include "argus/astro/earth_orientation.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <mutex>
#include <optional>
#include <sstream>

namespace argus::astro {
namespace {

// One arcsecond and one milliarcsecond in radians.
constexpr double kArcsecond_rad = 3.14159265358979323846 / (180.0 * 3600.0);
constexpr double kMilliarcsecond_rad = kArcsecond_rad * 1e-3;

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

// The field in 1-based columns [first, last] of `line`, trimmed; empty when the line is shorter.
std::string_view field(std::string_view line, std::size_t first, std::size_t last) {
  if (line.size() < first) return {};
  return trim(line.substr(first - 1, std::min(last, line.size()) - (first - 1)));
}

// A Fortran F-format number; nullopt for a blank field, EopError for anything unparsable.
std::optional<double> number(std::string_view text, std::string_view what, std::string_view source,
                             std::size_t line_number) {
  if (text.empty()) return std::nullopt;
  double value = 0.0;
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (*begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || ptr != end || !std::isfinite(value)) {
    throw EopError(std::string(source) + ":" + std::to_string(line_number) + ": bad " +
                   std::string(what) + " '" + std::string(text) + "'");
  }
  return value;
}

double lerp(double a, double b, double w) {
  return a + (b - a) * w;
}

std::mutex g_installed_mutex;
std::shared_ptr<const EarthOrientation> g_installed;

}  // namespace

EarthOrientation EarthOrientation::from_finals2000a_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw EopError("cannot open EOP file '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw EopError("cannot read EOP file '" + path + "'");
  return from_finals2000a_text(text.str(), path);
}

EarthOrientation EarthOrientation::from_finals2000a_text(std::string_view text,
                                                         std::string_view source_name) {
  EarthOrientation table;
  std::size_t line_number = 0;
  while (!text.empty()) {
    const std::size_t newline = text.find('\n');
    std::string_view line = text.substr(0, newline);
    text.remove_prefix(newline == std::string_view::npos ? text.size() : newline + 1);
    ++line_number;
    if (trim(line).empty()) continue;
    const auto num = [&](std::size_t first, std::size_t last, const char* what) {
      return number(field(line, first, last), what, source_name, line_number);
    };
    // Column layout of readme.finals2000A (IERS Rapid Service / Prediction Centre).
    const std::optional<double> mjd = num(8, 15, "MJD");
    if (!mjd) {
      throw EopError(std::string(source_name) + ":" + std::to_string(line_number) +
                     ": no MJD in columns 8-15");
    }
    const std::optional<double> x_pole_as = num(19, 27, "PM-x");
    const std::optional<double> y_pole_as = num(38, 46, "PM-y");
    const std::optional<double> ut1_utc_s = num(59, 68, "UT1-UTC");
    // The predictions end with rows that carry only the date: nothing to interpolate there.
    if (!x_pole_as || !y_pole_as || !ut1_utc_s) continue;
    const std::optional<double> lod_ms = num(80, 86, "LOD");
    const std::optional<double> dx_mas = num(98, 106, "dX");
    const std::optional<double> dy_mas = num(117, 125, "dY");

    Row row;
    row.mjd_utc = *mjd;
    if (!table.rows_.empty() && row.mjd_utc <= table.rows_.back().mjd_utc) {
      throw EopError(std::string(source_name) + ":" + std::to_string(line_number) +
                     ": MJD not increasing");
    }
    row.x_pole_rad = *x_pole_as * kArcsecond_rad;
    row.y_pole_rad = *y_pole_as * kArcsecond_rad;
    // Stored as UT1 - TAI, which is continuous across leap seconds (UT1 - UTC jumps by 1 s).
    const Epoch row_epoch = Epoch::from_scale_ns(
        TimeScale::UTC, std::llround((row.mjd_utc - 51544.5) * 86400.0) * 1'000'000'000LL);
    row.ut1_minus_tai_s = *ut1_utc_s - tai_minus_utc_s(row_epoch);
    row.length_of_day_s = lod_ms.value_or(0.0) * 1e-3;
    row.dx_cip_rad = dx_mas.value_or(0.0) * kMilliarcsecond_rad;
    row.dy_cip_rad = dy_mas.value_or(0.0) * kMilliarcsecond_rad;
    table.rows_.push_back(row);
  }
  if (table.rows_.empty()) {
    throw EopError(std::string(source_name) + ": no Earth orientation rows found");
  }
  return table;
}

EarthOrientationParameters EarthOrientation::at(Epoch epoch) const {
  EarthOrientationParameters out;
  if (rows_.empty()) return out;
  const JulianDate jd_utc = epoch.julian_date(TimeScale::UTC);
  const double mjd = (jd_utc.jd1 - 2400000.5) + jd_utc.jd2;
  // Linear interpolation between the daily rows (IERS values are smooth at the day scale; the
  // sub-daily tidal terms of IERS Conventions 2010 sect. 5.5.1, below 1 mas, are not modelled).
  const auto after = std::upper_bound(rows_.begin(), rows_.end(), mjd,
                                      [](double m, const Row& r) { return m < r.mjd_utc; });
  Row row;
  if (after == rows_.begin()) {
    row = rows_.front();
  } else if (after == rows_.end()) {
    row = rows_.back();
  } else {
    const Row& a = *(after - 1);
    const Row& b = *after;
    const double w = (mjd - a.mjd_utc) / (b.mjd_utc - a.mjd_utc);
    row.x_pole_rad = lerp(a.x_pole_rad, b.x_pole_rad, w);
    row.y_pole_rad = lerp(a.y_pole_rad, b.y_pole_rad, w);
    row.ut1_minus_tai_s = lerp(a.ut1_minus_tai_s, b.ut1_minus_tai_s, w);
    row.length_of_day_s = lerp(a.length_of_day_s, b.length_of_day_s, w);
    row.dx_cip_rad = lerp(a.dx_cip_rad, b.dx_cip_rad, w);
    row.dy_cip_rad = lerp(a.dy_cip_rad, b.dy_cip_rad, w);
  }
  out.x_pole_rad = row.x_pole_rad;
  out.y_pole_rad = row.y_pole_rad;
  out.ut1_minus_utc_s = row.ut1_minus_tai_s + tai_minus_utc_s(epoch);
  out.length_of_day_s = row.length_of_day_s;
  out.dx_cip_rad = row.dx_cip_rad;
  out.dy_cip_rad = row.dy_cip_rad;
  return out;
}

void EarthOrientation::install(EarthOrientation table) {
  auto shared = std::make_shared<const EarthOrientation>(std::move(table));
  const std::lock_guard lock(g_installed_mutex);
  g_installed = std::move(shared);
}

void EarthOrientation::clear() {
  const std::lock_guard lock(g_installed_mutex);
  g_installed.reset();
}

std::shared_ptr<const EarthOrientation> EarthOrientation::installed() {
  const std::lock_guard lock(g_installed_mutex);
  return g_installed;
}

EarthOrientationParameters EarthOrientation::current(Epoch epoch) {
  const std::shared_ptr<const EarthOrientation> table = installed();
  return table ? table->at(epoch) : EarthOrientationParameters{};
}

}  // namespace argus::astro
