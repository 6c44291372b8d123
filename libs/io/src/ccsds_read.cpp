// ODM semantics: the keyword tables of 502.0-B-3 (OPM tables 3-1..3-3, OMM 4-1..4-3, OEM
// 5-1..5-4) checked on RawMessage entries, values converted to SI; conversions to Argus records.
#include <charconv>
#include <cmath>
#include <set>
#include <string>
#include <system_error>

#include "ccsds_detail.hpp"

namespace argus::io {
namespace detail {
namespace {

using Entries = std::vector<RawEntry>;

bool equals_ignoring_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto up = [](char c) { return c >= 'a' && c <= 'z' ? static_cast<char>(c - 32) : c; };
    if (up(a[i]) != up(b[i])) return false;
  }
  return true;
}

// The units a keyword's value is in (table 3-3, 4-3, 5-4); nullptr for unitless values.
const char* units_of(std::string_view keyword) {
  struct Row {
    std::string_view keyword;
    const char* units;
  };
  static constexpr Row kRows[] = {
      {"X", "km"},
      {"Y", "km"},
      {"Z", "km"},
      {"X_DOT", "km/s"},
      {"Y_DOT", "km/s"},
      {"Z_DOT", "km/s"},
      {"X_DDOT", "km/s**2"},
      {"Y_DDOT", "km/s**2"},
      {"Z_DDOT", "km/s**2"},
      {"SEMI_MAJOR_AXIS", "km"},
      {"INCLINATION", "deg"},
      {"RA_OF_ASC_NODE", "deg"},
      {"ARG_OF_PERICENTER", "deg"},
      {"TRUE_ANOMALY", "deg"},
      {"MEAN_ANOMALY", "deg"},
      {"GM", "km**3/s**2"},
      {"MASS", "kg"},
      {"SOLAR_RAD_AREA", "m**2"},
      {"DRAG_AREA", "m**2"},
      {"MAN_DURATION", "s"},
      {"MAN_DELTA_MASS", "kg"},
      {"MAN_DV_1", "km/s"},
      {"MAN_DV_2", "km/s"},
      {"MAN_DV_3", "km/s"},
      {"MEAN_MOTION", "rev/day"},
      {"MEAN_MOTION_DOT", "rev/day**2"},
      {"MEAN_MOTION_DDOT", "rev/day**3"},
      {"BSTAR", "1/ER"},
      {"BTERM", "m**2/kg"},
      {"AGOM", "m**2/kg"},
  };
  for (const Row& row : kRows) {
    if (row.keyword == keyword) return row.units;
  }
  return nullptr;
}

// Position-position terms are km**2, position-velocity km**2/s, velocity-velocity km**2/s**2.
const char* covariance_units(std::size_t index) {
  std::size_t row = 0;
  while ((row + 1) * (row + 2) / 2 <= index) ++row;
  const std::size_t column = index - row * (row + 1) / 2;
  if (row < 3) return "km**2";
  return column < 3 ? "km**2/s" : "km**2/s**2";
}

void check_units(const RawEntry& entry, const char* expected) {
  if (entry.units.empty()) return;
  if (expected == nullptr) {
    // Dimensionless values may say so.
    if (entry.units == "n/a" || entry.units == "N/A") return;
    fail(ccsds_reason::kBadUnits, entry.keyword, entry.line,
         "[" + entry.units + "] given for a dimensionless value");
  }
  if (!equals_ignoring_case(entry.units, expected)) {
    fail(ccsds_reason::kBadUnits, entry.keyword, entry.line,
         "units [" + entry.units + "], expected [" + expected + "]");
  }
}

// A number in the table's units times 10^shift (km -> m: 3).
double number(const RawEntry& entry, int shift) {
  check_units(entry, units_of(entry.keyword));
  return parse_scaled_number(entry, shift);
}

double non_negative(const RawEntry& entry, int shift) {
  const double value = number(entry, shift);
  if (value < 0.0) {
    fail(ccsds_reason::kBadValue, entry.keyword, entry.line,
         "\"" + entry.value + "\" must not be negative");
  }
  return value;
}

int integer(const RawEntry& entry) {
  check_units(entry, nullptr);
  int value = 0;
  const char* begin = entry.value.data();
  const char* end = begin + entry.value.size();
  if (begin != end && *begin == '+') ++begin;
  const auto [stop, ec] = std::from_chars(begin, end, value);
  if (begin == end || ec != std::errc() || stop != end) {
    fail(ccsds_reason::kBadNumber, entry.keyword, entry.line,
         "\"" + entry.value.substr(0, 40) + "\" is not an integer");
  }
  return value;
}

const std::string& text(const RawEntry& entry) {
  if (!entry.units.empty()) {
    fail(ccsds_reason::kBadUnits, entry.keyword, entry.line,
         "[" + entry.units + "] given for a text value");
  }
  if (entry.value.empty()) {
    fail(ccsds_reason::kBadValue, entry.keyword, entry.line, "a value is required (7.5.1)");
  }
  return entry.value;
}

// Keyword -> entry of one block, refusing duplicates and keywords outside `allowed`.
class Block {
 public:
  Block(const char* name, std::size_t line) : name_(name), line_(line) {}
  void add(const RawEntry& entry) {
    if (!entries_.emplace(entry.keyword, &entry).second) {
      fail(ccsds_reason::kDuplicateKeyword, entry.keyword, entry.line,
           "appears twice in the " + std::string(name_));
    }
    if (line_ == 0) line_ = entry.line;
  }
  const RawEntry* find(std::string_view keyword) const {
    const auto it = entries_.find(std::string(keyword));
    return it == entries_.end() ? nullptr : it->second;
  }
  const RawEntry& required(std::string_view keyword) const {
    const RawEntry* entry = find(keyword);
    if (entry == nullptr) {
      fail(ccsds_reason::kMissingKeyword, keyword, line_,
           std::string(keyword) + " is mandatory in the " + name_);
    }
    return *entry;
  }
  bool empty() const { return entries_.empty(); }
  std::size_t line() const { return line_; }
  std::vector<std::string> comments;

