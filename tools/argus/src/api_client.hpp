#pragma once
// Reading argusd's HTTP API (services/argusd/src/http_api.hpp has the contract) from the CLI:
// `argus query --api` and `argus plot --api` read the same records as with --db.
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "argus/io/records.hpp"
#include "argus/store/store.hpp"

namespace argus::cli {

// An API call that did not answer 200: the HTTP status (0: no answer at all) and why.
class ApiError : public std::runtime_error {
 public:
  ApiError(int status, const std::string& what) : std::runtime_error(what), status_(status) {}
  int status() const { return status_; }

 private:
  int status_;
};

using QueryParams = std::vector<std::pair<std::string, std::string>>;

// GET base_url + path with `params` (URL-encoded), the body parsed as JSON. `base_url`:
// "http://HOST:PORT" (or without the scheme). Throws ApiError: status 0 when the server cannot
// be reached or answers something that is not JSON; the status and the body's "error" otherwise.
nlohmann::json api_get_json(const std::string& base_url, const std::string& path,
                            const QueryParams& params);

// /v1/reports with the filters of `query`.
std::vector<io::ManeuverReport> api_query_reports(const std::string& base_url,
                                                  const store::ReportQuery& query);

// /v1/objects/{id}/residuals; ApiError with status 404 when the object has no track.
std::vector<store::ResidualRecord> api_residuals(const std::string& base_url,
                                                 const std::string& object_id,
                                                 std::optional<astro::Epoch> since,
                                                 std::optional<astro::Epoch> until);

}  // namespace argus::cli
