#pragma once
// Maneuver report JSON Lines (DESIGN.md, "File contract: maneuver report JSON Lines") and track
// event JSON Lines (`argus detect --events`).
//
// A report line carries every DESIGN.md member: report_id, object_id, detected_between (two UTC
// epochs), model, burns (each {"start", "duration_s", "dv_rtn_mps", "accel_mps2" (null for an
// impulse), "sigma": {"start_s", "duration_s", "dv_rtn_mps", "dv_mps", "accel_mps2"}, every
// sigma member optional}), dv_total_mps, "sigma": {"dv_total_mps"} (an extension of DESIGN.md's
// contract, written only when estimated: the total's 1-sigma with the burns' correlations), fit
// {chi2_before, chi2_after, iterations, method}, alternatives [{model, dv_total_mps, chi2}],
// post_state (a state line without object_id, km and km/s) and confirmed. Any other top-level
// member ("detection", "reentry", ...) is kept verbatim in ManeuverReport::extensions and written
// back after the modelled ones. Members nested inside modelled objects that the codec does not
// know are ignored.
//
// Reading is strict: required members must be present with the right type, values in range
// (non-negative durations, chi-squares, sigmas, accelerations; a known model; 1 or 2 burns and at
// most 8 alternatives, the DDS bounds), or ParseError says which (see errors.hpp).
// format_report_line and parse_report_line round-trip exactly: every number bit for bit, epochs
// to the microsecond (they are written with Epoch::to_utc_iso(6)). The DOM functions agree with
// the line functions except that a double in km may differ from the SI value by one unit in the
// last place (see state_jsonl.hpp).
#include <string>
#include <string_view>

#include "argus/io/errors.hpp"
#include "argus/io/records.hpp"

namespace argus::io {

nlohmann::json report_to_json(const ManeuverReport& report);
ManeuverReport report_from_json(const nlohmann::json& j);  // throws ParseError
// One line, no trailing newline. Throws std::invalid_argument for a NaN or infinite number
// (JSON cannot carry them) or when `extensions` is not an object.
std::string format_report_line(const ManeuverReport& report);
ManeuverReport parse_report_line(std::string_view line);  // throws ParseError

// {"object_id", "epoch" (omitted when unknown), "kind", "reason", "detail", "source"}. Reading
// requires object_id (which may be empty: the input named no object) and a non-empty kind.
nlohmann::json event_to_json(const TrackEvent& event);
TrackEvent event_from_json(const nlohmann::json& j);  // throws ParseError
std::string format_event_line(const TrackEvent& event);
TrackEvent parse_event_line(std::string_view line);  // throws ParseError

}  // namespace argus::io
