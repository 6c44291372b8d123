# The bus tests talk real DDS over loopback, with their own domain id (DDS-NOTES.md).
argus_add_test_suite(bus LIBS argus::bus LABELS unit
  ENVIRONMENT "CYCLONEDDS_URI=file://${PROJECT_SOURCE_DIR}/deploy/cyclonedds-loopback.xml;ARGUS_TEST_DOMAIN=71")
# A second process for the tests whose samples must cross loopback (bus_test_peer.cpp).
add_executable(bus_test_peer bus_test_peer.cpp)
target_compile_options(bus_test_peer PRIVATE ${ARGUS_WARNINGS})
target_link_libraries(bus_test_peer PRIVATE argus::bus)
add_dependencies(test_bus bus_test_peer)
target_compile_definitions(test_bus PRIVATE ARGUS_BUS_PEER="$<TARGET_FILE:bus_test_peer>")
