argus_add_test_suite(entry LIBS argus::entry LABELS unit)
