#include "libmatch/eval/error_statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "libmatch/util/error.h"

namespace libmatch {
namespace {

TEST(ErrorStatistics, MeanMedianPercentileAndCurveOfKnownValues) {
  Eigen::VectorXd e(4);
  e << 0.3, 0.0, 0.2, 0.1;
  const ErrorStatistics s = SummarizeErrors(e, 0.25, 6);  // thresholds 0, .05, …, .25
  EXPECT_EQ(s.count, 4);
  EXPECT_DOUBLE_EQ(s.mean, 0.15);
  EXPECT_DOUBLE_EQ(s.median, 0.15);
  EXPECT_NEAR(s.p90, 0.27, 1e-15);  // 0.9·3 = 2.7 → 0.2 + 0.7·0.1
  EXPECT_DOUBLE_EQ(s.max, 0.3);
  ASSERT_EQ(s.curve.fraction.size(), 6);
  EXPECT_DOUBLE_EQ(s.curve.fraction(0), 0.25);  // only the 0
  EXPECT_DOUBLE_EQ(s.curve.fraction(2), 0.5);   // ≤ 0.1
  EXPECT_DOUBLE_EQ(s.curve.fraction(5), 0.75);  // 0.3 is beyond the curve
  // Trapezoids of (.25,.25,.5,.5,.75,.75) with step .05, divided by .25.
  const double area = 0.05 * (0.25 + 0.375 + 0.5 + 0.625 + 0.75);
  EXPECT_NEAR(s.auc, area / 0.25, 1e-14);
}

TEST(ErrorStatistics, AllZeroGivesFullCurve) {
  const ErrorStatistics s = SummarizeErrors(Eigen::VectorXd::Zero(10), 0.25, 101);
  EXPECT_DOUBLE_EQ(s.auc, 1.0);
  EXPECT_DOUBLE_EQ(s.mean, 0.0);
  EXPECT_DOUBLE_EQ(s.p90, 0.0);
}

TEST(ErrorStatistics, InfiniteErrorsAreCountedButLeftOutOfTheMean) {
  Eigen::VectorXd e(3);
  e << 1.0, std::numeric_limits<double>::infinity(), 3.0;
  const ErrorStatistics s = SummarizeErrors(e, 1.0, 11);
  EXPECT_EQ(s.num_infinite, 1);
  EXPECT_DOUBLE_EQ(s.mean, 2.0);
  EXPECT_DOUBLE_EQ(s.median, 3.0);
  EXPECT_TRUE(std::isinf(s.p90));
  EXPECT_NEAR(s.curve.fraction(10), 1.0 / 3.0, 1e-15);
}

TEST(ErrorStatistics, NanIsRefused) {
  Eigen::VectorXd e(2);
  e << 1.0, std::nan("");
  EXPECT_THROW(SummarizeErrors(e, 1.0, 11), InputError);
  EXPECT_THROW(SummarizeErrors(Eigen::VectorXd::Zero(2), 1.0, 1), InputError);
}

}  // namespace
}  // namespace libmatch
