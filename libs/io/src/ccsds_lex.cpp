// ODM syntax: KVN lines (502.0-B-3 sect. 7) and NDM/XML elements (sect. 8, 505.0-B-3) into
// RawMessage entries; numbers and epochs (7.5.4-7.5.10).
#include <tinyxml2.h>

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <system_error>

#include "ccsds_detail.hpp"

namespace argus::io {

namespace {
std::string location_text(std::size_t line, std::string_view keyword) {
  std::string s;
  if (line > 0) s += "line " + std::to_string(line) + ": ";
  if (!keyword.empty()) s += std::string(keyword) + ": ";
  return s;
}
}  // namespace

CcsdsError::CcsdsError(std::string reason, std::string keyword, std::size_t line_number,
                       const std::string& detail)
    : ParseError(std::move(reason), keyword, location_text(line_number, keyword) + detail),
      line_number_(line_number),
      detail_(detail) {}

namespace detail {

void fail(const char* reason, std::string_view keyword, std::size_t line,
          const std::string& detail) {
  throw CcsdsError(reason, std::string(keyword), line, detail);
}

const char* const kCovarianceKeywords[21] = {
    "CX_X",         "CY_X",         "CY_Y",         "CZ_X",         "CZ_Y",     "CZ_Z",
    "CX_DOT_X",     "CX_DOT_Y",     "CX_DOT_Z",     "CX_DOT_X_DOT", "CY_DOT_X", "CY_DOT_Y",
    "CY_DOT_Z",     "CY_DOT_X_DOT", "CY_DOT_Y_DOT", "CZ_DOT_X",     "CZ_DOT_Y", "CZ_DOT_Z",
    "CZ_DOT_X_DOT", "CZ_DOT_Y_DOT", "CZ_DOT_Z_DOT"};

const char* const kStateFields[10] = {"EPOCH", "X",     "Y",      "Z",      "X_DOT",
                                      "Y_DOT", "Z_DOT", "X_DDOT", "Y_DDOT", "Z_DDOT"};

namespace {

// Printable text for error messages: at most 40 characters, control bytes as '?'.
std::string shown(std::string_view text) {
  std::string s;
  for (char c : text.substr(0, 40)) {
    const auto code = static_cast<unsigned char>(c);
    s += code >= 0x20 && code < 0x7F ? c : '?';
  }
  if (text.size() > 40) s += "...";
  return "\"" + s + "\"";
}

bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return s;
}

bool is_keyword_char(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

// ---------------------------------------------------------------------------------------------
// KVN

struct KvnLine {
  std::string_view text;  // trimmed
  std::size_t number;
};

// "KEYWORD = value [units]" or "COMMENT text" (7.4, 7.8). Throws for anything else.
RawEntry keyword_line(const KvnLine& line) {
  RawEntry entry;
  entry.line = line.number;
  std::string_view t = line.text;
  std::size_t n = 0;
  while (n < t.size() && is_keyword_char(t[n])) ++n;
  if (n == 0) fail(ccsds_reason::kSyntax, "", line.number, "expected a keyword, got " + shown(t));
  entry.keyword = std::string(t.substr(0, n));
  std::string_view rest = t.substr(n);
  if (entry.keyword == "COMMENT") {
    // 7.8.5: COMMENT, a blank, the text (which may be empty).
    if (!rest.empty() && !is_blank(rest.front())) {
      fail(ccsds_reason::kSyntax, "COMMENT", line.number, "COMMENT must be followed by a blank");
    }
    entry.value = std::string(trim(rest));
    return entry;
  }
  rest = trim(rest);
  if (rest.empty() || rest.front() != '=') {
    fail(ccsds_reason::kSyntax, entry.keyword, line.number,
         "expected '=' after the keyword, got " + shown(t));
  }
  rest = trim(rest.substr(1));
  // 7.4.7: optional units in square brackets at the end of the value.
  if (!rest.empty() && rest.back() == ']') {
    const std::size_t open = rest.rfind('[');
    if (open == std::string_view::npos) {
      fail(ccsds_reason::kSyntax, entry.keyword, line.number, "']' without '[' in " + shown(t));
    }
    entry.units = std::string(trim(rest.substr(open + 1, rest.size() - open - 2)));
    rest = trim(rest.substr(0, open));
  }
  entry.value = std::string(rest);
  return entry;
}

bool is_kvn_comment(std::string_view t) {
  return t.size() >= 7 && t.substr(0, 7) == "COMMENT" && (t.size() == 7 || is_blank(t[7]));
}

std::vector<KvnLine> split_lines(std::string_view text) {
  std::vector<KvnLine> lines;
  std::size_t number = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    ++number;
    const std::string_view t = trim(text.substr(start, end - start));
    if (!t.empty()) lines.push_back({t, number});
    if (end == text.size()) break;
    start = end + 1;
  }
  return lines;
}

bool in_list(std::string_view keyword, std::initializer_list<std::string_view> list) {
  for (std::string_view k : list) {
    if (k == keyword) return true;
  }
  return false;
}
template <std::size_t N>
bool in_list(std::string_view keyword, const std::string_view (&list)[N]) {
  for (std::string_view k : list) {
    if (k == keyword) return true;
  }
  return false;
}

constexpr std::string_view kHeaderKeywords[] = {"CLASSIFICATION", "CREATION_DATE", "ORIGINATOR",
                                                "MESSAGE_ID"};
constexpr std::string_view kMetadataKeywords[] = {
    "OBJECT_NAME",     "OBJECT_ID",   "CENTER_NAME",        "REF_FRAME",
    "REF_FRAME_EPOCH", "TIME_SYSTEM", "MEAN_ELEMENT_THEORY"};

OdmKind kind_of_version_line(const RawEntry& entry) {
  if (entry.keyword == "CCSDS_OPM_VERS") return OdmKind::Opm;
  if (entry.keyword == "CCSDS_OMM_VERS") return OdmKind::Omm;
  if (entry.keyword == "CCSDS_OEM_VERS") return OdmKind::Oem;
  fail(ccsds_reason::kSyntax, entry.keyword, entry.line,
       "a KVN ODM starts with CCSDS_OPM_VERS, CCSDS_OMM_VERS or CCSDS_OEM_VERS");
}

// OPM and OMM: header, metadata and data keywords in that order, no block markers (table 3-1).
void lex_single_segment(const std::vector<KvnLine>& lines, RawMessage& message) {
  RawSegment segment;
  segment.line = lines.size() > 1 ? lines[1].number : lines[0].number;
  enum class Section { Header, Metadata, Data } section = Section::Header;
  std::vector<RawEntry> pending_comments;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    RawEntry entry = keyword_line(lines[i]);
    if (entry.keyword == "COMMENT") {
      pending_comments.push_back(std::move(entry));
      continue;
    }
    if (entry.keyword.rfind("CCSDS_", 0) == 0) {
      fail(ccsds_reason::kUnknownKeyword, entry.keyword, entry.line,
           "a KVN file holds one message (use an XML <ndm> to combine several)");
    }
    Section wanted = Section::Data;
    if (in_list(entry.keyword, kHeaderKeywords)) wanted = Section::Header;
    if (in_list(entry.keyword, kMetadataKeywords)) wanted = Section::Metadata;
    if (wanted < section) {
      fail(ccsds_reason::kUnknownKeyword, entry.keyword, entry.line,
           std::string("a ") + (wanted == Section::Header ? "header" : "metadata") +
               " keyword after the " + (section == Section::Metadata ? "metadata" : "data") +
               " began (table 3-1 fixes the order)");
    }
    section = wanted;
    std::vector<RawEntry>& target = section == Section::Header     ? message.header
                                    : section == Section::Metadata ? segment.metadata
                                                                   : segment.data;
    for (RawEntry& comment : pending_comments) target.push_back(std::move(comment));
    pending_comments.clear();
    target.push_back(std::move(entry));
  }
  for (RawEntry& comment : pending_comments) segment.data.push_back(std::move(comment));
  message.segments.push_back(std::move(segment));
}

bool starts_data_line(std::string_view t) {
  return !t.empty() && t.front() >= '0' && t.front() <= '9';
}

std::vector<std::string_view> split_blanks(std::string_view t) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (i < t.size()) {
    while (i < t.size() && is_blank(t[i])) ++i;
    const std::size_t start = i;
    while (i < t.size() && !is_blank(t[i])) ++i;
    if (i > start) tokens.push_back(t.substr(start, i - start));
  }
  return tokens;
}

