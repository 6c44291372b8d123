# Benchmarks (Google Benchmark). Each target builds only when its source exists, so that the
# benchmarks of different libraries can land independently.
find_package(benchmark REQUIRED)

# argus_add_benchmark(NAME LIBS ...): tools/bench/NAME.cpp -> executable NAME.
function(argus_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
    return()
  endif()
  add_executable(${name} ${name}.cpp)
  target_compile_options(${name} PRIVATE ${ARGUS_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark)
endfunction()

# Numerical propagation: full-model LEO over one day, with and without the STM.
argus_add_benchmark(propagation_bench LIBS argus::astro)
# SGP4 initialisations and propagations per second (own main: same method as satellite_js/bench.js;
# run both with sgp4_compare.sh).
argus_add_benchmark(sgp4_bench LIBS argus::astro argus::io)
# Maneuver estimation: analytic first guess and Ceres refinement time per maneuver (issue 5).
# argus::pipeline for PipelineConfig's defaults: the pipeline path runs with the daemon's settings.
argus_add_benchmark(estimation_bench LIBS argus::maneuver argus::pipeline)
# Jump detection: OD pairs and TLE pairs tested per second, detection curve (issue 4).
argus_add_benchmark(detection_bench LIBS argus::pipeline argus::maneuver argus::io)
# Atmospheric entry: analytic against numeric time per trajectory (issue 8).
if(TARGET argus::entry)
  argus_add_benchmark(entry_bench LIBS argus::entry)
endif()
# Archive readers: TLE lines and OEM states parsed per second (issue 7).
argus_add_benchmark(io_bench LIBS argus::io)
# TLE maneuver detection scored against the operators' maneuver lists on the full histories of
# shared/data/tle-maneuvers (issue 4): recall and false alarms per satellite-year (own main).
argus_add_benchmark(tle_score_bench LIBS argus::pipeline argus::maneuver argus::io fmt::fmt)
if(TARGET tle_score_bench)
  target_compile_definitions(tle_score_bench PRIVATE ARGUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
# End to end (issue 6, tools/bench/e2e_bench.sh): the DDS layer alone, OrbitState samples through
# argus::bus with Argus's QoS beside ddsperf (own main), and the latency from a maneuver's
# confirming OD to its report on DDS from a running argusd (own main).
argus_add_benchmark(dds_layer_bench LIBS argus::bus argus::io CLI11::CLI11)
argus_add_benchmark(report_latency_bench LIBS argus::bus argus::io CLI11::CLI11)
