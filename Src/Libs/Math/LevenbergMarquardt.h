// Non-linear least squares by Levenberg and Marquardt: the parameters x that minimise
// 0.5 * |r(x)|^2 for a residual function r, with the Jacobian by central differences (the
// residuals may come from code nobody wants to differentiate by hand, e.g. a projection
// followed by a search for the nearest field marking). Marquardt's scaling makes the
// damping independent of the parameters' units. After the fit, the parameters' standard
// errors from the curvature at the minimum and the residuals' spread.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

namespace tessera
{
struct LeastSquaresOptions
{
  std::vector<std::string> names; // of the parameters, for errors; empty: "parameter <index>"
  std::vector<double> steps;      // of the central differences, one a parameter; empty: 1e-6 each
  int maxIterations = 100;
  double initialDamping = 1e-3;     // lambda, relative to the curvature's diagonal
  double relativeStep = 1e-10;      // converged when no parameter moves by more than this (relative)
  double relativeDecrease = 1e-12;  // converged when an accepted step lowers the cost by less than this share
  double minCurvatureRatio = 1e-10; // the scaled curvature's smallest eigenvalue below this: not determined

  /** Counts and tolerances > 0, steps (if given) > 0. */
  void validate() const;
};

struct LeastSquaresResult
{
  Eigen::VectorXd parameters;
  Eigen::VectorXd standardErrors;       // sqrt of the covariance's diagonal: s^2 (J^T J)^-1, s^2 = |r|^2 / (m - n)
  double initialCost = 0.0, cost = 0.0; // 0.5 * |r|^2 at the start and at the end
  int iterations = 0;
  bool converged = false; // false: stopped by maxIterations
};

/** Residuals of the parameters; the same number of them for every x. */
using ResidualFunction = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;

/**
 * Minimises from `start`. An error (std::invalid_argument) when there are fewer residuals
 * than parameters, when the residuals' count changes, when a residual is not finite at the
 * start, and when the residuals do not determine the parameters (a parameter that changes
 * none of them, or parameters whose effects cannot be told apart), naming the parameters.
 */
LeastSquaresResult levenbergMarquardt(const ResidualFunction& residuals, const Eigen::VectorXd& start,
                                      const LeastSquaresOptions& options = {});

/**
 * Huber's robust loss written as a residual: r itself up to `threshold`, beyond it a value
 * whose square is 2 * threshold * |r| - threshold^2, so that least squares of the result
 * minimises Huber's loss (linear in far outliers, quadratic near the fit).
 */
double huberResidual(double r, double threshold);
} // namespace tessera