// OEM: header, then META_START..META_STOP, data lines, optional COVARIANCE_START..STOP blocks.
void lex_oem(const std::vector<KvnLine>& lines, RawMessage& message) {
  enum class Section { Header, Metadata, Data, Covariance, AfterCovariance };
  Section section = Section::Header;
  RawSegment* segment = nullptr;
  RawCovariance* covariance = nullptr;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const KvnLine& line = lines[i];
    const std::string_view t = line.text;
    if (t == "META_START") {
      if (section == Section::Metadata || section == Section::Covariance) {
        fail(ccsds_reason::kSyntax, "META_START", line.number,
             section == Section::Metadata ? "META_START inside a metadata block"
                                          : "META_START before COVARIANCE_STOP");
      }
      message.segments.emplace_back();
      segment = &message.segments.back();
      segment->line = line.number;
      section = Section::Metadata;
      continue;
    }
    if (t == "META_STOP") {
      if (section != Section::Metadata) {
        fail(ccsds_reason::kSyntax, "META_STOP", line.number, "META_STOP without META_START");
      }
      section = Section::Data;
      continue;
    }
    if (t == "COVARIANCE_START") {
      if (section != Section::Data) {
        fail(ccsds_reason::kSyntax, "COVARIANCE_START", line.number,
             "COVARIANCE_START must follow the ephemeris data of a segment");
      }
      section = Section::Covariance;
      covariance = nullptr;
      continue;
    }
    if (t == "COVARIANCE_STOP") {
      if (section != Section::Covariance) {
        fail(ccsds_reason::kSyntax, "COVARIANCE_STOP", line.number,
             "COVARIANCE_STOP without COVARIANCE_START");
      }
      section = Section::AfterCovariance;
      continue;
    }
    switch (section) {
      case Section::Header: {
        RawEntry entry = keyword_line(line);
        if (entry.keyword != "COMMENT" && !in_list(entry.keyword, kHeaderKeywords)) {
          fail(ccsds_reason::kUnknownKeyword, entry.keyword, entry.line,
               "not an OEM header keyword (table 5-2); is META_START missing?");
        }
        message.header.push_back(std::move(entry));
        break;
      }
      case Section::Metadata:
        if (starts_data_line(t)) {
          fail(ccsds_reason::kSyntax, "META_STOP", line.number,
               "an ephemeris data line inside the metadata block: META_STOP is missing");
        }
        segment->metadata.push_back(keyword_line(line));
        break;
      case Section::Data: {
        if (is_kvn_comment(t)) {
          if (!segment->states.empty()) {
            fail(ccsds_reason::kSyntax, "COMMENT", line.number,
                 "comments may open the ephemeris data, not sit between data lines (7.8.9)");
          }
          segment->data.push_back(keyword_line(line));
          break;
        }
        if (!starts_data_line(t)) {
          RawEntry entry = keyword_line(line);
          fail(ccsds_reason::kUnknownKeyword, entry.keyword, entry.line,
               "a keyword among the ephemeris data lines");
        }
        RawStateLine state;
        state.line = line.number;
        const auto tokens = split_blanks(t);
        if (tokens.size() != 7 && tokens.size() != 10) {
          fail(ccsds_reason::kSyntax, "", line.number,
               "an ephemeris data line has 7 or 10 values (epoch, position, velocity[, "
               "acceleration]), this one has " +
                   std::to_string(tokens.size()));
        }
        state.values.reserve(tokens.size());
        for (std::size_t k = 0; k < tokens.size(); ++k) {
          state.values.push_back({kStateFields[k], std::string(tokens[k]), {}, line.number});
        }
        segment->states.push_back(std::move(state));
        break;
      }
      case Section::Covariance: {
        if (starts_data_line(t) || t.front() == '-' || t.front() == '+' || t.front() == '.') {
          if (covariance == nullptr) {
            fail(ccsds_reason::kBadCovariance, "EPOCH", line.number,
                 "covariance numbers before the matrix's EPOCH");
          }
          const auto tokens = split_blanks(t);
          for (std::string_view token : tokens) {
            const std::size_t k = covariance->values.size();
            if (k >= 21) {
              fail(ccsds_reason::kBadCovariance, "", line.number,
                   "more than 21 numbers in a covariance matrix");
            }
            covariance->values.push_back(
                {kCovarianceKeywords[k], std::string(token), {}, line.number});
          }
          break;
        }
        RawEntry entry = keyword_line(line);
        if (entry.keyword == "EPOCH") {
          segment->covariances.emplace_back();
          covariance = &segment->covariances.back();
          covariance->line = entry.line;
        } else if (covariance == nullptr ||
                   (entry.keyword != "COV_REF_FRAME" && entry.keyword != "COMMENT")) {
          if (entry.keyword == "COMMENT") {
            // Comments before the first EPOCH belong to the first matrix.
            segment->covariances.emplace_back();
            covariance = &segment->covariances.back();
            covariance->line = entry.line;
          } else {
            fail(ccsds_reason::kUnknownKeyword, entry.keyword, entry.line,
                 "not a covariance keyword (EPOCH, COV_REF_FRAME, COMMENT; table 5-4)");
          }
        }
        covariance->entries.push_back(std::move(entry));
        break;
      }
      case Section::AfterCovariance: {
        RawEntry entry = keyword_line(line);
        fail(ccsds_reason::kSyntax, entry.keyword, entry.line,
             "after COVARIANCE_STOP only META_START may follow");
      }
    }
  }
  if (section == Section::Metadata) {
    fail(ccsds_reason::kSyntax, "META_STOP", lines.back().number, "META_STOP missing at the end");
  }
  if (section == Section::Covariance) {
    fail(ccsds_reason::kSyntax, "COVARIANCE_STOP", lines.back().number,
         "COVARIANCE_STOP missing at the end");
  }
}

