# libFuzzer targets, one per parser: every fuzz_<name>.cpp here becomes the executable
# fuzz_<name> (seed corpus in corpus/fuzz_<name>/, dictionary <name>.dict if present; run them
# all with run-all.sh). Built by the `fuzz` preset (clang, ARGUS_BUILD_FUZZ=ON).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ARGUS_BUILD_FUZZ needs clang (libFuzzer); use the `fuzz` preset")
endif()

# -fno-sanitize-recover makes UBSan findings crashes, which libFuzzer records and minimises.
set(ARGUS_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined
                          -fno-omit-frame-pointer)

# The parsers live in these libraries: give them coverage instrumentation (without libFuzzer's
# main) so that the fuzzer is guided by the parser code, not only by the harness.
foreach(lib argus_io argus_astro argus_maneuver)
  if(TARGET ${lib})
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link ${ARGUS_FUZZ_SANITIZERS})
    # Whatever else links them (unit tests, tools) then needs the sanitizer runtimes too.
    target_link_options(${lib} INTERFACE ${ARGUS_FUZZ_SANITIZERS})
  endif()
endforeach()

file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(source ${fuzz_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_compile_options(${name} PRIVATE ${ARGUS_WARNINGS} -fsanitize=fuzzer
                                         ${ARGUS_FUZZ_SANITIZERS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer ${ARGUS_FUZZ_SANITIZERS})
  target_link_libraries(${name} PRIVATE argus::io)
endforeach()
# The label readers of the detection score live in libs/maneuver, in a source of their own that
# needs only astro and fmt: compiled into the target here (instrumented like the parsers above),
# so that the fuzz build does not compile the whole of libs/maneuver (Ceres refinement, model
# choice) for them. The fuzz targets then build in 74 s instead of 145 s on two cores. Should
# detection_score.cpp come to need more of libs/maneuver, this link fails in CI's fuzz step.
target_sources(fuzz_labels PRIVATE ${PROJECT_SOURCE_DIR}/libs/maneuver/src/detection_score.cpp)
target_include_directories(fuzz_labels PRIVATE ${PROJECT_SOURCE_DIR}/libs/maneuver/include)
target_link_libraries(fuzz_labels PRIVATE argus::astro fmt::fmt)
