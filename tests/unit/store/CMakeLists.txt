argus_add_test_suite(store LIBS argus::store PkgConfig::PQXX LABELS unit)