// ---------------------------------------------------------------------------------------------
// XML

using tinyxml2::XMLElement;

std::size_t line_of(const XMLElement* e) {
  return e->GetLineNum() > 0 ? static_cast<std::size_t>(e->GetLineNum()) : 0;
}

RawEntry leaf(const XMLElement* e) {
  if (e->FirstChildElement() != nullptr) {
    fail(ccsds_reason::kSyntax, e->Name(), line_of(e),
         "<" + std::string(e->Name()) + "> holds elements where a value belongs");
  }
  RawEntry entry;
  entry.keyword = e->Name();
  entry.line = line_of(e);
  const char* text = e->GetText();
  entry.value = std::string(trim(text != nullptr ? text : ""));
  if (const char* units = e->Attribute("units")) entry.units = std::string(trim(units));
  if (entry.keyword == "USER_DEFINED") {
    const char* parameter = e->Attribute("parameter");
    if (parameter == nullptr || *parameter == '\0') {
      fail(ccsds_reason::kMissingKeyword, "USER_DEFINED", entry.line,
           "<USER_DEFINED> needs a parameter attribute");
    }
    entry.keyword = "USER_DEFINED_" + std::string(parameter);
  }
  return entry;
}

void leaves_into(const XMLElement* parent, std::vector<RawEntry>& out) {
  for (const XMLElement* e = parent->FirstChildElement(); e; e = e->NextSiblingElement()) {
    out.push_back(leaf(e));
  }
}

