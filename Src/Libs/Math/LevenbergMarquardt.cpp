#include "Libs/Math/LevenbergMarquardt.h"

#include "Framework/Validation.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>

namespace tessera
{
void LeastSquaresOptions::validate() const
{
  checkAtLeast("maxIterations", maxIterations, 1);
  checkPositive("initialDamping", initialDamping);
  checkPositive("relativeStep", relativeStep);
  checkPositive("relativeDecrease", relativeDecrease);
  checkPositive("minCurvatureRatio", minCurvatureRatio);
  for(const double step : steps)
    checkPositive("steps", step);
}

namespace
{
std::string nameOf(const LeastSquaresOptions& options, Eigen::Index i)
{
  return static_cast<std::size_t>(i) < options.names.size() ? "'" + options.names[static_cast<std::size_t>(i)] + "'"
                                                            : "parameter " + std::to_string(i);
}

Eigen::VectorXd evaluate(const ResidualFunction& residuals, const Eigen::VectorXd& x, Eigen::Index count)
{
  Eigen::VectorXd r = residuals(x);
  if(r.size() != count)
    throw std::invalid_argument("least squares: the residual function returned " + std::to_string(r.size()) +
                                " residuals, earlier " + std::to_string(count));
  return r;
}

Eigen::MatrixXd jacobian(const ResidualFunction& residuals, const Eigen::VectorXd& x, Eigen::Index count,
                         const LeastSquaresOptions& options)
{
  Eigen::MatrixXd j(count, x.size());
  for(Eigen::Index k = 0; k < x.size(); ++k)
  {
    const double h = options.steps.empty() ? 1e-6 : options.steps[static_cast<std::size_t>(k)];
    Eigen::VectorXd plus = x, minus = x;
    plus(k) += h;
    minus(k) -= h;
    j.col(k) = (evaluate(residuals, plus, count) - evaluate(residuals, minus, count)) / (2.0 * h);
  }
  return j;
}

/** Throws unless J^T J, scaled to a unit diagonal, is well away from singular. */
void checkDetermined(const Eigen::MatrixXd& curvature, const LeastSquaresOptions& options)
{
  const Eigen::VectorXd diagonal = curvature.diagonal();
  for(Eigen::Index k = 0; k < diagonal.size(); ++k)
    if(!(diagonal(k) > 0.0))
      throw std::invalid_argument("least squares: " + nameOf(options, k) + " changes none of the residuals");
  const Eigen::VectorXd scale = diagonal.cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd scaled = scale.asDiagonal() * curvature * scale.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(scaled);
  if(eigen.eigenvalues()(0) < options.minCurvatureRatio)
  {
    // The eigenvector of the smallest eigenvalue says which parameters trade off against each other.
    const Eigen::VectorXd v = eigen.eigenvectors().col(0);
    std::string involved;
    for(Eigen::Index k = 0; k < v.size(); ++k)
      if(std::abs(v(k)) > 0.1)
        involved += (involved.empty() ? "" : ", ") + nameOf(options, k);
    throw std::invalid_argument("least squares: the residuals do not tell " + involved +
                                " apart (their effects are linearly dependent)");
  }
}
} // namespace

LeastSquaresResult levenbergMarquardt(const ResidualFunction& residuals, const Eigen::VectorXd& start,
                                      const LeastSquaresOptions& options)
{
  options.validate();
  const Eigen::Index n = start.size();
  if(!options.steps.empty() && options.steps.size() != static_cast<std::size_t>(n))
    throw std::invalid_argument("least squares: " + std::to_string(options.steps.size()) + " steps for " +
                                std::to_string(n) + " parameters");
  LeastSquaresResult result;
  result.parameters = start;
  Eigen::VectorXd r = residuals(start);
  const Eigen::Index m = r.size();
  if(m < n)
    throw std::invalid_argument("least squares: " + std::to_string(m) + " residuals cannot determine " +
                                std::to_string(n) + " parameters");
  if(!r.allFinite())
    throw std::invalid_argument("least squares: a residual is not finite at the start");
  double cost = 0.5 * r.squaredNorm();
  result.initialCost = cost;
  double damping = options.initialDamping;
  Eigen::MatrixXd j = jacobian(residuals, result.parameters, m, options);
  checkDetermined(j.transpose() * j, options);

  while(result.iterations < options.maxIterations && !result.converged)
  {
    ++result.iterations;
    const Eigen::MatrixXd curvature = j.transpose() * j;
    const Eigen::VectorXd gradient = j.transpose() * r;
    bool accepted = false;
    while(!accepted)
    {
      Eigen::MatrixXd damped = curvature;
      damped.diagonal() += damping * curvature.diagonal();
      const Eigen::VectorXd step = damped.ldlt().solve(-gradient);
      if(step.cwiseAbs().maxCoeff() <= options.relativeStep * (result.parameters.cwiseAbs().maxCoeff() + 1.0))
      {
        result.converged = true; // at the minimum to the precision asked
        break;
      }
      const Eigen::VectorXd trial = result.parameters + step;
      const Eigen::VectorXd trialResiduals = evaluate(residuals, trial, m);
      const double trialCost = trialResiduals.allFinite() ? 0.5 * trialResiduals.squaredNorm() : INFINITY;
      if(trialCost < cost)
      {
        accepted = true;
        result.converged = cost - trialCost <= options.relativeDecrease * cost;
        result.parameters = trial;
        r = trialResiduals;
        cost = trialCost;
        damping = std::max(damping / 10.0, 1e-12);
      }
      else if((damping *= 10.0) > 1e12)
      {
        result.converged = true; // no step lowers the cost: as low as the residuals' precision lets it go
        break;
      }
    }
    if(accepted)
      j = jacobian(residuals, result.parameters, m, options);
  }
  result.cost = cost;
  const Eigen::MatrixXd curvature = j.transpose() * j;
  checkDetermined(curvature, options);
  const double variance = m > n ? 2.0 * cost / static_cast<double>(m - n) : 0.0;
  result.standardErrors = (variance * curvature.inverse()).diagonal().cwiseMax(0.0).cwiseSqrt();
  return result;
}

double huberResidual(double r, double threshold)
{
  const double size = std::abs(r);
  if(size <= threshold)
    return r;
  return std::copysign(std::sqrt(2.0 * threshold * size - threshold * threshold), r);
}
} // namespace tessera
