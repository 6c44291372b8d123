# The bus tests talk real DDS over loopback (CYCLONEDDS_URI: the loopback profile) on their own
# domain id, 71 (DDS-NOTES.md); ARGUS_TEST_DOMAIN in the environment overrides it.
argus_add_test_suite(bus LIBS argus::bus LABELS unit
  ENVIRONMENT "CYCLONEDDS_URI=file://${PROJECT_SOURCE_DIR}/deploy/cyclonedds-loopback.xml")
# A second process for the tests whose samples must cross loopback (bus_test_peer.cpp).
add_executable(bus_test_peer bus_test_peer.cpp)
target_compile_options(bus_test_peer PRIVATE ${ARGUS_WARNINGS})
target_link_libraries(bus_test_peer PRIVATE argus::bus)
add_dependencies(test_bus bus_test_peer)
target_compile_definitions(test_bus PRIVATE ARGUS_BUS_PEER="$<TARGET_FILE:bus_test_peer>")