const XMLElement* only_child(const XMLElement* parent, const char* name, bool required) {
  const XMLElement* found = nullptr;
  for (const XMLElement* e = parent->FirstChildElement(); e; e = e->NextSiblingElement()) {
    if (std::strcmp(e->Name(), name) != 0) continue;
    if (found != nullptr) {
      fail(ccsds_reason::kDuplicateKeyword, name, line_of(e),
           "<" + std::string(name) + "> appears twice");
    }
    found = e;
  }
  if (found == nullptr && required) {
    fail(ccsds_reason::kMissingKeyword, name, line_of(parent),
         "<" + std::string(parent->Name()) + "> has no <" + name + ">");
  }
  return found;
}

void check_children(const XMLElement* parent, std::initializer_list<std::string_view> allowed) {
  for (const XMLElement* e = parent->FirstChildElement(); e; e = e->NextSiblingElement()) {
    if (!in_list(e->Name(), allowed)) {
      fail(ccsds_reason::kUnknownKeyword, e->Name(), line_of(e),
           "<" + std::string(e->Name()) + "> is not allowed in <" + parent->Name() + ">");
    }
  }
}

void xml_data_blocks(const XMLElement* data, OdmKind kind, RawSegment& segment) {
  const std::initializer_list<std::string_view> opm_blocks = {
      "stateVector",      "keplerianElements",  "spacecraftParameters",
      "covarianceMatrix", "maneuverParameters", "userDefinedParameters"};
  const std::initializer_list<std::string_view> omm_blocks = {
      "meanElements", "spacecraftParameters", "tleParameters", "covarianceMatrix",
      "userDefinedParameters"};
  for (const XMLElement* e = data->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string_view name = e->Name();
    if (name == "COMMENT") {
      segment.data.push_back(leaf(e));
    } else if (in_list(name, kind == OdmKind::Opm ? opm_blocks : omm_blocks)) {
      // A block's comments come first in it; the block's first keyword then claims them.
      leaves_into(e, segment.data);
    } else {
      fail(ccsds_reason::kUnknownKeyword, name, line_of(e),
           "<" + std::string(name) + "> is not allowed in an " +
               (kind == OdmKind::Opm ? "OPM" : "OMM") + " <data>");
    }
  }
}