 private:
  const char* name_;
  std::size_t line_;
  std::map<std::string, const RawEntry*> entries_;
};

astro::TimeScale time_system(const RawEntry& entry) {
  const std::string& value = text(entry);
  if (value == "UTC") return astro::TimeScale::UTC;
  if (value == "TAI") return astro::TimeScale::TAI;
  if (value == "TT") return astro::TimeScale::TT;
  if (value == "GPS") return astro::TimeScale::GPS;
  fail(ccsds_reason::kTimeSystem, entry.keyword, entry.line,
       "\"" + value.substr(0, 40) + "\" is not a time system Argus reads (UTC, TAI, TT, GPS)");
}

CcsdsHeader build_header(const RawMessage& raw) {
  CcsdsHeader header;
  const RawEntry& version = raw.version;
  header.version = version.value;
  // "x.y" (table 3-1); 1.0 to 3.0 share the keywords read here.
  const bool version_ok = version.value.size() == 3 && version.value[1] == '.' &&
                          version.value[0] >= '1' && version.value[0] <= '3' &&
                          version.value[2] >= '0' && version.value[2] <= '9';
  if (!version_ok) {
    fail(ccsds_reason::kBadValue, version.keyword, version.line,
         "version \"" + version.value.substr(0, 20) + "\" is not one of 1.0 .. 3.x");
  }
  Block block("header", raw.header.empty() ? version.line : raw.header.front().line);
  for (const RawEntry& entry : raw.header) {
    if (entry.keyword == "COMMENT") {
      header.comments.push_back(entry.value);
      continue;
    }
    if (entry.keyword != "CLASSIFICATION" && entry.keyword != "CREATION_DATE" &&
        entry.keyword != "ORIGINATOR" && entry.keyword != "MESSAGE_ID") {
      fail(ccsds_reason::kUnknownKeyword, entry.keyword, entry.line, "not a header keyword");
    }
    block.add(entry);
  }
  header.creation_date = parse_odm_epoch(block.required("CREATION_DATE"), astro::TimeScale::UTC);
  header.originator = text(block.required("ORIGINATOR"));
  if (const RawEntry* e = block.find("CLASSIFICATION")) header.classification = text(*e);
  if (const RawEntry* e = block.find("MESSAGE_ID")) header.message_id = text(*e);
  return header;
}

// Metadata common to the three messages; `extra` lists the message's own keywords, which are
// returned in `extra_block` for the caller.
OdmMetadata build_metadata(const RawSegment& segment, std::initializer_list<std::string_view> extra,
                           Block& block) {
  static constexpr std::string_view kCommon[] = {"OBJECT_NAME", "OBJECT_ID",       "CENTER_NAME",
                                                 "REF_FRAME",   "REF_FRAME_EPOCH", "TIME_SYSTEM"};
  OdmMetadata metadata;
  for (const RawEntry& entry : segment.metadata) {
    if (entry.keyword == "COMMENT") {
      metadata.comments.push_back(entry.value);
      continue;
    }
    bool known = false;
    for (std::string_view k : kCommon) known = known || k == entry.keyword;
    for (std::string_view k : extra) known = known || k == entry.keyword;
    if (!known) {
      fail(ccsds_reason::kUnknownKeyword, entry.keyword, entry.line, "not a metadata keyword");
    }
    block.add(entry);
  }
  metadata.object_name = text(block.required("OBJECT_NAME"));
  metadata.object_id = text(block.required("OBJECT_ID"));
  const RawEntry& center = block.required("CENTER_NAME");
  metadata.center_name = text(center);
  metadata.center_name_line = center.line;
  const RawEntry& frame = block.required("REF_FRAME");
  metadata.ref_frame = text(frame);
  metadata.ref_frame_line = frame.line;
  metadata.time_system = time_system(block.required("TIME_SYSTEM"));
  if (const RawEntry* e = block.find("REF_FRAME_EPOCH")) {
    metadata.ref_frame_epoch = parse_odm_epoch(*e, metadata.time_system);
  }
  return metadata;
}

astro::Matrix6d covariance_matrix(const std::vector<const RawEntry*>& values) {
  astro::Matrix6d matrix = astro::Matrix6d::Zero();
  std::size_t index = 0;
  for (int row = 0; row < 6; ++row) {
    for (int column = 0; column <= row; ++column, ++index) {
      const RawEntry& entry = *values[index];
      check_units(entry, covariance_units(index));
      // km^2, km^2/s, km^2/s^2 -> m^2, m^2/s, m^2/s^2: a factor 10^6 for all three.
      const double value = parse_scaled_number(entry, 6);
      if (row == column && value < 0.0) {
        fail(ccsds_reason::kBadCovariance, entry.keyword, entry.line,
             "negative variance " + entry.value);
      }
      matrix(row, column) = value;
      matrix(column, row) = value;
    }
  }
  return matrix;
}

// OPM/OMM covariance from keyword entries: none or all 21 (table 3-3 heading).
std::optional<CcsdsCovariance> keyword_covariance(const Block& block) {
  std::vector<const RawEntry*> values;
  const RawEntry* first_missing = nullptr;
  std::string missing;
  for (const char* keyword : kCovarianceKeywords) {
    const RawEntry* entry = block.find(keyword);
    if (entry != nullptr) {
      values.push_back(entry);
    } else if (missing.empty()) {
      missing = keyword;
    }
  }
  (void)first_missing;
  if (block.empty()) return std::nullopt;
  if (!missing.empty()) {
    fail(ccsds_reason::kBadCovariance, missing, block.line(),
         "the covariance matrix needs all 21 terms; " + missing + " is missing");
  }
  CcsdsCovariance covariance;
  covariance.comments = block.comments;
  covariance.line_number = block.line();
  if (const RawEntry* frame = block.find("COV_REF_FRAME")) covariance.ref_frame = text(*frame);
  covariance.matrix = covariance_matrix(values);
  return covariance;
}

SpacecraftParameters spacecraft_parameters(const Block& block) {
  SpacecraftParameters p;
  p.comments = block.comments;
  if (const RawEntry* e = block.find("MASS")) p.mass_kg = non_negative(*e, 0);
  if (const RawEntry* e = block.find("SOLAR_RAD_AREA")) p.solar_rad_area_m2 = non_negative(*e, 0);
  if (const RawEntry* e = block.find("SOLAR_RAD_COEFF")) p.solar_rad_coeff = non_negative(*e, 0);
  if (const RawEntry* e = block.find("DRAG_AREA")) p.drag_area_m2 = non_negative(*e, 0);
  if (const RawEntry* e = block.find("DRAG_COEFF")) p.drag_coeff = non_negative(*e, 0);
  return p;
}

double eccentricity(const RawEntry& entry) {
  const double e = number(entry, 0);
  if (e < 0.0) fail(ccsds_reason::kBadValue, entry.keyword, entry.line, "negative eccentricity");
  return e;
}

bool is_covariance_keyword(std::string_view keyword) {
  if (keyword == "COV_REF_FRAME") return true;
  for (const char* k : kCovarianceKeywords) {
    if (keyword == k) return true;
  }
  return false;
}

template <std::size_t N>
bool in_set(std::string_view keyword, const std::string_view (&set)[N]) {
  for (std::string_view k : set) {
    if (k == keyword) return true;
  }
  return false;
}

constexpr std::string_view kStateKeys[] = {"EPOCH", "X", "Y", "Z", "X_DOT", "Y_DOT", "Z_DOT"};
constexpr std::string_view kKeplerKeys[] = {
    "SEMI_MAJOR_AXIS",   "ECCENTRICITY", "INCLINATION",  "RA_OF_ASC_NODE",
    "ARG_OF_PERICENTER", "TRUE_ANOMALY", "MEAN_ANOMALY", "GM"};
constexpr std::string_view kSpacecraftKeys[] = {"MASS", "SOLAR_RAD_AREA", "SOLAR_RAD_COEFF",
                                                "DRAG_AREA", "DRAG_COEFF"};
constexpr std::string_view kManeuverKeys[] = {
    "MAN_EPOCH_IGNITION", "MAN_DURATION", "MAN_DELTA_MASS", "MAN_REF_FRAME",
    "MAN_DV_1",           "MAN_DV_2",     "MAN_DV_3"};
constexpr std::string_view kMeanKeys[] = {
    "EPOCH",       "SEMI_MAJOR_AXIS", "MEAN_MOTION",       "ECCENTRICITY",
    "INCLINATION", "RA_OF_ASC_NODE",  "ARG_OF_PERICENTER", "MEAN_ANOMALY",
    "GM"};
constexpr std::string_view kTleKeys[] = {"EPHEMERIS_TYPE",
                                         "CLASSIFICATION_TYPE",
                                         "NORAD_CAT_ID",
                                         "ELEMENT_SET_NO",
                                         "REV_AT_EPOCH",
                                         "BSTAR",
                                         "BTERM",
                                         "MEAN_MOTION_DOT",
                                         "MEAN_MOTION_DDOT",
                                         "AGOM"};

OpmManeuver maneuver(const Block& block, astro::TimeScale scale) {
  OpmManeuver m;
  m.comments = block.comments;
  const RawEntry& ignition = block.required("MAN_EPOCH_IGNITION");
  m.line_number = ignition.line;
  m.epoch_ignition = parse_odm_epoch(ignition, scale);
  m.duration_s = non_negative(block.required("MAN_DURATION"), 0);
  const RawEntry& delta_mass = block.required("MAN_DELTA_MASS");
  m.delta_mass_kg = number(delta_mass, 0);
  // 502.0-B-3 table 3-3 says "< 0"; 502.0-B-2 writers put 0 when the mass is unknown.
  if (m.delta_mass_kg > 0.0) {
    fail(ccsds_reason::kBadValue, delta_mass.keyword, delta_mass.line,
         "a maneuver cannot add mass (" + delta_mass.value + " kg)");
  }
  m.ref_frame = text(block.required("MAN_REF_FRAME"));
  // km/s -> m/s.
  m.dv_mps = {number(block.required("MAN_DV_1"), 3), number(block.required("MAN_DV_2"), 3),
              number(block.required("MAN_DV_3"), 3)};
  return m;
}

}  // namespace

