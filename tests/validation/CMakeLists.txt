# Validation against published tables and reference outputs (label "validation").
argus_add_test_suite(validation LIBS argus::astro argus::io LABELS validation)