void xml_oem_data(const XMLElement* data, RawSegment& segment) {
  for (const XMLElement* e = data->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string_view name = e->Name();
    if (name == "COMMENT") {
      if (!segment.states.empty()) {
        fail(ccsds_reason::kSyntax, "COMMENT", line_of(e),
             "comments may open the ephemeris data, not sit between state vectors");
      }
      segment.data.push_back(leaf(e));
    } else if (name == "stateVector") {
      if (!segment.covariances.empty()) {
        fail(ccsds_reason::kSyntax, "stateVector", line_of(e),
             "a <stateVector> after a <covarianceMatrix>");
      }
      RawStateLine state;
      state.line = line_of(e);
      leaves_into(e, state.values);
      segment.states.push_back(std::move(state));
    } else if (name == "covarianceMatrix") {
      RawCovariance covariance;
      covariance.line = line_of(e);
      for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
        RawEntry entry = leaf(c);
        if (entry.keyword == "EPOCH" || entry.keyword == "COV_REF_FRAME" ||
            entry.keyword == "COMMENT") {
          covariance.entries.push_back(std::move(entry));
        } else {
          covariance.values.push_back(std::move(entry));
        }
      }
      segment.covariances.push_back(std::move(covariance));
    } else {
      fail(ccsds_reason::kUnknownKeyword, name, line_of(e),
           "<" + std::string(name) + "> is not allowed in an OEM <data>");
    }
  }
}

RawMessage xml_message(const XMLElement* root) {
  RawMessage message;
  const std::string_view name = root->Name();
  const char* expected_id = nullptr;
  if (name == "opm") {
    message.kind = OdmKind::Opm;
    expected_id = "CCSDS_OPM_VERS";
  } else if (name == "omm") {
    message.kind = OdmKind::Omm;
    expected_id = "CCSDS_OMM_VERS";
  } else if (name == "oem") {
    message.kind = OdmKind::Oem;
    expected_id = "CCSDS_OEM_VERS";
  } else {
    fail(ccsds_reason::kUnknownKeyword, name, line_of(root),
         "<" + std::string(name) + "> is not an orbit data message (opm, omm, oem)");
  }
  const char* id = root->Attribute("id");
  if (id == nullptr || std::strcmp(id, expected_id) != 0) {
    fail(ccsds_reason::kMissingKeyword, expected_id, line_of(root),
         "<" + std::string(name) + "> needs id=\"" + expected_id + "\"");
  }
  const char* version = root->Attribute("version");
  message.version = {
      expected_id, version != nullptr ? std::string(trim(version)) : "", {}, line_of(root)};
  check_children(root, {"header", "body"});
  leaves_into(only_child(root, "header", true), message.header);
  const XMLElement* body = only_child(root, "body", true);
  check_children(body, {"segment"});
  for (const XMLElement* s = body->FirstChildElement("segment"); s;
       s = s->NextSiblingElement("segment")) {
    check_children(s, {"metadata", "data"});
    RawSegment segment;
    segment.line = line_of(s);
    leaves_into(only_child(s, "metadata", true), segment.metadata);
    const XMLElement* data = only_child(s, "data", true);
    if (message.kind == OdmKind::Oem) {
      xml_oem_data(data, segment);
    } else {
      xml_data_blocks(data, message.kind, segment);
    }
    message.segments.push_back(std::move(segment));
  }
  if (message.segments.empty()) {
    fail(ccsds_reason::kMissingKeyword, "segment", line_of(body), "<body> has no <segment>");
  }
  return message;
}

}  // namespace

bool looks_like_xml(std::string_view text) {
  // A UTF-8 byte order mark may precede the XML declaration.
  if (text.size() >= 3 && static_cast<unsigned char>(text[0]) == 0xEF &&
      static_cast<unsigned char>(text[1]) == 0xBB && static_cast<unsigned char>(text[2]) == 0xBF) {
    text.remove_prefix(3);
  }
  const std::string_view t = trim(text);
  return !t.empty() && t.front() == '<';
}

