# `argus`, the command-line tool: a thin layer of CLI11 commands over the libraries. Each command
# lives in src/<command>_command.cpp and registers itself in src/main.cpp.
file(GLOB argus_cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_executable(argus ${argus_cli_sources})
target_compile_options(argus PRIVATE ${ARGUS_WARNINGS})
target_link_libraries(argus PRIVATE argus::pipeline argus::io argus::astro argus::entry argus::store argus::catalog_store
                                    argus::bus CLI11::CLI11 spdlog::spdlog fmt::fmt
                                    PkgConfig::HTTPLIB)  # --api: argusd's HTTP API
install(TARGETS argus RUNTIME DESTINATION bin)
