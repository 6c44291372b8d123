#pragma once
// argusd's dashboard page (services/argusd/web/: plain HTML, CSS and JS modules, no build step),
// embedded in the binary at build time (cmake/embed_web.cmake) so that argusd needs no install
// path and the page needs nothing from outside argusd:
//   GET /                 index.html
//   GET /static/<file>    one of the web files, with its content type; 404 for any other name
// The page reads argusd's JSON API (http_api.hpp) from the same origin.
#include <cstddef>
#include <span>
#include <string_view>

namespace httplib {
class Server;
}

namespace argus::argusd {

struct DashboardAsset {
  std::string_view file_name;  // "app.js": a name in services/argusd/web/
  std::span<const unsigned char> bytes;
};

// Every embedded web file, ordered by name (defined in the generated dashboard_assets.cpp).
std::span<const DashboardAsset> dashboard_assets();

// The file's embedded bytes, or nullptr when there is no such file.
const DashboardAsset* find_dashboard_asset(std::string_view file_name);

// The HTTP Content-Type for a web file, from its extension (text types in UTF-8).
std::string_view dashboard_content_type(std::string_view file_name);

// Adds GET / and GET /static/<file> to `server`.
void mount_dashboard(httplib::Server& server);

}  // namespace argus::argusd