std::vector<RawMessage> lex_kvn(std::string_view text) {
  const std::vector<KvnLine> lines = split_lines(text);
  if (lines.empty()) fail(ccsds_reason::kSyntax, "", 0, "empty message");
  RawMessage message;
  message.version = keyword_line(lines.front());
  message.kind = kind_of_version_line(message.version);
  if (message.kind == OdmKind::Oem) {
    lex_oem(lines, message);
  } else {
    lex_single_segment(lines, message);
  }
  std::vector<RawMessage> messages;
  messages.push_back(std::move(message));
  return messages;
}

std::vector<RawMessage> lex_xml(std::string_view text) {
  tinyxml2::XMLDocument document(true, tinyxml2::PRESERVE_WHITESPACE);
  if (document.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
    const int line = document.ErrorLineNum();
    fail(ccsds_reason::kSyntax, "", line > 0 ? static_cast<std::size_t>(line) : 0,
         std::string("XML: ") + document.ErrorStr());
  }
  const XMLElement* root = document.RootElement();
  if (root == nullptr) fail(ccsds_reason::kSyntax, "", 0, "XML without a root element");
  std::vector<RawMessage> messages;
  if (std::strcmp(root->Name(), "ndm") == 0) {
    // 8.12: an NDM combines messages; its own COMMENTs are allowed.
    for (const XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
      if (std::strcmp(e->Name(), "COMMENT") == 0) continue;
      messages.push_back(xml_message(e));
    }
    if (messages.empty()) fail(ccsds_reason::kMissingKeyword, "ndm", line_of(root), "empty <ndm>");
  } else {
    messages.push_back(xml_message(root));
  }
  return messages;
}

// ---------------------------------------------------------------------------------------------
// Numbers and epochs

double parse_scaled_number(const RawEntry& entry, int decimal_shift) {
  const std::string_view t = entry.value;
  auto bad = [&](const char* why) {
    fail(ccsds_reason::kBadNumber, entry.keyword, entry.line,
         shown(t) + " is not a number (" + why + ")");
  };
  // 7.5.4-7.5.7: [sign] digits [. digits] [(e|E) [sign] digits].
  std::array<char, 64> buffer{};
  std::size_t n = 0;
  std::size_t i = 0;
  if (i < t.size() && (t[i] == '+' || t[i] == '-')) {
    if (t[i] == '-') buffer[n++] = '-';
    ++i;
  }
  std::size_t mantissa_digits = 0;
  bool point = false;
  while (i < t.size() && ((t[i] >= '0' && t[i] <= '9') || t[i] == '.')) {
    if (t[i] == '.') {
      if (point) bad("two decimal points");
      point = true;
    } else {
      ++mantissa_digits;
    }
    if (n >= 40) bad("too many digits");
    buffer[n++] = t[i++];
  }
  if (mantissa_digits == 0) bad("no digits");
  long exponent = 0;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    bool negative = false;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) negative = t[i++] == '-';
    std::size_t exponent_digits = 0;
    while (i < t.size() && t[i] >= '0' && t[i] <= '9') {
      if (exponent_digits++ >= 5) bad("exponent too large");
      exponent = exponent * 10 + (t[i++] - '0');
    }
    if (exponent_digits == 0) bad("exponent without digits");
    if (negative) exponent = -exponent;
  }
  if (i != t.size()) bad("unexpected characters");
  exponent += decimal_shift;
  const int written = std::snprintf(buffer.data() + n, buffer.size() - n, "e%ld", exponent);
  if (written <= 0) bad("exponent");
  n += static_cast<std::size_t>(written);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(buffer.data(), buffer.data() + n, value);
  if (ec == std::errc::result_out_of_range) {
    // Underflow to zero is harmless; overflow is not.
    const double huge = std::strtod(std::string(buffer.data(), n).c_str(), nullptr);
    if (std::isinf(huge)) {
      fail(ccsds_reason::kBadNumber, entry.keyword, entry.line,
           shown(t) + " overflows a double in SI units");
    }
    return huge;
  }
  if (ec != std::errc() || end != buffer.data() + n || !std::isfinite(value)) bad("unreadable");
  return value;
}

