#include "dashboard.hpp"

#include <httplib.h>

#include <algorithm>
#include <string>

namespace argus::argusd {
namespace {

// The page loads only its own files; scripts, styles and API calls stay on argusd's origin (the
// favicon is an empty data: URL so that the browser asks for nothing else).
constexpr const char* kContentSecurityPolicy =
    "default-src 'none'; script-src 'self'; style-src 'self'; connect-src 'self'; "
    "img-src 'self' data:; base-uri 'none'; form-action 'self'; frame-ancestors 'none'";

void serve_asset(const DashboardAsset& asset, httplib::Response& response) {
  response.status = 200;
  // no-cache: the browser revalidates, so a new argusd build's page is used at once.
  response.set_header("Cache-Control", "no-cache");
  response.set_header("X-Content-Type-Options", "nosniff");
  response.set_header("Content-Security-Policy", kContentSecurityPolicy);
  const std::string content_type(dashboard_content_type(asset.file_name));
  response.set_content(reinterpret_cast<const char*>(asset.bytes.data()), asset.bytes.size(),
                       content_type);
}

bool ends_with(std::string_view text, std::string_view suffix) {
  return text.size() >= suffix.size() && text.substr(text.size() - suffix.size()) == suffix;
}

}  // namespace

const DashboardAsset* find_dashboard_asset(std::string_view file_name) {
  const auto assets = dashboard_assets();
  const auto found = std::find_if(assets.begin(), assets.end(), [&](const DashboardAsset& asset) {
    return asset.file_name == file_name;
  });
  return found == assets.end() ? nullptr : &*found;
}

std::string_view dashboard_content_type(std::string_view file_name) {
  if (ends_with(file_name, ".html")) {
    return "text/html; charset=utf-8";
  }
  if (ends_with(file_name, ".js")) {
    // RFC 9239: JavaScript is text/javascript (module scripts require a JavaScript MIME type).
    return "text/javascript; charset=utf-8";
  }
  if (ends_with(file_name, ".css")) {
    return "text/css; charset=utf-8";
  }
  if (ends_with(file_name, ".svg")) {
    return "image/svg+xml";
  }
  return "application/octet-stream";
}

void mount_dashboard(httplib::Server& server) {
  server.Get("/", [](const httplib::Request&, httplib::Response& response) {
    const DashboardAsset* index = find_dashboard_asset("index.html");
    if (index == nullptr) {
      response.status = 404;
      response.set_content("this argusd was built without its dashboard", "text/plain");
      return;
    }
    serve_asset(*index, response);
  });
  // One path segment of safe characters: no "..", no '/', nothing to escape.
  server.Get(R"(/static/([A-Za-z0-9_.-]+))",
             [](const httplib::Request& request, httplib::Response& response) {
               const DashboardAsset* asset = find_dashboard_asset(request.matches[1].str());
               if (asset == nullptr) {
                 response.status = 404;
                 response.set_content("no such dashboard file", "text/plain");
                 return;
               }
               serve_asset(*asset, response);
             });
}

}  // namespace argus::argusd
