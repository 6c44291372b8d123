#pragma once
// One step of a store schema, shared by the SQLite and PostgreSQL backends: each backend keeps
// its own ordered list (their SQL dialects differ) and records the version in the same
// transaction as the step, so that a crash mid-step leaves the previous version and schema.
//
// To change a schema, APPEND a step (never edit a released one): the next version number, a
// sentence saying what it does, and the SQL. Existing databases then migrate on their next open.
#include <span>
#include <string_view>

namespace argus::store::detail {

struct Migration {
  int version;                   // 1, 2, 3... in order, no gaps
  std::string_view description;  // for the error message when a step fails
  std::string_view sql;          // one or more statements
};

// True when the versions of `steps` are 1, 2, 3... in order (checked at compile time by each
// backend's list).
constexpr bool versions_are_consecutive(std::span<const Migration> steps) {
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (steps[i].version != static_cast<int>(i) + 1) {
      return false;
    }
  }
  return true;
}

}  // namespace argus::store::detail