OpmMessage build_opm(const RawMessage& raw) {
  OpmMessage opm;
  opm.header = build_header(raw);
  const RawSegment& segment = raw.segments.front();
  Block meta("metadata", segment.line);
  opm.metadata = build_metadata(segment, {}, meta);
  const astro::TimeScale scale = opm.metadata.time_system;

  Block state("state vector", 0);
  Block kepler("Keplerian elements", 0);
  Block spacecraft("spacecraft parameters", 0);
  Block covariance("covariance matrix", 0);
  std::vector<Block> maneuvers;
  std::vector<std::string> pending;
  for (const RawEntry& entry : segment.data) {
    if (entry.keyword == "COMMENT") {
      pending.push_back(entry.value);
      continue;
    }
    Block* target = nullptr;
    if (in_set(entry.keyword, kStateKeys)) {
      target = &state;
    } else if (in_set(entry.keyword, kKeplerKeys)) {
      target = &kepler;
    } else if (in_set(entry.keyword, kSpacecraftKeys)) {
      target = &spacecraft;
    } else if (is_covariance_keyword(entry.keyword)) {
      target = &covariance;
    } else if (in_set(entry.keyword, kManeuverKeys)) {
      // MAN_EPOCH_IGNITION opens each maneuver block (table 3-3, "repeat for each maneuver").
      if (entry.keyword == "MAN_EPOCH_IGNITION") {
        maneuvers.emplace_back("maneuver block", entry.line);
      } else if (maneuvers.empty()) {
        fail(ccsds_reason::kMissingKeyword, "MAN_EPOCH_IGNITION", entry.line,
             "a maneuver block starts with MAN_EPOCH_IGNITION");
      }
      target = &maneuvers.back();
    } else if (entry.keyword.rfind("USER_DEFINED_", 0) == 0 && entry.keyword.size() > 13) {
      if (!opm.user_defined.emplace(entry.keyword.substr(13), entry.value).second) {
        fail(ccsds_reason::kDuplicateKeyword, entry.keyword, entry.line, "appears twice");
      }
      continue;
    } else {
      fail(ccsds_reason::kUnknownKeyword, entry.keyword, entry.line,
           "not an OPM data keyword (table 3-3)");
    }
    if (target->empty()) {
      target->comments = std::move(pending);
      pending.clear();
    } else {
      for (std::string& c : pending) target->comments.push_back(std::move(c));
      pending.clear();
    }
    target->add(entry);
  }

  if (state.empty()) {
    fail(ccsds_reason::kMissingKeyword, "EPOCH", segment.line, "the OPM has no state vector");
  }
  const RawEntry& epoch = state.required("EPOCH");
  opm.epoch_line = epoch.line;
  opm.state_comments = state.comments;
  opm.state.epoch = parse_odm_epoch(epoch, scale);
  for (int axis = 0; axis < 3; ++axis) {
    opm.state.position_m[axis] = number(state.required(kStateFields[1 + axis]), 3);
    opm.state.velocity_mps[axis] = number(state.required(kStateFields[4 + axis]), 3);
  }
  if (!kepler.empty()) {
    OpmKeplerianElements k;
    k.comments = kepler.comments;
    k.semi_major_axis_m = number(kepler.required("SEMI_MAJOR_AXIS"), 3);
    k.eccentricity = eccentricity(kepler.required("ECCENTRICITY"));
    k.inclination_deg = number(kepler.required("INCLINATION"), 0);
    k.raan_deg = number(kepler.required("RA_OF_ASC_NODE"), 0);
    k.arg_pericenter_deg = number(kepler.required("ARG_OF_PERICENTER"), 0);
    const RawEntry* nu = kepler.find("TRUE_ANOMALY");
    const RawEntry* mean = kepler.find("MEAN_ANOMALY");
    if ((nu == nullptr) == (mean == nullptr)) {
      fail(nu == nullptr ? ccsds_reason::kMissingKeyword : ccsds_reason::kDuplicateKeyword,
           "TRUE_ANOMALY", kepler.line(),
           "exactly one of TRUE_ANOMALY and MEAN_ANOMALY is required");
    }
    if (nu != nullptr) k.true_anomaly_deg = number(*nu, 0);
    if (mean != nullptr) k.mean_anomaly_deg = number(*mean, 0);
    // km^3/s^2 -> m^3/s^2.
    k.gm_m3ps2 = non_negative(kepler.required("GM"), 9);
    opm.keplerian = std::move(k);
  }
  opm.spacecraft = spacecraft_parameters(spacecraft);
  opm.covariance = keyword_covariance(covariance);
  for (const Block& block : maneuvers) opm.maneuvers.push_back(maneuver(block, scale));
  // Comments after the last block stay with it, as they were written.
  if (!pending.empty()) {
    if (!opm.maneuvers.empty()) {
      for (std::string& c : pending) opm.maneuvers.back().comments.push_back(std::move(c));
    } else {
      for (std::string& c : pending) opm.state_comments.push_back(std::move(c));
    }
  }
  return opm;
}

