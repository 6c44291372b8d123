// Frame names.
#include "argus/astro/state.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <string>

namespace argus::astro {

std::string_view to_string(Frame frame) {
  switch (frame) {
    case Frame::GCRF:
      return "GCRF";
    case Frame::EME2000:
      return "EME2000";
    case Frame::TEME:
      return "TEME";
    case Frame::ITRF:
      return "ITRF";
  }
  return "?";
}

std::optional<Frame> parse_frame(std::string_view text) {
  std::string upper(text);
  std::transform(upper.begin(), upper.end(), upper.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  struct Name {
    std::string_view name;
    Frame frame;
  };
  // J2000 is the CCSDS (ODM) name of EME2000; ITRF2014 / ITRF2020 are realisations of the ITRS
  // that differ from each other by millimetres, below what the conversions here resolve.
  static constexpr std::array<Name, 7> kNames{{{"GCRF", Frame::GCRF},
                                               {"EME2000", Frame::EME2000},
                                               {"J2000", Frame::EME2000},
                                               {"TEME", Frame::TEME},
                                               {"ITRF", Frame::ITRF},
                                               {"ITRF2014", Frame::ITRF},
                                               {"ITRF2020", Frame::ITRF}}};
  for (const Name& n : kNames) {
    if (upper == n.name) return n.frame;
  }
  return std::nullopt;
}

}  // namespace argus::astro
