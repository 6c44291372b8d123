# argusd: the daemon. Thin wiring: DDS (libs/bus) -> pipeline (libs/pipeline) -> store
# (libs/store) -> DDS, plus the HTTP endpoints.
find_package(PkgConfig REQUIRED)
file(GLOB argusd_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_executable(argusd ${argusd_sources})
target_compile_options(argusd PRIVATE ${ARGUS_WARNINGS})
target_link_libraries(argusd PRIVATE argus::pipeline argus::store argus::bus CLI11::CLI11
                                     spdlog::spdlog fmt::fmt yaml-cpp PkgConfig::HTTPLIB
                                     prometheus-cpp::core Threads::Threads)
