# Interop with a foreign DDS implementation: eProsima Fast DDS 2.9 (Debian's libfastrtps-dev,
# libfastcdr-dev and fastddsgen, installed by deploy/install-deps.sh) publishes ODs that the real
# argusd consumes and reads the reports argusd publishes (fastdds_interop_test.cpp, through the
# program fastdds_peer.cpp). DDS-NOTES.md, "Interop with Fast DDS 2.9.1", lists what it takes.
find_package(fastcdr CONFIG QUIET)
find_package(fastrtps CONFIG QUIET)
find_program(ARGUS_FASTDDSGEN fastddsgen)
# fastddsgen is a shell script around a jar: without a Java runtime it fails only at build time.
find_program(ARGUS_JAVA java)
set(missing_for_interop)
if(NOT fastcdr_FOUND)
  list(APPEND missing_for_interop "Fast CDR (libfastcdr-dev)")
endif()
if(NOT fastrtps_FOUND)
  list(APPEND missing_for_interop "Fast DDS (libfastrtps-dev)")
endif()
if(NOT ARGUS_FASTDDSGEN)
  list(APPEND missing_for_interop "fastddsgen")
endif()
if(NOT ARGUS_JAVA)
  list(APPEND missing_for_interop "a Java runtime for fastddsgen (default-jre-headless)")
endif()
if(missing_for_interop)
  list(JOIN missing_for_interop ", " missing_text)
  string(CONCAT missing_message "the Fast DDS interop test (tests/interop) is not built: "
                "${missing_text} not found (deploy/install-deps.sh installs them)")
  # CI installs them: there a missing package must fail the build, not skip the test silently.
  if(DEFINED ENV{CI})
    message(FATAL_ERROR "${missing_message}")
  endif()
  message(WARNING "${missing_message}")
  return()
endif()

# Fast DDS C++ types of proto/argus.idl, generated into the build tree at build time (never
# committed), from the same IDL that idlc turns into Argus's Cyclone types. Without -typeobject:
# a registered TypeObject would make Fast DDS announce XTypes type information, and Cyclone 0.10.2
# then ignores the endpoints (DDS-NOTES.md). -t keeps fastddsgen's preprocessor output in this
# build tree, so that builds in several trees at once never share a temporary file.
set(fastdds_types_dir ${CMAKE_CURRENT_BINARY_DIR}/fastdds_types)
set(fastdds_types_sources ${fastdds_types_dir}/argus.cxx ${fastdds_types_dir}/argusPubSubTypes.cxx)
set(fastdds_types_headers ${fastdds_types_dir}/argus.h ${fastdds_types_dir}/argusPubSubTypes.h)
add_custom_command(
  OUTPUT ${fastdds_types_sources} ${fastdds_types_headers}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${fastdds_types_dir}/tmp
  COMMAND ${ARGUS_FASTDDSGEN} -replace -t ${fastdds_types_dir}/tmp -d ${fastdds_types_dir}
          ${PROJECT_SOURCE_DIR}/proto/argus.idl
  DEPENDS ${PROJECT_SOURCE_DIR}/proto/argus.idl
  COMMENT "fastddsgen: Fast DDS types of proto/argus.idl"
  VERBATIM)
# Generated code is not Argus's: it gets neither ${ARGUS_WARNINGS} nor -Werror, so that another
# fastddsgen version's warnings cannot break the build (2.3.0's output happens to compile clean
# with them under GCC 12 and clang 14). SYSTEM keeps its header's warnings out of the peer, which
# is compiled with ${ARGUS_WARNINGS}.
add_library(argus_fastdds_types STATIC ${fastdds_types_sources} ${fastdds_types_headers})
target_include_directories(argus_fastdds_types SYSTEM PUBLIC ${fastdds_types_dir})
target_link_libraries(argus_fastdds_types PUBLIC fastrtps fastcdr)

# The peer is a Fast DDS program only: it must not link argus::bus or argus::proto, whose idlc
# header is also called argus.h (and one process with two DDS implementations tests nothing).
add_executable(fastdds_peer fastdds_peer.cpp)
target_compile_options(fastdds_peer PRIVATE ${ARGUS_WARNINGS})
target_link_libraries(fastdds_peer PRIVATE argus_fastdds_types argus::io CLI11::CLI11)

# Domain 87: every integration suite has its own (DDS-NOTES.md: unicast discovery serves few
# participants per domain per host). argusd gets the Cyclone loopback profile from the suite's
# environment; the Fast DDS peer configures its loopback transport in code.
argus_add_test_suite(interop_fastdds
  SOURCES fastdds_interop_test.cpp
  LIBS argus::store argus::io PkgConfig::HTTPLIB
  LABELS integration
  TIMEOUT 180
  ENVIRONMENT "CYCLONEDDS_URI=file://${PROJECT_SOURCE_DIR}/deploy/cyclonedds-loopback.xml"
  DEFINITIONS ARGUSD_BIN="$<TARGET_FILE:argusd>" ARGUS_BIN="$<TARGET_FILE:argus>"
              FASTDDS_PEER_BIN="$<TARGET_FILE:fastdds_peer>" ARGUS_TEST_DOMAIN=87)
# child_process.hpp: starting the real binaries (argus simulates the scenario).
target_include_directories(test_interop_fastdds PRIVATE ${PROJECT_SOURCE_DIR}/tests/integration)
add_dependencies(test_interop_fastdds argusd argus fastdds_peer)