OmmMessage build_omm(const RawMessage& raw) {
  OmmMessage omm;
  omm.header = build_header(raw);
  const RawSegment& segment = raw.segments.front();
  Block meta("metadata", segment.line);
  omm.metadata = build_metadata(segment, {"MEAN_ELEMENT_THEORY"}, meta);
  omm.mean_element_theory = text(meta.required("MEAN_ELEMENT_THEORY"));
  const astro::TimeScale scale = omm.metadata.time_system;

  Block mean("mean elements", 0);
  Block spacecraft("spacecraft parameters", 0);
  Block tle("TLE parameters", 0);
  Block covariance("covariance matrix", 0);
  std::vector<std::string> pending;
  for (const RawEntry& entry : segment.data) {
    if (entry.keyword == "COMMENT") {
      pending.push_back(entry.value);
      continue;
    }
    Block* target = nullptr;
    if (in_set(entry.keyword, kMeanKeys)) {
      target = &mean;
    } else if (in_set(entry.keyword, kSpacecraftKeys)) {
      target = &spacecraft;
    } else if (in_set(entry.keyword, kTleKeys)) {
      target = &tle;
    } else if (is_covariance_keyword(entry.keyword)) {
      target = &covariance;
    } else if (entry.keyword.rfind("USER_DEFINED_", 0) == 0 && entry.keyword.size() > 13) {
      if (!omm.user_defined.emplace(entry.keyword.substr(13), entry.value).second) {
        fail(ccsds_reason::kDuplicateKeyword, entry.keyword, entry.line, "appears twice");
      }
      continue;
    } else {
      fail(ccsds_reason::kUnknownKeyword, entry.keyword, entry.line,
           "not an OMM data keyword (table 4-3)");
    }
    for (std::string& c : pending) target->comments.push_back(std::move(c));
    pending.clear();
    target->add(entry);
  }
  if (mean.empty()) {
    fail(ccsds_reason::kMissingKeyword, "EPOCH", segment.line, "the OMM has no mean elements");
  }
  const RawEntry& epoch = mean.required("EPOCH");
  omm.epoch_line = epoch.line;
  omm.mean.comments = mean.comments;
  omm.mean.epoch = parse_odm_epoch(epoch, scale);
  const RawEntry* sma = mean.find("SEMI_MAJOR_AXIS");
  const RawEntry* n = mean.find("MEAN_MOTION");
  if ((sma == nullptr) == (n == nullptr)) {
    fail(sma == nullptr ? ccsds_reason::kMissingKeyword : ccsds_reason::kDuplicateKeyword,
         "MEAN_MOTION", mean.line(), "exactly one of SEMI_MAJOR_AXIS and MEAN_MOTION is required");
  }
  if (sma != nullptr) omm.mean.semi_major_axis_m = number(*sma, 3);
  if (n != nullptr) omm.mean.mean_motion_revpd = non_negative(*n, 0);
  omm.mean.eccentricity = eccentricity(mean.required("ECCENTRICITY"));
  omm.mean.inclination_deg = number(mean.required("INCLINATION"), 0);
  omm.mean.raan_deg = number(mean.required("RA_OF_ASC_NODE"), 0);
  omm.mean.arg_pericenter_deg = number(mean.required("ARG_OF_PERICENTER"), 0);
  omm.mean.mean_anomaly_deg = number(mean.required("MEAN_ANOMALY"), 0);
  if (const RawEntry* gm = mean.find("GM")) omm.mean.gm_m3ps2 = non_negative(*gm, 9);
  omm.spacecraft = spacecraft_parameters(spacecraft);
  if (!tle.empty()) {
    OmmTleParameters t;
    t.comments = tle.comments;
    if (const RawEntry* e = tle.find("EPHEMERIS_TYPE")) t.ephemeris_type = integer(*e);
    if (const RawEntry* e = tle.find("CLASSIFICATION_TYPE")) {
      if (e->value.size() != 1) {
        fail(ccsds_reason::kBadValue, e->keyword, e->line, "one character expected (U, C, S)");
      }
      t.classification_type = e->value[0];
    }
    if (const RawEntry* e = tle.find("NORAD_CAT_ID")) {
      const int id = integer(*e);
      // "an integer of up to nine digits" (table 4-3).
      if (id < 0 || id > 999999999) {
        fail(ccsds_reason::kBadValue, e->keyword, e->line, "not a catalog number");
      }
      t.norad_cat_id = static_cast<std::uint32_t>(id);
    }
    if (const RawEntry* e = tle.find("ELEMENT_SET_NO")) t.element_set_no = integer(*e);
    if (const RawEntry* e = tle.find("REV_AT_EPOCH")) t.rev_at_epoch = integer(*e);
    if (const RawEntry* e = tle.find("BSTAR")) t.bstar_per_earth_radii = number(*e, 0);
    if (const RawEntry* e = tle.find("BTERM")) t.bterm_m2kg = number(*e, 0);
    if (const RawEntry* e = tle.find("MEAN_MOTION_DOT")) t.mean_motion_dot_revpd2 = number(*e, 0);
    if (const RawEntry* e = tle.find("MEAN_MOTION_DDOT")) t.mean_motion_ddot_revpd3 = number(*e, 0);
    if (const RawEntry* e = tle.find("AGOM")) t.agom_m2kg = number(*e, 0);
    omm.tle = std::move(t);
  }
  omm.covariance = keyword_covariance(covariance);
  if (omm.covariance && !pending.empty()) {
    for (std::string& c : pending) omm.covariance->comments.push_back(std::move(c));
  }
  return omm;
}

