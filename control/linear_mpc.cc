#include "control/linear_mpc.h"

#include <ClpSimplex.hpp>
#include <CoinPackedMatrix.hpp>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/require.h"

namespace uavsim::control {
namespace {

// Inside the rows' bounds by this much, so a relaxed bound is strictly reachable.
constexpr double kSlack = 1e-6;

}  // namespace

void MpcParams::validate() const {
  constexpr const char* kOwner = "MPC parameter";
  requireInRange(horizon_steps, 1, 100, kOwner, "horizon_steps");
  requirePositive(step_s, kOwner, "step_s");
  for (int i = 0; i < 3; ++i) {
    const std::string axis = "[" + std::to_string(i) + "]";
    requireNonNegative(position_weight[i], kOwner, "position_weight" + axis);
    requireNonNegative(velocity_weight[i], kOwner, "velocity_weight" + axis);
    requirePositive(accel_weight[i], kOwner, "accel_weight" + axis);
  }
  requireNonNegative(terminal_weight, kOwner, "terminal_weight");
  requirePositive(max_horizontal_accel_mps2, kOwner, "max_horizontal_accel_mps2");
  requirePositive(max_up_accel_mps2, kOwner, "max_up_accel_mps2");
  requirePositive(max_down_accel_mps2, kOwner, "max_down_accel_mps2");
  requirePositive(max_climb_speed_mps, kOwner, "max_climb_speed_mps");
  requirePositive(max_descent_speed_mps, kOwner, "max_descent_speed_mps");
  requireAtLeast(solve_period_s, kMinSolvePeriod_s, kOwner, "solve_period_s");
  requirePositive(disturbance_time_constant_s, kOwner, "disturbance_time_constant_s");
  requirePositive(max_disturbance_mps2, kOwner, "max_disturbance_mps2");
  requireNonNegative(max_iterations, kOwner, "max_iterations");
}

LinearMpc::LinearMpc(const MpcParams& params) : params_(params) {
  params_.validate();
  const int N = params_.horizon_steps;
  const double dt = params_.step_s;
  Gp_ = Eigen::MatrixXd::Zero(N, N);
  Gv_ = Eigen::MatrixXd::Zero(N, N);
  for (int k = 1; k <= N; ++k) {
    for (int j = 0; j < k; ++j) {
      Gp_(k - 1, j) = dt * dt * (k - j - 0.5);
      Gv_(k - 1, j) = dt;
    }
  }
  Eigen::VectorXd w = Eigen::VectorXd::Ones(N);
  w[N - 1] = params_.terminal_weight;
  H_ = Eigen::MatrixXd::Zero(3 * N, 3 * N);
  for (int axis = 0; axis < 3; ++axis) {
    H_.block(axis * N, axis * N, N, N) =
        2.0 * (params_.position_weight[axis] * Gp_.transpose() * w.asDiagonal() * Gp_ +
               params_.velocity_weight[axis] * Gv_.transpose() * w.asDiagonal() * Gv_ +
               params_.accel_weight[axis] * Eigen::MatrixXd::Identity(N, N));
  }

  // Rows: 2N of the octagon's diagonal faces, N of the vertical speed.
  std::vector<int> rows, cols;
  std::vector<double> values;
  auto add = [&](int row, int col, double v) {
    rows.push_back(row);
    cols.push_back(col);
    values.push_back(v);
  };
  for (int k = 0; k < N; ++k) {
    add(2 * k, k, 1.0);
    add(2 * k, N + k, 1.0);
    add(2 * k + 1, k, 1.0);
    add(2 * k + 1, N + k, -1.0);
  }
  for (int k = 1; k <= N; ++k) {
    for (int j = 0; j < k; ++j) add(2 * N + k - 1, 2 * N + j, dt);
  }
  const int n_rows = 3 * N;
  const int n_cols = 3 * N;
  const CoinPackedMatrix A(true, rows.data(), cols.data(), values.data(),
                           static_cast<CoinBigIndex>(values.size()));
  const double face = horizontalFace_mps2();
  std::vector<double> col_lower(n_cols), col_upper(n_cols);
  for (int k = 0; k < N; ++k) {
    col_lower[k] = col_lower[N + k] = -face;
    col_upper[k] = col_upper[N + k] = face;
    col_lower[2 * N + k] = -params_.max_down_accel_mps2;
    col_upper[2 * N + k] = params_.max_up_accel_mps2;
  }
  row_lower_.assign(n_rows, 0.0);
  row_upper_.assign(n_rows, 0.0);
  for (int k = 0; k < 2 * N; ++k) {
    row_lower_[k] = -std::numbers::sqrt2 * face;
    row_upper_[k] = std::numbers::sqrt2 * face;
  }
  objective_.assign(n_cols, 0.0);

  model_ = std::make_unique<ClpSimplex>();
  model_->messageHandler()->setLogLevel(0);
  model_->loadProblem(A, col_lower.data(), col_upper.data(), objective_.data(), row_lower_.data(),
                      row_upper_.data());
  // Clp takes the Hessian's lower triangle, column by column (each off-diagonal once).
  std::vector<CoinBigIndex> start;
  std::vector<int> index;
  std::vector<double> element;
  for (int c = 0; c < n_cols; ++c) {
    start.push_back(static_cast<CoinBigIndex>(index.size()));
    for (int r = c; r < n_cols; ++r) {
      if (H_(r, c) != 0.0) {
        index.push_back(r);
        element.push_back(H_(r, c));
      }
    }
  }
  start.push_back(static_cast<CoinBigIndex>(index.size()));
  model_->loadQuadraticObjective(n_cols, start.data(), index.data(), element.data());
  model_->setMaximumIterations(params_.max_iterations);
}

LinearMpc::~LinearMpc() = default;

double LinearMpc::horizontalFace_mps2() const {
  return params_.max_horizontal_accel_mps2 * std::cos(std::numbers::pi / 8.0);
}

Eigen::VectorXd LinearMpc::gradient(const Eigen::Vector3d& p_W, const Eigen::Vector3d& v_W,
                                    const Eigen::Matrix3Xd& d_W,
                                    const std::vector<ReferencePoint>& preview) const {
  const int N = params_.horizon_steps;
  if (static_cast<int>(preview.size()) != N + 1) {
    throw std::invalid_argument("LinearMpc: the preview has " + std::to_string(preview.size()) +
                                " points; expected horizon_steps + 1 = " + std::to_string(N + 1));
  }
  if (d_W.cols() != N) {
    throw std::invalid_argument("LinearMpc: the disturbance has " + std::to_string(d_W.cols()) +
                                " steps; expected horizon_steps = " + std::to_string(N));
  }
  const double dt = params_.step_s;
  Eigen::VectorXd w = Eigen::VectorXd::Ones(N);
  w[N - 1] = params_.terminal_weight;
  Eigen::VectorXd f(3 * N);
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::VectorXd dp = Gp_ * d_W.row(axis).transpose();
    Eigen::VectorXd dv = Gv_ * d_W.row(axis).transpose();
    Eigen::VectorXd ar(N);
    for (int k = 1; k <= N; ++k) {
      const double kt = k * dt;
      dp[k - 1] += p_W[axis] + kt * v_W[axis] - preview[k].p_W[axis];
      dv[k - 1] += v_W[axis] - preview[k].v_W[axis];
      ar[k - 1] = preview[k - 1].a_W[axis];
    }
    f.segment(axis * N, N) =
        2.0 * (params_.position_weight[axis] * Gp_.transpose() * w.asDiagonal() * dp +
               params_.velocity_weight[axis] * Gv_.transpose() * w.asDiagonal() * dv -
               params_.accel_weight[axis] * ar);
  }
  return f;
}

