argus_add_test_suite(catalog_store LIBS argus::catalog_store LABELS unit)
