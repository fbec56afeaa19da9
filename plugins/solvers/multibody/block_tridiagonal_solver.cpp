#include "block_tridiagonal_solver.h"
#include "aligned_vector.h"

#include <algorithm>
#include <cmath>

namespace tdsim::multibody {

// Notation: D_i = A(i, i); U_i = the 6 nonzero columns of A(i, i+1) (the frame of beam
// i + 1); Lr_i = the 6 nonzero rows of A(i+1, i). Upper half (i < m), downwards:
//   S_0 = D_0, X_i = S_i^-1 U_i, S_(i+1) = D_(i+1) - [Lr_i X_i in its top-left 6 x 6].
// Lower half (i > m), upwards:
//   T_(nb-1) = D_(nb-1), W_i = T_i^-1 E_6 (its first 6 columns), T_(i-1) = D_(i-1) - U_(i-1) W_i[0:6] Lr_(i-1).
// Middle: Z = D_m - [Lr_(m-1) X_(m-1)] - U_m W_(m+1)[0:6] Lr_m.

BlockTridiagonalSolver::BlockTridiagonalSolver(const BlockTridiagonalMatrix& matrix, int threads,
                                               std::unique_ptr<LinearSolver> fallback)
    : matrix_(matrix), threads_(std::max(1, threads)), fallback_(std::move(fallback)) {
  nb_ = matrix_.block_count();
  middle_ = nb_ / 2;
  offsets_ = matrix_.offsets();
  sizes_.resize(nb_);
  for (int i = 0; i < nb_; ++i) sizes_[i] = matrix_.block_size(i);
  lu_.resize(nb_);
  coupling_.resize(nb_);
  pivot_.resize(nb_);
  partial_.resize(nb_);
  work_.assign(matrix_.size(), 0.0);
  residual_.assign(matrix_.size(), 0.0);
}

bool BlockTridiagonalSolver::analyze(int n, const int* col_ptr, const int* row_index) {
  if (n != matrix_.size()) {
    error_ = "block-tridiagonal: the pattern is not the block matrix's";
    return false;
  }
  for (int s : sizes_)
    if (s > 24 || s < 6) {
      error_ = "block-tridiagonal: a beam block is larger than 24 coordinates";
      return false;
    }
  // The fallback analyses the pattern when it is first needed: most runs never need it,
  // and KLU's analysis of erd-10km's pattern was 5 % of a static-newton operation.
  fallback_col_ptr_.assign(col_ptr, col_ptr + n + 1);
  fallback_row_index_.assign(row_index, row_index + col_ptr[n]);
  fallback_analyzed_ = false;
  return true;
}

void BlockTridiagonalSolver::eliminate_down(int first, int last) {
  for (int i = first; i < last; ++i) {
    lu_[i].compute(pivot_[i]);
    coupling_[i] = lu_[i].solve(matrix_.upper(i).leftCols(6));
    const Eigen::Matrix<double, 6, 6> update = matrix_.lower(i).topRows(6) * coupling_[i];
    if (i + 1 < last)
      pivot_[i + 1].topLeftCorner(6, 6) -= update;
    else
      into_middle_from_above_ = update;
  }
}

void BlockTridiagonalSolver::eliminate_up(int first, int last) {
  for (int i = last; i > first; --i) {
    lu_[i].compute(pivot_[i]);
    coupling_[i] = lu_[i].solve(Block::Identity(sizes_[i], sizes_[i]).leftCols(6));
    const Eigen::Matrix<double, 6, 6> w = coupling_[i].topRows(6);
    const Block update = matrix_.upper(i - 1).leftCols(6) * (w * matrix_.lower(i - 1).topRows(6));
    // The middle block is the upper half's too: its part from below waits for the join.
    if (i - 1 > first)
      pivot_[i - 1] -= update;
    else
      into_middle_from_below_ = update;
  }
}

double BlockTridiagonalSolver::row_sum_norm(int first, int last) const {
  double norm = 0.0;
  for (int i = first; i < last; ++i) {
    Vec rows = matrix_.diagonal(i).cwiseAbs().rowwise().sum();
    if (i + 1 < nb_) rows += matrix_.upper(i).cwiseAbs().rowwise().sum();
    if (i > 0) rows += matrix_.lower(i - 1).cwiseAbs().rowwise().sum();
    norm = std::max(norm, rows.maxCoeff());
  }
  return norm;
}

bool BlockTridiagonalSolver::factor(const double*) {
  fallback_factored_ = false;
  into_middle_from_above_.setZero();
  const int m = middle_;
  double norm_upper = 0.0, norm_lower = 0.0;  // infinity norm of A, for the residual test
#pragma omp parallel sections num_threads(2) if (threads_ > 1)
  {
#pragma omp section
    {
      for (int i = 0; i < m; ++i) pivot_[i] = matrix_.diagonal(i);
      eliminate_down(0, m);
      norm_upper = row_sum_norm(0, m + 1);
    }
#pragma omp section
    {
      for (int i = m + 1; i < nb_; ++i) pivot_[i] = matrix_.diagonal(i);
      eliminate_up(m, nb_ - 1);
      norm_lower = row_sum_norm(m + 1, nb_);
    }
  }
  pivot_[m] = matrix_.diagonal(m);
  if (m < nb_ - 1) pivot_[m] -= into_middle_from_below_;
  pivot_[m].topLeftCorner(6, 6) -= into_middle_from_above_;
  lu_[m].compute(pivot_[m]);
  norm_ = std::max(norm_upper, norm_lower);
  return true;
}

void BlockTridiagonalSolver::solve_blocks(double* x) {
  const int m = middle_;
  using Map = Eigen::Map<Eigen::VectorXd>;
  Eigen::Matrix<double, 6, 1> from_above = Eigen::Matrix<double, 6, 1>::Zero();
  // Forward passes: the upper half downwards (partial_ = S_i^-1 g_i), the lower half
  // upwards (partial_ = T_i^-1 h_i); g and h overwrite b in place.
#pragma omp parallel sections num_threads(2) if (threads_ > 1)
  {
#pragma omp section
    for (int i = 0; i < m; ++i) {
      partial_[i] = lu_[i].solve(Map(x + offsets_[i], sizes_[i]));
      const Eigen::Matrix<double, 6, 1> c = matrix_.lower(i).topRows(6) * partial_[i];
      if (i + 1 < m)
        Map(x + offsets_[i + 1], 6) -= c;
      else
        from_above = c;
    }
#pragma omp section
    for (int i = nb_ - 1; i > m; --i) {
      partial_[i] = lu_[i].solve(Map(x + offsets_[i], sizes_[i]));
      Map(x + offsets_[i - 1], sizes_[i - 1]) -= matrix_.upper(i - 1).leftCols(6) * partial_[i].head(6);
    }
  }
  {
    Map xm(x + offsets_[m], sizes_[m]);
    xm.head(6) -= from_above;
    xm = lu_[m].solve(Vec(xm));
  }
  // Back substitution, from the middle outwards.
#pragma omp parallel sections num_threads(2) if (threads_ > 1)
  {
#pragma omp section
    for (int i = m - 1; i >= 0; --i)
      Map(x + offsets_[i], sizes_[i]) = partial_[i] - coupling_[i] * Map(x + offsets_[i + 1], 6);
#pragma omp section
    for (int i = m + 1; i < nb_; ++i)
      Map(x + offsets_[i], sizes_[i]) =
          partial_[i] - coupling_[i] * (matrix_.lower(i - 1).topRows(6) * Map(x + offsets_[i - 1], sizes_[i - 1]));
  }
}

void BlockTridiagonalSolver::multiply(const double* x, double* y) const {
  using CMap = Eigen::Map<const Eigen::VectorXd>;
#pragma omp parallel for schedule(static) num_threads(threads_) if (threads_ > 1)
  for (int i = 0; i < nb_; ++i) {
    Eigen::Map<Eigen::VectorXd> yi(y + offsets_[i], sizes_[i]);
    yi.noalias() = matrix_.diagonal(i) * CMap(x + offsets_[i], sizes_[i]);
    if (i + 1 < nb_) yi.noalias() += matrix_.upper(i).leftCols(6) * CMap(x + offsets_[i + 1], 6);
    if (i > 0) yi.head(6).noalias() += matrix_.lower(i - 1).topRows(6) * CMap(x + offsets_[i - 1], sizes_[i - 1]);
  }
}

bool BlockTridiagonalSolver::solve(double* rhs_solution) {
  const int n = matrix_.size();
  AlignedVector& b = rhs_;
  b.assign(rhs_solution, rhs_solution + n);
  double b_norm = 0.0;
  for (double v : b) b_norm = std::max(b_norm, std::abs(v));
  solve_blocks(rhs_solution);
  // Backward error ||b - A x|| / (||A|| ||x|| + ||b||): block elimination pivots only
  // within the blocks, so check it; one step of iterative refinement, then the fallback.
  auto backward_error = [&](const double* x) {
    multiply(x, residual_.data());
    double r = 0.0, xn = 0.0;
    for (int i = 0; i < n; ++i) {
      residual_[i] = b[i] - residual_[i];
      if (!std::isfinite(residual_[i])) return HUGE_VAL;
      r = std::max(r, std::abs(residual_[i]));
      xn = std::max(xn, std::abs(x[i]));
    }
    const double scale = norm_ * xn + b_norm;
    return scale > 0.0 ? r / scale : 0.0;
  };
  if (backward_error(rhs_solution) <= 1e-13) return true;
  work_ = residual_;
  solve_blocks(work_.data());
  for (int i = 0; i < n; ++i) rhs_solution[i] += work_[i];
  if (backward_error(rhs_solution) <= 1e-10) return true;
  if (!fallback_) {
    error_ = "block-tridiagonal: inaccurate solution and no fallback solver";
    return false;
  }
  ++fallbacks_;
  if (!fallback_analyzed_) {
    const int size = static_cast<int>(fallback_col_ptr_.size()) - 1;
    if (!fallback_->analyze(size, fallback_col_ptr_.data(), fallback_row_index_.data())) {
      error_ = "block-tridiagonal: fallback: " + fallback_->last_error();
      return false;
    }
    fallback_analyzed_ = true;
  }
  if (!fallback_factored_) {
    fallback_values_.resize(matrix_.nonzeros());
    matrix_.write_compressed_columns(fallback_values_.data());
    if (!fallback_->factor(fallback_values_.data())) {
      error_ = "block-tridiagonal: fallback: " + fallback_->last_error();
      return false;
    }
    fallback_factored_ = true;
  }
  std::copy(b.begin(), b.end(), rhs_solution);
  return fallback_->solve(rhs_solution);
}

}  // namespace tdsim::multibody
