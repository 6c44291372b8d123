# Integration tests: the real argusd and argus binaries over real DDS on loopback, each test
# binary with its own domain id (DDS-NOTES.md: unicast discovery serves few participants per
# domain per host).
set(argus_integration_definitions
  ARGUSD_BIN="$<TARGET_FILE:argusd>" ARGUS_BIN="$<TARGET_FILE:argus>")
argus_add_test_suite(integration_daemon
  SOURCES daemon_dds_test.cpp daemon_api_test.cpp
  LIBS argus::bus argus::store argus::io PkgConfig::HTTPLIB
  LABELS integration
  TIMEOUT 240
  ENVIRONMENT "CYCLONEDDS_URI=file://${PROJECT_SOURCE_DIR}/deploy/cyclonedds-loopback.xml"
  DEFINITIONS ${argus_integration_definitions} ARGUS_TEST_DOMAIN=72)
# COST: argus simulate -> argus detect scenarios of 1-3 min start early under ctest -j
# (ArgusBuild.cmake), after the validation suite.
argus_add_test_suite(integration_cli
  SOURCES cli_test.cpp query_plot_test.cpp
  LIBS argus::store argus::io
  LABELS integration
  COST 100
  DEFINITIONS ${argus_integration_definitions})
# Archives (TLE histories, OEMs) replayed over DDS against `argus detect` on the same files.
argus_add_test_suite(integration_replay
  SOURCES archive_replay_test.cpp
  LIBS argus::store argus::io
  LABELS integration
  TIMEOUT 240
  ENVIRONMENT "CYCLONEDDS_URI=file://${PROJECT_SOURCE_DIR}/deploy/cyclonedds-loopback.xml"
  DEFINITIONS ${argus_integration_definitions} ARGUS_TEST_DOMAIN=76)
add_dependencies(test_integration_replay argusd argus)
add_dependencies(test_integration_daemon argusd argus)
add_dependencies(test_integration_cli argusd argus)
# Deployment: DDS Security (Cyclone's plugins with the test PKI of
# deploy/security/make-test-pki.sh), the systemd notification protocol, and two sharded
# instances on one PostgreSQL (ARGUS_TEST_POSTGRES_URL, from tests/run-all.sh). Each child process
# gets its own profile in its environment, so no CYCLONEDDS_URI for the suite.
argus_add_test_suite(integration_deploy
  SOURCES dds_security_test.cpp service_notify_test.cpp shard_test.cpp
  LIBS argus::store argus::io argus::bus PkgConfig::PQXX
  LABELS integration
  TIMEOUT 240
  DEFINITIONS ${argus_integration_definitions} ARGUS_TEST_DOMAIN=79
              ARGUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_integration_deploy argusd argus)
# Fault tests: argusd killed mid-replay and restarted; its PostgreSQL restarted mid-run (a
# private server), on domains 84 and 85. Children get the loopback profile in their environment.
argus_add_test_suite(integration_faults
  SOURCES durability_test.cpp
  LIBS argus::store argus::io PkgConfig::HTTPLIB PkgConfig::PQXX
  LABELS integration
  TIMEOUT 600
  DEFINITIONS ${argus_integration_definitions} ARGUS_TEST_DOMAIN=84
              ARGUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_integration_faults argusd argus)
# The hostile producer of the fault tests: raw idlc samples no encoder would write.
add_executable(hostile_od_producer hostile_od_producer.cpp)
target_compile_options(hostile_od_producer PRIVATE ${ARGUS_WARNINGS})
target_link_libraries(hostile_od_producer PRIVATE argus::bus)
add_dependencies(test_integration_faults hostile_od_producer)
target_compile_definitions(test_integration_faults
                           PRIVATE HOSTILE_PRODUCER_BIN="$<TARGET_FILE:hostile_od_producer>")
