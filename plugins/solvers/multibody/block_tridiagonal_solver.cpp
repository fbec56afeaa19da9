#include "block_tridiagonal_solver.h"
#include "aligned_vector.h"

#include <algorithm>
#include <cmath>

namespace tdsim::multibody {

BlockTridiagonalSolver::BlockTridiagonalSolver(const BlockTridiagonalMatrix& matrix, int threads,
                                               std::unique_ptr<LinearSolver> fallback)
    : matrix_(matrix),
      threads_(std::max(1, threads)),
      fallback_(std::move(fallback)),
      elimination_(make_block_elimination(matrix, threads)) {
  work_.assign(matrix_.size(), 0.0);
  residual_.assign(matrix_.size(), 0.0);
}

bool BlockTridiagonalSolver::analyze(int n, const int* col_ptr, const int* row_index) {
  if (n != matrix_.size()) {
    error_ = "block-tridiagonal: the pattern is not the block matrix's";
    return false;
  }
  for (int i = 0; i < matrix_.block_count(); ++i)
    if (const int s = matrix_.block_size(i); s > 24 || s < 6) {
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

bool BlockTridiagonalSolver::factor(const double*) {
  fallback_factored_ = false;
  elimination_->factor();
  return true;
}

void BlockTridiagonalSolver::multiply(const double* x, double* y) const {
  using CMap = Eigen::Map<const Eigen::VectorXd>;
  const int nb = matrix_.block_count();
#pragma omp parallel for schedule(static) num_threads(threads_) if (threads_ > 1)
  for (int i = 0; i < nb; ++i) {
    const int o = matrix_.offset(i), n = matrix_.block_size(i);
    Eigen::Map<Eigen::VectorXd> yi(y + o, n);
    yi.noalias() = matrix_.diagonal(i) * CMap(x + o, n);
    if (i + 1 < nb) yi.noalias() += matrix_.upper(i).leftCols(6) * CMap(x + matrix_.offset(i + 1), 6);
    if (i > 0)
      yi.head(6).noalias() +=
          matrix_.lower(i - 1).topRows(6) * CMap(x + matrix_.offset(i - 1), matrix_.block_size(i - 1));
  }
}

bool BlockTridiagonalSolver::solve(double* rhs_solution) {
  const int n = matrix_.size();
  AlignedVector& b = rhs_;
  b.assign(rhs_solution, rhs_solution + n);
  double b_norm = 0.0;
  for (double v : b) b_norm = std::max(b_norm, std::abs(v));
  elimination_->substitute(rhs_solution);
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
    const double scale = elimination_->norm() * xn + b_norm;
    return scale > 0.0 ? r / scale : 0.0;
  };
  if (backward_error(rhs_solution) <= 1e-13) return true;
  work_ = residual_;
  elimination_->substitute(work_.data());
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
