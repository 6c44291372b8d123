argus_add_test_suite(io LIBS argus::io LABELS unit)
