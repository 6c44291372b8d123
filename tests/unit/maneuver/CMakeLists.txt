# Ceres for solver_logging_test.cpp, which makes Ceres log through glog on purpose.
argus_add_test_suite(maneuver LIBS argus::maneuver Ceres::ceres LABELS unit)
