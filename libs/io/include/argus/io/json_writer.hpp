#pragma once
// A writer of one compact JSON text (a JSON Lines line, a stored document), the one every codec
// of Argus writes with: keys and values in call order, commas automatic, numbers as the
// shortest decimal that reads back as the same double (and, with `scaled`, moved by powers of
// ten on the decimal text, exactly: see src/json_detail.hpp), strings escaped as nlohmann
// escapes them. Why not a nlohmann DOM and dump(): a DOM allocates a node per value (and a
// string value and its escaping once more in dump), ~5 % of argusd's CPU for its track states.
#include <Eigen/Dense>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "argus/astro/state.hpp"
#include "argus/astro/time.hpp"

namespace argus::io {

class JsonWriter {
 public:
  void begin_object();
  void end_object();
  void begin_array();
  void end_array();
  void key(std::string_view name);
  void string(std::string_view text);
  void boolean(bool value);
  void null();
  // Shortest text that reads back as `value`; throws std::invalid_argument for NaN/inf.
  void number(double value);
  void integer(std::int64_t value);
  void unsigned_integer(std::uint64_t value);
  // `si_value` written in text units, i.e. times 10^-powers_of_ten, exactly.
  void scaled(double si_value, int powers_of_ten);
  void vector3(const Eigen::Vector3d& value, int powers_of_ten = 0);
  // The lower triangle of a 6x6 covariance in m, m/s, row by row, written in km^2 (/s, /s^2).
  void covariance(const astro::Matrix6d& covariance_si);
  // UTC ISO-8601 to the microsecond.
  void epoch(astro::Epoch value);
  // Any JSON value, as nlohmann prints it (extension members).
  void value(const nlohmann::json& j);
  // The text so far; the writer is empty afterwards.
  std::string take() { return std::move(out_); }

 private:
  void before_value();
  void append_string(std::string_view text);
  std::string out_;
  std::vector<bool> first_in_container_;
  bool after_key_ = false;
  std::string last_key_;
};

}  // namespace argus::io
