// CCSDS OEM 2.0 KVN writer (CCSDS 502.0-B-2 sect. 5 and 7; see oem.hpp for the layout).
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <string_view>

#include "argus/io/oem.hpp"

namespace argus::io {
namespace {

// 502.0-B-2 7.3.2: an OEM line must not exceed 254 characters (line end excluded).
constexpr std::size_t kMaxLineLength = 254;
// 7.5.6: a fixed-point number has 16 digits or fewer.
constexpr int kMaxFixedPointDigits = 16;
// Keywords are padded to the longest OEM metadata keyword, INTERPOLATION_DEGREE, so that the
// '=' signs line up (white space around '=' is not significant, 7.4.6).
constexpr int kKeywordWidth = 20;

void require(bool condition, const std::string& message) {
  if (!condition) throw std::invalid_argument("OEM: " + message);
}

// 7.3.4: only printable ASCII and blanks; no TAB, no line ends inside a value.
void require_printable(std::string_view text, std::string_view what) {
  for (const char c : text) {
    const auto code = static_cast<unsigned char>(c);
    require(code >= 0x20 && code <= 0x7E, std::string(what) +
                                              " holds a character outside printable ASCII (code " +
                                              std::to_string(code) + ")");
  }
}

void append_line(std::string& out, std::string line) {
  require(line.size() <= kMaxLineLength,
          "line longer than 254 characters: " + line.substr(0, 40) + "...");
  out += line;
  out += '\n';
}

// "KEYWORD              = value"; mandatory values must not be blank (7.5.1).
void append_keyword(std::string& out, std::string_view keyword, std::string_view value) {
  require_printable(value, keyword);
  require(value.find_first_not_of(' ') != std::string_view::npos,
          std::string(keyword) + " must not be empty");
  std::string line(keyword);
  if (line.size() < static_cast<std::size_t>(kKeywordWidth)) line.resize(kKeywordWidth, ' ');
  line += " = ";
  line += value;
  append_line(out, std::move(line));
}

// 7.8.5: every comment line starts with COMMENT and a space.
void append_comments(std::string& out, const std::vector<std::string>& comments) {
  for (const std::string& comment : comments) {
    require_printable(comment, "COMMENT");
    append_line(out, "COMMENT " + comment);
  }
}

// 7.5.10 "YYYY-MM-DDThh:mm:ss[.d->d]"; the optional 'Z' is left out so that the text reads the
// same under TIME_SYSTEM = UTC as in the blue book's examples.
std::string format_epoch(astro::Epoch epoch, int decimals) {
  std::string text = epoch.to_utc_iso(decimals);
  if (!text.empty() && text.back() == 'Z') text.pop_back();
  return text;
}

// Fixed-point with `decimals` digits after the point, fewer when the integer part would take
// the total past 16 digits (7.5.6); at least one digit after the point.
std::string format_fixed(double value, int decimals, std::string_view what) {
  require(std::isfinite(value), std::string(what) + " is not finite");
  for (int d = decimals; d >= 1; --d) {
    char buffer[64];
    const int length = std::snprintf(buffer, sizeof buffer, "%.*f", d, value);
    require(length > 0 && static_cast<std::size_t>(length) < sizeof buffer,
            std::string(what) + " does not fit a fixed-point number");
    int digits = 0;
    for (int i = 0; i < length; ++i) {
      if (buffer[i] >= '0' && buffer[i] <= '9') ++digits;
    }
    if (digits <= kMaxFixedPointDigits)
      return std::string(buffer, static_cast<std::size_t>(length));
  }
  throw std::invalid_argument("OEM: " + std::string(what) + " = " + std::to_string(value) +
                              " needs more than 16 digits");
}

}  // namespace

std::string oem_ref_frame(astro::Frame frame) {
  switch (frame) {
    case astro::Frame::GCRF:
      return "GCRF";
    case astro::Frame::EME2000:
      return "EME2000";
    case astro::Frame::TEME:
      return "TEME";
    case astro::Frame::ITRF:
      return "ITRF";
  }
  throw std::invalid_argument("OEM: unknown frame");
}

std::string format_oem_header(const OemHeader& header) {
  std::string out;
  append_keyword(out, "CCSDS_OEM_VERS", "2.0");
  // Header comments belong right after the version line (502.0-B-2 table 5-2, 7.8.9).
  append_comments(out, header.comments);
  append_keyword(out, "CREATION_DATE", format_epoch(header.creation_date, 0));
  append_keyword(out, "ORIGINATOR", header.originator);
  return out;
}

std::string format_oem_segment(const OemSegment& segment, const OemFormat& format) {
  require(format.epoch_decimals >= 0 && format.epoch_decimals <= 9, "epoch decimals must be 0..9");
  require(format.position_decimals >= 1 && format.velocity_decimals >= 1,
          "position and velocity need at least one decimal (7.5.6)");
  require(!segment.states.empty(), "segment of " + segment.object_id + " has no states");

  // Data lines first: they check the epoch order on the text as written, and give START_TIME
  // and STOP_TIME.
  std::string data;
  std::string previous_epoch;
  for (const astro::CartesianState& state : segment.states) {
    std::string epoch = format_epoch(state.epoch, format.epoch_decimals);
    // Same-width ISO texts order as the instants do; equal texts would be a repeated time tag
    // inside one block, which an interpolator cannot use (5.2.4.4 allows repeats only across
    // blocks).
    require(previous_epoch.empty() || epoch > previous_epoch,
            "epochs of " + segment.object_id + " do not strictly increase at " + epoch);
    std::string line = epoch;
    for (int axis = 0; axis < 3; ++axis) {
      line += ' ';
      line += format_fixed(state.position_m[axis] * 1e-3, format.position_decimals, "position");
    }
    for (int axis = 0; axis < 3; ++axis) {
      line += ' ';
      line += format_fixed(state.velocity_mps[axis] * 1e-3, format.velocity_decimals, "velocity");
    }
    append_line(data, std::move(line));
    previous_epoch = std::move(epoch);
  }

  const astro::Epoch start = segment.states.front().epoch;
  const astro::Epoch stop = segment.states.back().epoch;
  if (segment.useable_start) {
    require(*segment.useable_start >= start && *segment.useable_start <= stop,
            "USEABLE_START_TIME outside START_TIME..STOP_TIME");
  }
  if (segment.useable_stop) {
    require(*segment.useable_stop >= start && *segment.useable_stop <= stop,
            "USEABLE_STOP_TIME outside START_TIME..STOP_TIME");
  }
  if (segment.useable_start && segment.useable_stop) {
    require(*segment.useable_start <= *segment.useable_stop,
            "USEABLE_START_TIME after USEABLE_STOP_TIME");
  }

  // Metadata in the order of 502.0-B-2 table 5-3.
  std::string out;
  append_line(out, "META_START");
  append_comments(out, segment.metadata_comments);
  append_keyword(out, "OBJECT_NAME", segment.object_name);
  append_keyword(out, "OBJECT_ID", segment.object_id);
  append_keyword(out, "CENTER_NAME", segment.center_name);
  append_keyword(out, "REF_FRAME", oem_ref_frame(segment.frame));
  append_keyword(out, "TIME_SYSTEM", "UTC");
  append_keyword(out, "START_TIME", format_epoch(start, format.epoch_decimals));
  if (segment.useable_start) {
    append_keyword(out, "USEABLE_START_TIME",
                   format_epoch(*segment.useable_start, format.epoch_decimals));
  }
  if (segment.useable_stop) {
    append_keyword(out, "USEABLE_STOP_TIME",
                   format_epoch(*segment.useable_stop, format.epoch_decimals));
  }
  append_keyword(out, "STOP_TIME", format_epoch(stop, format.epoch_decimals));
  if (segment.interpolation) {
    // INTERPOLATION_DEGREE is mandatory with INTERPOLATION (table 5-3, "C").
    require(segment.interpolation->degree >= 1, "INTERPOLATION_DEGREE must be >= 1");
    append_keyword(out, "INTERPOLATION", segment.interpolation->method);
    append_keyword(out, "INTERPOLATION_DEGREE", std::to_string(segment.interpolation->degree));
  }
  append_line(out, "META_STOP");
  // Comments may open the ephemeris data section (7.8.9), never sit between data lines.
  append_comments(out, segment.data_comments);
  out += '\n';
  out += data;
  return out;
}

std::string format_oem(const OemHeader& header, const std::vector<OemSegment>& segments,
                       const OemFormat& format) {
  require(!segments.empty(), "a message needs at least one segment");
  std::string out = format_oem_header(header);
  for (const OemSegment& segment : segments) {
    out += '\n';
    out += format_oem_segment(segment, format);
  }
  return out;
}

namespace {

// XML text content: the five predefined entities (XML 1.0 sect. 2.4).
std::string xml_escape(std::string_view text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

void xml_element(std::string& out, int indent, std::string_view name, std::string_view value,
                 std::string_view units = {}) {
  require_printable(value, name);
  out.append(static_cast<std::size_t>(indent), ' ');
  out += '<';
  out += name;
  if (!units.empty()) {
    out += " units=\"";
    out += units;
    out += '"';
  }
  out += '>';
  out += xml_escape(value);
  out += "</";
  out += name;
  out += ">\n";
}

void xml_comments(std::string& out, int indent, const std::vector<std::string>& comments) {
  for (const std::string& c : comments) xml_element(out, indent, "COMMENT", c);
}

}  // namespace

std::string format_oem_xml(const OemHeader& header, const std::vector<OemSegment>& segments,
                           const OemFormat& format) {
  require(!segments.empty(), "a message needs at least one segment");
  require(format.epoch_decimals >= 0 && format.epoch_decimals <= 9, "epoch decimals must be 0..9");
  require(format.position_decimals >= 1 && format.velocity_decimals >= 1,
          "position and velocity need at least one decimal (7.5.6)");
  require(header.originator.find_first_not_of(' ') != std::string::npos,
          "ORIGINATOR must not be empty");
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<oem id=\"CCSDS_OEM_VERS\" version=\"2.0\">\n  <header>\n";
  xml_comments(out, 4, header.comments);
  xml_element(out, 4, "CREATION_DATE", format_epoch(header.creation_date, 0));
  xml_element(out, 4, "ORIGINATOR", header.originator);
  out += "  </header>\n  <body>\n";
  for (const OemSegment& segment : segments) {
    // The KVN writer checks the segment (order, spans, values); the XML says the same things.
    (void)format_oem_segment(segment, format);
    out += "    <segment>\n      <metadata>\n";
    xml_comments(out, 8, segment.metadata_comments);
    xml_element(out, 8, "OBJECT_NAME", segment.object_name);
    xml_element(out, 8, "OBJECT_ID", segment.object_id);
    xml_element(out, 8, "CENTER_NAME", segment.center_name);
    xml_element(out, 8, "REF_FRAME", oem_ref_frame(segment.frame));
    xml_element(out, 8, "TIME_SYSTEM", "UTC");
    xml_element(out, 8, "START_TIME",
                format_epoch(segment.states.front().epoch, format.epoch_decimals));
    if (segment.useable_start) {
      xml_element(out, 8, "USEABLE_START_TIME",
                  format_epoch(*segment.useable_start, format.epoch_decimals));
    }
    if (segment.useable_stop) {
      xml_element(out, 8, "USEABLE_STOP_TIME",
                  format_epoch(*segment.useable_stop, format.epoch_decimals));
    }
    xml_element(out, 8, "STOP_TIME",
                format_epoch(segment.states.back().epoch, format.epoch_decimals));
    if (segment.interpolation) {
      xml_element(out, 8, "INTERPOLATION", segment.interpolation->method);
      xml_element(out, 8, "INTERPOLATION_DEGREE", std::to_string(segment.interpolation->degree));
    }
    out += "      </metadata>\n      <data>\n";
    xml_comments(out, 8, segment.data_comments);
    static constexpr const char* kPosition[3] = {"X", "Y", "Z"};
    static constexpr const char* kVelocity[3] = {"X_DOT", "Y_DOT", "Z_DOT"};
    for (const astro::CartesianState& state : segment.states) {
      out += "        <stateVector>\n";
      xml_element(out, 10, "EPOCH", format_epoch(state.epoch, format.epoch_decimals));
      for (int axis = 0; axis < 3; ++axis) {
        xml_element(
            out, 10, kPosition[axis],
            format_fixed(state.position_m[axis] * 1e-3, format.position_decimals, "position"),
            "km");
      }
      for (int axis = 0; axis < 3; ++axis) {
        xml_element(
            out, 10, kVelocity[axis],
            format_fixed(state.velocity_mps[axis] * 1e-3, format.velocity_decimals, "velocity"),
            "km/s");
      }
      out += "        </stateVector>\n";
    }
    out += "      </data>\n    </segment>\n";
  }
  out += "  </body>\n</oem>\n";
  return out;
}

}  // namespace argus::io
