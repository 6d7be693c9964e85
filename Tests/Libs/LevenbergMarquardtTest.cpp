// Levenberg-Marquardt on hand-made points with known answers: a circle through points of a
// known circle, a straight line against its closed-form least-squares fit (parameters and
// standard errors), Huber's location of a sample with an outlier worked out by hand, and the
// errors for residuals that cannot determine the parameters.
#include "Libs/Math/LevenbergMarquardt.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

using namespace tessera;

TEST(LevenbergMarquardt, FindsTheCircleThroughPointsOfAKnownCircle)
{
  // Eight points of the circle around (3, 2) of radius 5; the start is far off.
  std::vector<Eigen::Vector2d> points;
  for(int k = 0; k < 8; ++k)
  {
    const double a = 0.3 + k * 2.0 * M_PI / 8.0;
    points.emplace_back(3.0 + 5.0 * std::cos(a), 2.0 + 5.0 * std::sin(a));
  }
  const ResidualFunction distances = [&](const Eigen::VectorXd& x)
  {
    Eigen::VectorXd r(static_cast<Eigen::Index>(points.size()));
    for(std::size_t i = 0; i < points.size(); ++i)
      r(static_cast<Eigen::Index>(i)) = (points[i] - x.head<2>()).norm() - x(2);
    return r;
  };
  const LeastSquaresResult fit = levenbergMarquardt(distances, Eigen::Vector3d(0.0, 0.0, 1.0));
  EXPECT_TRUE(fit.converged);
  EXPECT_NEAR(fit.parameters(0), 3.0, 1e-7);
  EXPECT_NEAR(fit.parameters(1), 2.0, 1e-7);
  EXPECT_NEAR(fit.parameters(2), 5.0, 1e-7);
  EXPECT_LT(fit.cost, 1e-14);
  EXPECT_GT(fit.initialCost, 10.0);
}

TEST(LevenbergMarquardt, AStraightLineIsTheClosedFormFitWithItsStandardErrors)
{
  // y = 2 x + 1 with the residuals +0.1, -0.2, 0.15, -0.05, 0, 0.1 added by hand.
  const std::vector<double> xs = {0.0, 1.0, 2.0, 3.0, 4.0, 5.0};
  const std::vector<double> noise = {0.1, -0.2, 0.15, -0.05, 0.0, 0.1};
  Eigen::MatrixXd design(6, 2);
  Eigen::VectorXd ys(6);
  for(int i = 0; i < 6; ++i)
  {
    design(i, 0) = xs[static_cast<std::size_t>(i)];
    design(i, 1) = 1.0;
    ys(i) = 2.0 * xs[static_cast<std::size_t>(i)] + 1.0 + noise[static_cast<std::size_t>(i)];
  }
  // The independent answer: the normal equations, and s^2 (X^T X)^-1 with s^2 = RSS / (6 - 2).
  const Eigen::Matrix2d normal = design.transpose() * design;
  const Eigen::Vector2d closedForm = normal.inverse() * design.transpose() * ys;
  const double rss = (design * closedForm - ys).squaredNorm();
  const Eigen::Vector2d errors = (rss / 4.0 * normal.inverse()).diagonal().cwiseSqrt();

  const LeastSquaresResult fit = levenbergMarquardt(
      [&](const Eigen::VectorXd& p) -> Eigen::VectorXd { return design * p - ys; }, Eigen::Vector2d(-1.0, 5.0));
  EXPECT_NEAR(fit.parameters(0), closedForm(0), 1e-8);
  EXPECT_NEAR(fit.parameters(1), closedForm(1), 1e-8);
  EXPECT_NEAR(fit.cost, 0.5 * rss, 1e-10);
  EXPECT_NEAR(fit.standardErrors(0), errors(0), 1e-6);
  EXPECT_NEAR(fit.standardErrors(1), errors(1), 1e-6);
}

TEST(LevenbergMarquardt, HubersLocationOfASampleWithAnOutlierIsTheHandWorkedOne)
{
  // Data 0, 0, 0, 0, 10, threshold 1: at the minimum the four zeros pull with -4 mu and the
  // outlier with a constant 1 (its derivative is capped at the threshold), so mu = 0.25.
  const std::vector<double> data = {0.0, 0.0, 0.0, 0.0, 10.0};
  const ResidualFunction huber = [&](const Eigen::VectorXd& mu)
  {
    Eigen::VectorXd r(5);
    for(int i = 0; i < 5; ++i)
      r(i) = huberResidual(data[static_cast<std::size_t>(i)] - mu(0), 1.0);
    return r;
  };
  const LeastSquaresResult fit = levenbergMarquardt(huber, Eigen::VectorXd::Constant(1, 2.0));
  EXPECT_NEAR(fit.parameters(0), 0.25, 1e-6);
  // The mean would be 2: least squares without the loss is pulled that far.
  EXPECT_DOUBLE_EQ(huberResidual(0.5, 1.0), 0.5);
  EXPECT_DOUBLE_EQ(huberResidual(-3.0, 1.0), -std::sqrt(5.0));
}

namespace
{
std::string errorOf(const ResidualFunction& residuals, const Eigen::VectorXd& start, const LeastSquaresOptions& options)
{
  try
  {
    levenbergMarquardt(residuals, start, options);
  }
  catch(const std::invalid_argument& e)
  {
    return e.what();
  }
  return "no error";
}
} // namespace

TEST(LevenbergMarquardt, ResidualsThatCannotDetermineTheParametersAreErrorsNamingThem)
{
  LeastSquaresOptions options;
  options.names = {"tilt", "roll", "angle"};
  const Eigen::Vector3d start(0.0, 0.0, 0.0);
  // Two residuals for three parameters.
  EXPECT_NE(errorOf([](const Eigen::VectorXd& x) -> Eigen::VectorXd { return x.head<2>(); }, start, options)
                .find("2 residuals cannot determine 3 parameters"),
            std::string::npos);
  // "roll" changes nothing.
  const ResidualFunction ignoresRoll = [](const Eigen::VectorXd& x) -> Eigen::VectorXd
  { return Eigen::Vector4d(x(0) - 1.0, x(2) + 1.0, x(0) + x(2), 2.0 * x(0)); };
  EXPECT_NE(errorOf(ignoresRoll, start, options).find("'roll' changes none of the residuals"), std::string::npos)
      << errorOf(ignoresRoll, start, options);
  // Only tilt + roll is seen.
  const ResidualFunction sumOnly = [](const Eigen::VectorXd& x) -> Eigen::VectorXd
  { return Eigen::Vector4d(x(0) + x(1) - 1.0, 2.0 * (x(0) + x(1)), x(2), x(2) - 3.0); };
  const std::string error = errorOf(sumOnly, start, options);
  EXPECT_NE(error.find("do not tell 'tilt', 'roll' apart"), std::string::npos) << error;
  // A residual count that changes between calls.
  int calls = 0;
  const ResidualFunction changing = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd
  { return Eigen::VectorXd::Constant(++calls > 1 ? 4 : 5, x(0)); };
  EXPECT_NE(errorOf(changing, Eigen::VectorXd::Zero(1), {}).find("returned 4 residuals, earlier 5"), std::string::npos);
}