OemMessage build_oem(const RawMessage& raw) {
  OemMessage oem;
  oem.header = build_header(raw);
  if (raw.segments.empty()) {
    fail(ccsds_reason::kMissingKeyword, "META_START", raw.version.line,
         "an OEM needs at least one segment (META_START ... META_STOP and data lines)");
  }
  for (const RawSegment& segment : raw.segments) {
    OemEphemeris out;
    out.line_number = segment.line;
    Block meta("metadata", segment.line);
    out.metadata = build_metadata(segment,
                                  {"START_TIME", "USEABLE_START_TIME", "USEABLE_STOP_TIME",
                                   "STOP_TIME", "INTERPOLATION", "INTERPOLATION_DEGREE"},
                                  meta);
    const astro::TimeScale scale = out.metadata.time_system;
    out.start_time = parse_odm_epoch(meta.required("START_TIME"), scale);
    const RawEntry& stop_entry = meta.required("STOP_TIME");
    out.stop_time = parse_odm_epoch(stop_entry, scale);
    if (out.stop_time < out.start_time) {
      fail(ccsds_reason::kEpochOrder, "STOP_TIME", stop_entry.line, "STOP_TIME before START_TIME");
    }
    if (const RawEntry* e = meta.find("USEABLE_START_TIME")) {
      out.useable_start_time = parse_odm_epoch(*e, scale);
    }
    if (const RawEntry* e = meta.find("USEABLE_STOP_TIME")) {
      out.useable_stop_time = parse_odm_epoch(*e, scale);
    }
    if (const RawEntry* e = meta.find("INTERPOLATION")) out.interpolation = text(*e);
    if (const RawEntry* e = meta.find("INTERPOLATION_DEGREE")) {
      out.interpolation_degree = integer(*e);
      if (*out.interpolation_degree < 0) {
        fail(ccsds_reason::kBadValue, e->keyword, e->line, "negative interpolation degree");
      }
    }
    for (const RawEntry& comment : segment.data) out.data_comments.push_back(comment.value);
    if (segment.states.empty()) {
      fail(ccsds_reason::kMissingKeyword, "EPOCH", segment.line,
           "the segment has no ephemeris data lines");
    }
    out.states.reserve(segment.states.size());
    out.state_lines.reserve(segment.states.size());
    const std::size_t width = segment.states.front().values.size();
    for (const RawStateLine& line : segment.states) {
      const auto& v = line.values;
      if (v.size() != 7 && v.size() != 10) {
        fail(ccsds_reason::kSyntax, "stateVector", line.line,
             "a state has EPOCH, X, Y, Z, X_DOT, Y_DOT, Z_DOT and optionally X_DDOT, Y_DDOT, "
             "Z_DDOT; this one has " +
                 std::to_string(v.size()) + " values");
      }
      if (v.size() != width) {
        fail(ccsds_reason::kSyntax, v.size() == 10 ? "X_DDOT" : "Z_DOT", line.line,
             "accelerations on some data lines of the segment and not on others");
      }
      for (std::size_t k = 0; k < v.size(); ++k) {
        if (v[k].keyword != kStateFields[k]) {
          fail(ccsds_reason::kUnknownKeyword, v[k].keyword, v[k].line,
               "expected <" + std::string(kStateFields[k]) + "> here");
        }
      }
      astro::CartesianState state;
      state.epoch = parse_odm_epoch(v[0], scale);
      if (!out.states.empty() && !(out.states.back().epoch < state.epoch)) {
        fail(ccsds_reason::kEpochOrder, "EPOCH", v[0].line,
             "epoch " + v[0].value + " does not follow the previous data line's");
      }
      if (state.epoch < out.start_time || out.stop_time < state.epoch) {
        fail(ccsds_reason::kEpochOrder, "EPOCH", v[0].line,
             "epoch " + v[0].value + " is outside START_TIME..STOP_TIME");
      }
      for (int axis = 0; axis < 3; ++axis) {
        state.position_m[axis] = number(v[static_cast<std::size_t>(1 + axis)], 3);
        state.velocity_mps[axis] = number(v[static_cast<std::size_t>(4 + axis)], 3);
      }
      if (v.size() == 10) {
        Eigen::Vector3d a;
        for (int axis = 0; axis < 3; ++axis)
          a[axis] = number(v[static_cast<std::size_t>(7 + axis)], 3);
        out.accelerations_mps2.push_back(a);
      }
      out.states.push_back(state);
      out.state_lines.push_back(v[0].line);
    }
    for (const RawCovariance& raw_covariance : segment.covariances) {
      CcsdsCovariance c;
      c.line_number = raw_covariance.line;
      Block block("covariance matrix", raw_covariance.line);
      for (const RawEntry& entry : raw_covariance.entries) {
        if (entry.keyword == "COMMENT") {
          c.comments.push_back(entry.value);
        } else {
          block.add(entry);
        }
      }
      c.epoch = parse_odm_epoch(block.required("EPOCH"), scale);
      if (const RawEntry* frame = block.find("COV_REF_FRAME")) c.ref_frame = text(*frame);
      if (raw_covariance.values.size() != 21) {
        fail(
            ccsds_reason::kBadCovariance,
            raw_covariance.values.size() < 21 ? kCovarianceKeywords[raw_covariance.values.size()]
                                              : "",
            raw_covariance.values.empty() ? raw_covariance.line : raw_covariance.values.back().line,
            "a covariance matrix has 21 terms (lower triangle), this one has " +
                std::to_string(raw_covariance.values.size()));
      }
      std::vector<const RawEntry*> values;
      for (std::size_t k = 0; k < 21; ++k) {
        if (raw_covariance.values[k].keyword != kCovarianceKeywords[k]) {
          fail(ccsds_reason::kBadCovariance, raw_covariance.values[k].keyword,
               raw_covariance.values[k].line,
               "expected " + std::string(kCovarianceKeywords[k]) + " here");
        }
        values.push_back(&raw_covariance.values[k]);
      }
      c.matrix = covariance_matrix(values);
      out.covariances.push_back(std::move(c));
    }
    oem.segments.push_back(std::move(out));
  }
  return oem;
}

}  // namespace detail

