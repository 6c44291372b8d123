# argusd: the daemon. Thin wiring: DDS (libs/bus) -> pipeline (libs/pipeline) -> store
# (libs/store) -> DDS, plus the HTTP endpoints and the dashboard page.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEMD REQUIRED IMPORTED_TARGET libsystemd)  # sd_notify: Type=notify unit
file(GLOB argusd_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)

# The dashboard's web files (web/), embedded into the binary at build time: a generated source
# holds them as byte arrays (cmake/embed_web.cmake), so argusd serves its page from anywhere.
file(GLOB argusd_web_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/*.html
     ${CMAKE_CURRENT_SOURCE_DIR}/web/*.css ${CMAKE_CURRENT_SOURCE_DIR}/web/*.js
     ${CMAKE_CURRENT_SOURCE_DIR}/web/*.svg)
set(argusd_web_embedded ${CMAKE_CURRENT_BINARY_DIR}/dashboard_assets.cpp)
add_custom_command(
  OUTPUT ${argusd_web_embedded}
  COMMAND ${CMAKE_COMMAND} -DWEB_DIR=${CMAKE_CURRENT_SOURCE_DIR}/web
          -DOUTPUT=${argusd_web_embedded} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_web.cmake
  DEPENDS ${argusd_web_files} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_web.cmake
  COMMENT "Embedding the dashboard's web files"
  VERBATIM)

add_executable(argusd ${argusd_sources} ${argusd_web_embedded})
target_include_directories(argusd PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_options(argusd PRIVATE ${ARGUS_WARNINGS})
target_link_libraries(argusd PRIVATE argus::pipeline argus::store argus::catalog_store argus::bus CLI11::CLI11
                                     spdlog::spdlog fmt::fmt yaml-cpp PkgConfig::HTTPLIB
                                     prometheus-cpp::core PkgConfig::SYSTEMD Threads::Threads)
# `cmake --install build/release` puts it where deploy/argusd.service expects it
# (/usr/local/bin with the default prefix).
install(TARGETS argusd RUNTIME DESTINATION bin)
