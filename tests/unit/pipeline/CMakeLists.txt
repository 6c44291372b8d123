argus_add_test_suite(pipeline LIBS argus::pipeline argus::entry yaml-cpp LABELS unit)