namespace {

std::vector<detail::RawMessage> lex(std::string_view text) {
  return detail::looks_like_xml(text) ? detail::lex_xml(text) : detail::lex_kvn(text);
}

OdmMessage build(const detail::RawMessage& raw) {
  switch (raw.kind) {
    case detail::OdmKind::Opm:
      return detail::build_opm(raw);
    case detail::OdmKind::Omm:
      return detail::build_omm(raw);
    case detail::OdmKind::Oem:
      break;
  }
  return detail::build_oem(raw);
}

template <typename Message>
Message single(std::string_view text, detail::OdmKind kind, const char* name) {
  std::vector<detail::RawMessage> raws = lex(text);
  if (raws.size() != 1 || raws.front().kind != kind) {
    detail::fail(ccsds_reason::kWrongMessage, "", raws.front().version.line,
                 std::string("expected one ") + name + ", found " + std::to_string(raws.size()) +
                     " message(s), the first an " +
                     (raws.front().kind == detail::OdmKind::Opm   ? "OPM"
                      : raws.front().kind == detail::OdmKind::Omm ? "OMM"
                                                                  : "OEM"));
  }
  return std::get<Message>(build(raws.front()));
}

}  // namespace

std::vector<OdmMessage> parse_odm_document(std::string_view text) {
  std::vector<OdmMessage> messages;
  for (const detail::RawMessage& raw : lex(text)) messages.push_back(build(raw));
  return messages;
}

