// open_store(): from a store URL to a Store.
#include <algorithm>
#include <cctype>

#include "argus/store/store.hpp"
#include "postgres_store.hpp"
#include "sqlite_store.hpp"

namespace argus::store {

namespace detail {

std::string redact_store_url(const std::string& url) {
  const auto scheme_end = url.find("://");
  if (scheme_end == std::string::npos) {
    return url;
  }
  const auto authority_begin = scheme_end + 3;
  const auto authority_end = url.find_first_of("/?#", authority_begin);
  const auto at = url.rfind('@', authority_end == std::string::npos ? url.size() : authority_end);
  if (at == std::string::npos || at < authority_begin) {
    return url;
  }
  const auto colon = url.find(':', authority_begin);
  if (colon == std::string::npos || colon > at) {
    return url;
  }
  return url.substr(0, colon + 1) + "***" + url.substr(at);
}

}  // namespace detail

namespace {

constexpr std::string_view kDefaultSqlitePath = "./argus.db";
constexpr std::string_view kMemory = ":memory:";

std::string lowercase(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

[[noreturn]] void refuse(const std::string& url, const std::string& reason) {
  throw StoreError("store URL '" + detail::redact_store_url(url) + "': " + reason);
}

}  // namespace

StoreLocation parse_store_url(const std::string& url) {
  using Backend = StoreLocation::Backend;
  if (url.empty()) {
    return {Backend::SQLite, std::string(kDefaultSqlitePath)};
  }
  if (url == kMemory) {
    return {Backend::SQLite, std::string(kMemory)};
  }

  const auto scheme_end = url.find("://");
  if (scheme_end == std::string::npos) {
    // "sqlite:argus.db" is a mistyped URL far more often than a file name with a colon.
    const std::string lower = lowercase(url);
    for (const std::string_view scheme : {"sqlite:", "postgresql:", "postgres:"}) {
      if (lower.starts_with(scheme)) {
        refuse(url, "malformed: write sqlite:///abs/path, sqlite://rel/path or postgresql://...");
      }
    }
    return {Backend::SQLite, url};  // a bare path
  }

  const std::string scheme = lowercase(std::string_view(url).substr(0, scheme_end));
  const std::string rest = url.substr(scheme_end + 3);
  if (scheme == "sqlite") {
    // sqlite:///abs/path -> "/abs/path"; sqlite://rel/path -> "rel/path".
    if (rest.empty()) {
      refuse(url, "names no SQLite file");
    }
    if (rest.find_first_of("?#") != std::string::npos) {
      refuse(url, "SQLite URL options (?...) are not supported; name only the file");
    }
    return {Backend::SQLite, rest};
  }
  if (scheme == "postgresql" || scheme == "postgres") {
    return {Backend::PostgreSQL, url};
  }
  refuse(url, "unknown scheme '" + scheme +
                  "://' (expected sqlite://, postgresql:// or a SQLite file path)");
}

std::unique_ptr<Store> open_store(const std::string& url) {
  const StoreLocation location = parse_store_url(url);
  switch (location.backend) {
    case StoreLocation::Backend::SQLite:
      return detail::open_sqlite_store(location.target);
    case StoreLocation::Backend::PostgreSQL:
      return detail::open_postgres_store(location.target, detail::PostgresOptions{});
  }
  refuse(url, "unknown store backend");
}

}  // namespace argus::store
