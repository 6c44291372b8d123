// route_solver_logs: Ceres's glog lines reach the handler and not stderr. The trigger is the one
// argusd met in practice: ceres::Covariance on a rank-deficient fit, which logs an ERROR line.
#include "argus/maneuver/solver_logging.hpp"

#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include <mutex>
#include <string>
#include <vector>

namespace argus::maneuver {
namespace {

// Two residuals that both see only x + y: a 2x2 Jacobian of rank 1 (Ceres checks the
// Jacobian's singular values, so it needs at least as many residuals as parameters to see it).
struct SumResidual {
  template <class T>
  bool operator()(const T* x, const T* y, T* residual) const {
    residual[0] = x[0] + y[0] - T(1.0);
    residual[1] = T(2.0) * (x[0] + y[0]) - T(2.5);
    return true;
  }
};

TEST(SolverLogging, CeresLinesReachTheHandlerNotStderr) {
  static std::mutex mutex;
  static std::vector<std::pair<SolverLogLevel, std::string>> lines;
  route_solver_logs([](SolverLogLevel level, std::string_view line) {
    const std::lock_guard lock(mutex);
    lines.emplace_back(level, std::string(line));
  });
  double x = 0.3;
  double y = 0.2;
  ceres::Problem problem;
  problem.AddResidualBlock(new ceres::AutoDiffCostFunction<SumResidual, 2, 1, 1>(new SumResidual),
                           nullptr, &x, &y);
  ceres::Covariance::Options options;
  options.algorithm_type = ceres::DENSE_SVD;
  ceres::Covariance covariance(options);
  const std::vector<std::pair<const double*, const double*>> blocks = {
      {&x, &x}, {&x, &y}, {&y, &y}};
  ::testing::internal::CaptureStderr();
  EXPECT_FALSE(covariance.Compute(blocks, &problem));  // rank deficient: refused, and logged
  const std::string stderr_text = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(stderr_text, "");
  const std::lock_guard lock(mutex);
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.back().first, SolverLogLevel::Error);
  EXPECT_NE(lines.back().second.find("rank deficient"), std::string::npos) << lines.back().second;
}

}  // namespace
}  // namespace argus::maneuver