OpmMessage parse_opm(std::string_view text) {
  return single<OpmMessage>(text, detail::OdmKind::Opm, "OPM");
}
OmmMessage parse_omm(std::string_view text) {
  return single<OmmMessage>(text, detail::OdmKind::Omm, "OMM");
}
OemMessage parse_oem(std::string_view text) {
  return single<OemMessage>(text, detail::OdmKind::Oem, "OEM");
}

// ---------------------------------------------------------------------------------------------
// Frames and conversions

std::optional<astro::Frame> odm_frame(std::string_view ref_frame) {
  if (ref_frame == "GCRF" || ref_frame == "ICRF") return astro::Frame::GCRF;
  if (ref_frame == "EME2000" || ref_frame == "J2000") return astro::Frame::EME2000;
  if (ref_frame == "TEME") return astro::Frame::TEME;
  // ITRF, ITRF2000, ITRF-97, ITRF1997, ITRF93...: every ITRS realisation (annex B4 registry).
  if (ref_frame.substr(0, 4) == "ITRF") {
    std::string_view rest = ref_frame.substr(4);
    if (!rest.empty() && rest.front() == '-') rest.remove_prefix(1);
    bool digits = rest.size() == 0 || rest.size() == 2 || rest.size() == 4;
    for (char c : rest) digits = digits && c >= '0' && c <= '9';
    if (digits && !(ref_frame.size() == 5)) return astro::Frame::ITRF;
  }
  return std::nullopt;
}

astro::Frame earth_frame(const OdmMetadata& metadata) {
  std::string center;
  for (char c : metadata.center_name)
    center += c >= 'a' && c <= 'z' ? static_cast<char>(c - 32) : c;
  if (center != "EARTH") {
    throw CcsdsError(ccsds_reason::kCenter, "CENTER_NAME", metadata.center_name_line,
                     "\"" + metadata.center_name.substr(0, 40) +
                         "\": Argus reads only Earth-centred states (CENTER_NAME = EARTH)");
  }
  const auto frame = odm_frame(metadata.ref_frame);
  if (!frame) {
    throw CcsdsError(ccsds_reason::kFrame, "REF_FRAME", metadata.ref_frame_line,
                     "\"" + metadata.ref_frame.substr(0, 40) +
                         "\" is not a frame Argus converts (GCRF, ICRF, EME2000, TEME, ITRF...)");
  }
  return *frame;
}

namespace {

void check_covariance_frame(const CcsdsCovariance& covariance, astro::Frame frame) {
  if (covariance.ref_frame.empty()) return;
  const auto cov_frame = odm_frame(covariance.ref_frame);
  if (!cov_frame || *cov_frame != frame) {
    throw CcsdsError(ccsds_reason::kFrame, "COV_REF_FRAME", covariance.line_number,
                     "covariance in \"" + covariance.ref_frame.substr(0, 40) +
                         "\", not in REF_FRAME: Argus does not rotate covariances on input");
  }
}

std::optional<double> ratio(const std::optional<double>& coefficient,
                            const std::optional<double>& area, const std::optional<double>& mass) {
  if (!coefficient || !area || !mass || *mass <= 0.0) return std::nullopt;
  return *coefficient * *area / *mass;
}

}  // namespace

StateRecord to_state_record(const OpmMessage& opm) {
  StateRecord record;
  record.frame = earth_frame(opm.metadata);
  record.object_id = opm.metadata.object_id;
  if (record.object_id.size() > kMaxObjectIdLength) {
    throw CcsdsError(reason::kObjectIdTooLong, "OBJECT_ID", opm.metadata.ref_frame_line,
                     "OBJECT_ID longer than 64 bytes");
  }
  record.state = opm.state;
  if (opm.covariance) {
    check_covariance_frame(*opm.covariance, record.frame);
    record.covariance = opm.covariance->matrix;
  }
  record.drag_m2kg =
      ratio(opm.spacecraft.drag_coeff, opm.spacecraft.drag_area_m2, opm.spacecraft.mass_kg);
  record.srp_m2kg = ratio(opm.spacecraft.solar_rad_coeff, opm.spacecraft.solar_rad_area_m2,
                          opm.spacecraft.mass_kg);
  record.source = "CCSDS OPM " + opm.header.originator;
  record.epoch_scale = opm.metadata.time_system;
  return record;
}