Eigen::VectorXd LinearMpc::predictedVerticalSpeed(double v_z, double d_z,
                                                  const Eigen::Matrix3Xd& a_W) const {
  const int N = params_.horizon_steps;
  Eigen::VectorXd v(N);
  double vk = v_z;
  for (int k = 0; k < N; ++k) {
    vk += params_.step_s * (a_W(2, k) + d_z);
    v[k] = vk;
  }
  return v;
}

MpcSolution LinearMpc::solve(const Eigen::Vector3d& p_W, const Eigen::Vector3d& v_W,
                             const Eigen::Vector3d& d_W,
                             const std::vector<ReferencePoint>& preview) {
  return solveStepwise(p_W, v_W, d_W.replicate(1, params_.horizon_steps), preview);
}

MpcSolution LinearMpc::solveStepwise(const Eigen::Vector3d& p_W, const Eigen::Vector3d& v_W,
                                     const Eigen::Matrix3Xd& d_W,
                                     const std::vector<ReferencePoint>& preview) {
  const int N = params_.horizon_steps;
  const double dt = params_.step_s;
  const Eigen::VectorXd f = gradient(p_W, v_W, d_W, preview);
  for (int j = 0; j < 3 * N; ++j) model_->setObjectiveCoefficient(j, f[j]);
  // The vertical speed rows: v_z,k = v_free,k + dt sum_{j<k} a_z,j.
  const Eigen::VectorXd v_free_z = Gv_ * d_W.row(2).transpose();
  for (int k = 1; k <= N; ++k) {
    const double v_free = v_W.z() + v_free_z[k - 1];
    const double hi = std::max(params_.max_climb_speed_mps,
                               v_free - k * dt * params_.max_down_accel_mps2 + kSlack);
    const double lo = std::min(-params_.max_descent_speed_mps,
                               v_free + k * dt * params_.max_up_accel_mps2 - kSlack);
    model_->setRowLower(2 * N + k - 1, lo - v_free);
    model_->setRowUpper(2 * N + k - 1, hi - v_free);
  }
  model_->primal();
  MpcSolution s;
  s.clp_status = model_->status();
  s.iterations = model_->numberIterations();
  s.optimal = s.clp_status == 0 && model_->isProvenOptimal();
  s.a_W.resize(3, N);
  const double* x = model_->primalColumnSolution();
  for (int axis = 0; axis < 3; ++axis) {
    for (int k = 0; k < N; ++k) s.a_W(axis, k) = x[axis * N + k];
  }
  if (!s.optimal || !s.a_W.allFinite()) {
    s.optimal = false;
    // A failed solve leaves the basis in an unknown state: start the next one afresh.
    model_->allSlackBasis(true);
  }
  return s;
}

}  // namespace uavsim::control
