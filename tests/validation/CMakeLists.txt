# Validation against published tables and reference outputs (label "validation"): the SGP4
# verification set, seed 001's maneuver cases, seed 000's entry tables.
set(validation_libs argus::astro argus::io argus::maneuver argus::pipeline)
if(TARGET argus::entry)
  list(APPEND validation_libs argus::entry)
endif()
# COST: first under ctest -j; model_choice_validation alone takes 4-6 min, and started after the
# integration tests it ran on one core for its last 3 min (release ctest 748 s against 1155 s of
# test time on 2 cores).
argus_add_test_suite(validation LIBS ${validation_libs} LABELS validation TIMEOUT 900 COST 1000)