std::vector<StateRecord> to_state_records(const OemMessage& oem) {
  std::vector<StateRecord> records;
  for (const OemEphemeris& segment : oem.segments) {
    const astro::Frame frame = earth_frame(segment.metadata);
    if (segment.metadata.object_id.size() > kMaxObjectIdLength) {
      throw CcsdsError(reason::kObjectIdTooLong, "OBJECT_ID", segment.line_number,
                       "OBJECT_ID longer than 64 bytes");
    }
    for (const CcsdsCovariance& c : segment.covariances) check_covariance_frame(c, frame);
    for (const astro::CartesianState& state : segment.states) {
      StateRecord record;
      record.object_id = segment.metadata.object_id;
      record.frame = frame;
      record.state = state;
      for (const CcsdsCovariance& c : segment.covariances) {
        if (c.epoch && *c.epoch == state.epoch) record.covariance = c.matrix;
      }
      record.source = "CCSDS OEM " + oem.header.originator;
      record.epoch_scale = segment.metadata.time_system;
      records.push_back(std::move(record));
    }
  }
  return records;
}

Tle to_tle(const OmmMessage& omm) {
  const std::size_t line = omm.epoch_line;
  if (omm.mean_element_theory != "SGP4" && omm.mean_element_theory != "SGP/SGP4") {
    throw CcsdsError(
        ccsds_reason::kTheory, "MEAN_ELEMENT_THEORY", line,
        "\"" + omm.mean_element_theory.substr(0, 40) + "\": only SGP4 mean elements map to a TLE");
  }
  if (earth_frame(omm.metadata) != astro::Frame::TEME) {
    throw CcsdsError(ccsds_reason::kFrame, "REF_FRAME", omm.metadata.ref_frame_line,
                     "SGP4 elements are in TEME (4.2.4.6)");
  }
  if (omm.metadata.time_system != astro::TimeScale::UTC) {
    throw CcsdsError(ccsds_reason::kTimeSystem, "TIME_SYSTEM", line,
                     "SGP4 elements are on UTC (4.2.4.6)");
  }
  if (!omm.mean.mean_motion_revpd) {
    throw CcsdsError(ccsds_reason::kMissingKeyword, "MEAN_MOTION", line,
                     "SGP4 elements need MEAN_MOTION (4.2.4.6)");
  }
  if (!omm.tle || !omm.tle->norad_cat_id || !omm.tle->bstar_per_earth_radii) {
    throw CcsdsError(ccsds_reason::kMissingKeyword,
                     !omm.tle || !omm.tle->norad_cat_id ? "NORAD_CAT_ID" : "BSTAR", line,
                     "an SGP4 OMM needs the TLE parameters NORAD_CAT_ID and BSTAR");
  }
  if (omm.mean.eccentricity >= 1.0) {
    throw CcsdsError(ccsds_reason::kBadValue, "ECCENTRICITY", line, "SGP4 needs e < 1");
  }
  Tle tle;
  tle.name = omm.metadata.object_name;
  tle.catalog_number = *omm.tle->norad_cat_id;
  tle.classification = omm.tle->classification_type;
  // OBJECT_ID "1995-025A" -> international designator "95025A" (the TLE's YYNNNP form).
  const std::string& id = omm.metadata.object_id;
  if (id.size() >= 9 && id[4] == '-') tle.international_designator = id.substr(2, 2) + id.substr(5);
  // Epoch -> year and fractional day of year on UTC.
  std::string iso;  // YYYY-MM-DDThh:mm:ss.fffffffffZ
  try {
    iso = omm.mean.epoch.to_utc_iso(9);
  } catch (const astro::TimeError& e) {
    throw CcsdsError(ccsds_reason::kBadEpoch, "EPOCH", line, e.what());
  }
  const int year = std::stoi(iso.substr(0, 4));
  const int month = std::stoi(iso.substr(5, 2));
  const int day = std::stoi(iso.substr(8, 2));
  const double seconds = std::stoi(iso.substr(11, 2)) * 3600.0 +
                         std::stoi(iso.substr(14, 2)) * 60.0 + std::stod(iso.substr(17, 12));
  static constexpr int kDaysBefore[12] = {0, 31, 59, 90, 120, 151, 181, 212, 243, 273, 304, 334};
  const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
  const int day_of_year = kDaysBefore[month - 1] + day + (leap && month > 2 ? 1 : 0);
  if (year < 1957 || year > 2056) {
    throw CcsdsError(ccsds_reason::kBadEpoch, "EPOCH", line,
                     "a TLE epoch year is 1957..2056 (two digits)");
  }
  tle.epoch_year = year;
  tle.epoch_day_of_year = day_of_year + seconds / 86400.0;
  tle.mean_motion_dot_revpd2 = omm.tle->mean_motion_dot_revpd2;
  tle.mean_motion_ddot_revpd3 = omm.tle->mean_motion_ddot_revpd3.value_or(0.0);
  tle.bstar_per_earth_radii = *omm.tle->bstar_per_earth_radii;
  tle.ephemeris_type = omm.tle->ephemeris_type;
  tle.element_set_number = omm.tle->element_set_no;
  tle.inclination_deg = omm.mean.inclination_deg;
  tle.raan_deg = omm.mean.raan_deg;
  tle.eccentricity = omm.mean.eccentricity;
  tle.arg_perigee_deg = omm.mean.arg_pericenter_deg;
  tle.mean_anomaly_deg = omm.mean.mean_anomaly_deg;
  tle.mean_motion_revpd = *omm.mean.mean_motion_revpd;
  tle.revolution_number = omm.tle->rev_at_epoch;
  tle.line_number = omm.epoch_line;
  return tle;
}

}  // namespace argus::io
