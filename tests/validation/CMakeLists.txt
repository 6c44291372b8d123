# Validation against published tables and reference outputs (label "validation"): the SGP4
# verification set, seed 001's maneuver cases, seed 000's entry tables.
set(validation_libs argus::astro argus::io argus::maneuver argus::pipeline)
if(TARGET argus::entry)
  list(APPEND validation_libs argus::entry)
endif()
argus_add_test_suite(validation LIBS ${validation_libs} LABELS validation TIMEOUT 900)
