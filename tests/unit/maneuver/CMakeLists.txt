argus_add_test_suite(maneuver LIBS argus::maneuver LABELS unit)