std::string format_scaled_number(double value, int decimal_shift) {
  std::array<char, 64> buffer{};
  const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                       std::chars_format::scientific);
  if (ec != std::errc()) return "nan";
  const std::string_view text(buffer.data(), static_cast<std::size_t>(end - buffer.data()));
  const std::size_t e = text.find('e');
  const long exponent =
      std::strtol(std::string(text.substr(e + 1)).c_str(), nullptr, 10) - decimal_shift;
  char tail[32];
  std::snprintf(tail, sizeof tail, "e%c%02ld", exponent < 0 ? '-' : '+',
                exponent < 0 ? -exponent : exponent);
  return std::string(text.substr(0, e)) + tail;
}

astro::Epoch parse_odm_epoch(const RawEntry& entry, astro::TimeScale scale) {
  const std::string_view t = entry.value;
  std::size_t i = 0;
  auto bad = [&](const std::string& why) {
    fail(ccsds_reason::kBadEpoch, entry.keyword, entry.line,
         shown(t) +
             " is not a CCSDS epoch (YYYY-MM-DDThh:mm:ss[.d...] or YYYY-DDDThh:mm:ss, "
             "7.5.10): " +
             why);
  };
  auto digits = [&](std::size_t count, const char* what) {
    int value = 0;
    for (std::size_t k = 0; k < count; ++k) {
      if (i >= t.size() || t[i] < '0' || t[i] > '9') bad(std::string("expected the ") + what);
      value = value * 10 + (t[i++] - '0');
    }
    return value;
  };
  auto expect = [&](char c, const char* what) {
    if (i >= t.size() || t[i] != c) bad(std::string("expected ") + what);
    ++i;
  };
  const int year = digits(4, "year");
  // Argus's epoch range (UTC is defined from 1960; astro refuses years after 2200).
  if (year < 1960 || year > 2200) bad("year outside 1960..2200");
  expect('-', "'-' after the year");
  std::size_t run = 0;
  while (i + run < t.size() && t[i + run] >= '0' && t[i + run] <= '9') ++run;
  int month = 0;
  int day = 0;
  const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
  static constexpr int kDaysInMonth[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  if (run == 3) {
    int day_of_year = digits(3, "day of year");
    if (day_of_year < 1 || day_of_year > (leap ? 366 : 365)) bad("day of year out of range");
    month = 1;
    for (int m = 0; m < 12; ++m) {
      const int length = kDaysInMonth[m] + (m == 1 && leap ? 1 : 0);
      if (day_of_year <= length) break;
      day_of_year -= length;
      ++month;
    }
    day = day_of_year;
  } else {
    month = digits(2, "month");
    expect('-', "'-' after the month");
    day = digits(2, "day");
    if (month < 1 || month > 12) bad("month out of range");
    if (day < 1 || day > kDaysInMonth[month - 1] + (month == 2 && leap ? 1 : 0)) {
      bad("day out of range");
    }
  }
  expect('T', "'T' between date and time");
  const int hour = digits(2, "hour");
  expect(':', "':' after the hour");
  const int minute = digits(2, "minute");
  expect(':', "':' after the minutes");
  const int second = digits(2, "seconds");
  std::int64_t fraction_ns = 0;
  if (i < t.size() && t[i] == '.') {
    ++i;
    std::size_t count = 0;
    std::int64_t scale_ns = 100000000;
    bool round_up = false;
    while (i < t.size() && t[i] >= '0' && t[i] <= '9') {
      if (count < 9) {
        fraction_ns += (t[i] - '0') * scale_ns;
        scale_ns /= 10;
      } else if (count == 9) {
        round_up = t[i] >= '5';
      }
      ++count;
      ++i;
    }
    if (count == 0) bad("no digits after the decimal point");
    if (round_up) ++fraction_ns;
  }
  if (i < t.size() && t[i] == 'Z') ++i;
  if (i != t.size()) bad("unexpected characters at the end");
  if (hour > 23 || minute > 59 || second > 60) bad("time of day out of range");
  try {
    const astro::Epoch whole =
        astro::Epoch::from_calendar(year, month, day, hour, minute, second, scale);
    return astro::Epoch::from_tai_ns(whole.tai_ns() + fraction_ns);
  } catch (const astro::TimeError& e) {
    fail(ccsds_reason::kBadEpoch, entry.keyword, entry.line,
         shown(t) + " is not a valid epoch: " + e.what());
  }
}

}  // namespace detail
}  // namespace argus::io
