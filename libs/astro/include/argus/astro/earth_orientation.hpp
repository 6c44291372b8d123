#pragma once
// Earth orientation parameters (EOP): polar motion, UT1 - UTC, length of day and the celestial
// pole offsets, as the IERS publishes them in its `finals2000A` files (IERS Rapid Service /
// Prediction Centre, readme.finals2000A), interpolated to an epoch.
//
// When to use: the GCRF <-> ITRF conversion needs them to be better than about half a kilometre.
// With no table loaded every parameter is zero, which costs, at the Earth's surface, up to
// ~400 m along the equator (|UT1 - UTC| < 0.9 s times 465 m/s), ~10 m from polar motion
// (|x_p|, |y_p| < 0.5") and a few centimetres from dX/dY; see frames_test.cpp, which measures it.
// GCRF <-> TEME and EME2000 do not use EOP.
#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "argus/astro/time.hpp"

namespace argus::astro {

// Thrown for an unreadable or malformed EOP file; the message names the file and the line.
class EopError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One set of parameters at an instant. Angles in radians, times in seconds.
struct EarthOrientationParameters {
  double x_pole_rad = 0.0;       // polar motion x_p
  double y_pole_rad = 0.0;       // polar motion y_p
  double ut1_minus_utc_s = 0.0;  // UT1 - UTC
  double length_of_day_s = 0.0;  // excess length of day (LOD), e.g. 0.0015 s
  double dx_cip_rad = 0.0;       // celestial pole offset dX w.r.t. IAU 2006/2000A
  double dy_cip_rad = 0.0;       // celestial pole offset dY w.r.t. IAU 2006/2000A
};

// A table of daily EOP, interpolated linearly in time (UT1 - UTC through UT1 - TAI, so that a
// leap second does not smear). Outside the table the nearest end value holds: the file carries a
// year of predictions, and an end value is a better guess than zero.
class EarthOrientation {
 public:
  EarthOrientation() = default;

  // Reads an IERS finals2000A file (fixed columns: MJD in 8-15, x_p 19-27 ", y_p 38-46 ",
  // UT1-UTC 59-68 s, LOD 80-86 ms, dX 98-106 mas, dY 117-125 mas; Bulletin A values). Lines whose
  // polar motion or UT1 - UTC are blank (the end of the predictions) are skipped; a blank LOD or
  // dX/dY reads as zero. Throws EopError naming `path` and the line for anything else.
  static EarthOrientation from_finals2000a_file(const std::string& path);
  // The same from the text of such a file; `source_name` is used in error messages.
  static EarthOrientation from_finals2000a_text(std::string_view text,
                                                std::string_view source_name = "finals2000A");

  // Interpolated parameters at `epoch`; all zero for an empty table.
  EarthOrientationParameters at(Epoch epoch) const;

  bool empty() const { return rows_.empty(); }
  std::size_t size() const { return rows_.size(); }
  // MJD (UTC) of the first and last rows; 0 for an empty table.
  double first_mjd() const { return rows_.empty() ? 0.0 : rows_.front().mjd_utc; }
  double last_mjd() const { return rows_.empty() ? 0.0 : rows_.back().mjd_utc; }

  // The process-wide table used by to_gcrf/from_gcrf (frames.hpp). install() replaces it
  // (thread-safe; conversions in flight finish with the table they started with); clear()
  // returns to zero EOP.
  static void install(EarthOrientation table);
  static void clear();
  static std::shared_ptr<const EarthOrientation> installed();
  // Parameters from the installed table (zero when none).
  static EarthOrientationParameters current(Epoch epoch);

 private:
  struct Row {
    double mjd_utc = 0.0;
    double x_pole_rad = 0.0;
    double y_pole_rad = 0.0;
    double ut1_minus_tai_s = 0.0;
    double length_of_day_s = 0.0;
    double dx_cip_rad = 0.0;
    double dy_cip_rad = 0.0;
  };
  std::vector<Row> rows_;
};

}  // namespace argus::astro
