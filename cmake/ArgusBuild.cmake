# Build helpers shared by every Argus target: warnings, sanitizers, libraries and tests.

# Warnings are errors for Argus's own code (never for generated or third-party code).
set(ARGUS_WARNINGS -Wall -Wextra -Werror -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(ARGUS_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC's -Wmaybe-uninitialized is flow-sensitive, and the sanitizers' instrumentation at -O1
  # (the dev preset) hides the initialisation from it: GCC 12 flagged the Eigen vector inside a
  # std::optional that io::Burn's sigmas hold, a false positive the release build (-O2, no
  # sanitizer) does not see. The release build, which CI runs first, keeps the warning.
  list(APPEND ARGUS_WARNINGS -Wno-maybe-uninitialized)
endif()

if(ARGUS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Eigen stops trusting malloc's 16-byte alignment when it sees __SANITIZE_ADDRESS__ and then
  # allocates with its own offset scheme; Debian's libceres.a, built without ASan, uses plain
  # malloc/free. Eigen's allocation templates are inline, and where both sides instantiate them
  # the linker keeps one: Ceres's covariance code then freed a block our instantiation had
  # allocated at an offset ("free on address which was not malloc()-ed", first hit by a
  # parameter block with a manifold, RefineOptions::radial_thrust). Our code keeps Ceres's
  # setting instead: on x86-64 ASan's malloc returns 16-byte aligned blocks, as the ABI requires.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

# argus_add_library(NAME DEPS ...): the library libs/NAME as target argus_NAME (alias argus::NAME).
# Public headers are libs/NAME/include/argus/NAME/*.hpp; sources are every .cpp under libs/NAME/src
# (globbed so that adding a file is one step).
function(argus_add_library name)
  cmake_parse_arguments(ARG "" "" "PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  if(NOT sources)
    message(FATAL_ERROR "libs/${name} has no sources under src/")
  endif()
  add_library(argus_${name} STATIC ${sources})
  add_library(argus::${name} ALIAS argus_${name})
  target_include_directories(argus_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_options(argus_${name} PRIVATE ${ARGUS_WARNINGS})
  target_link_libraries(argus_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
endfunction()

# argus_add_test_suite(NAME LIBS ... [LABELS ...] [ENVIRONMENT VAR=VALUE] [DEFINITIONS ...]
#                      [SOURCES ...] [TIMEOUT s] [COST c]): one GoogleTest executable test_NAME
# from SOURCES (default: every *_test.cpp in the current folder); each TEST becomes its own ctest
# entry. Labels let CI pick suites (unit, integration, validation). ENVIRONMENT takes ONE variable
# (CMake 3.25's gtest_discover_tests flattens a list of them); pass anything else as compile
# DEFINITIONS. COST (ctest's test property): under ctest -j, tests of higher cost start first.
# A fresh clone has no timings of earlier runs for ctest to order by, and a suite with minutes-long
# tests started last leaves one core idle while they finish.
include(GoogleTest)
find_package(GTest REQUIRED)
function(argus_add_test_suite name)
  cmake_parse_arguments(ARG "" "TIMEOUT;ENVIRONMENT;COST" "LIBS;LABELS;SOURCES;DEFINITIONS" ${ARGN})
  if(NOT ARG_SOURCES)
    file(GLOB ARG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
  endif()
  if(NOT ARG_SOURCES)
    message(WARNING "test suite ${name}: no *_test.cpp in ${CMAKE_CURRENT_SOURCE_DIR}")
    return()
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  if(NOT ARG_COST)
    set(ARG_COST 0)
  endif()
  add_executable(test_${name} ${ARG_SOURCES})
  # The tests' own code at -O1 in the optimised builds, but for the validation suites; the
  # libraries they test keep -O2. Their sources are half of what a build compiles (GoogleTest's
  # macros, JSON and fixtures in every file), at -O2 a third slower to compile than at -O1
  # (confirmation_test.cpp: 20.5 s against 13 s, GCC 12), while the unit tests take seconds and
  # the integration tests' time is spent in argus and argusd. The validation suites run minutes
  # of the libraries' numerics in their own process, where an inline function the linker takes
  # from a test object would run at -O1.
  target_compile_options(test_${name} PRIVATE ${ARGUS_WARNINGS})
  if(NOT "validation" IN_LIST ARG_LABELS)
    target_compile_options(test_${name} PRIVATE $<$<CONFIG:RelWithDebInfo,Release>:-O1>)
  endif()
  target_compile_definitions(test_${name} PRIVATE
    ARGUS_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    ARGUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ARGUS_BINARY_DIR="${PROJECT_BINARY_DIR}"
    ${ARG_DEFINITIONS})
  target_include_directories(test_${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_link_libraries(test_${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  gtest_discover_tests(test_${name}
    DISCOVERY_MODE PRE_TEST
    # ENVIRONMENT last: when empty, the flattened list would otherwise give it the next key.
    PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT} COST ${ARG_COST}
               ENVIRONMENT "${ARG_ENVIRONMENT}")
endfunction()
