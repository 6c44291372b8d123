argus_add_test_suite(astro LIBS argus::astro LABELS unit)
