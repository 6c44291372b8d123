argus_add_test_suite(pipeline LIBS argus::pipeline yaml-cpp LABELS unit)
