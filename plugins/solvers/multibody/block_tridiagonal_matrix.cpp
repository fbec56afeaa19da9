#include "block_tridiagonal_matrix.h"

#include <algorithm>

namespace tdsim::multibody {

BlockTridiagonalMatrix::BlockTridiagonalMatrix(const std::vector<int>& sizes) : sizes_(sizes) {
  const int nb = block_count();
  offsets_.assign(nb + 1, 0);
  for (int i = 0; i < nb; ++i) offsets_[i + 1] = offsets_[i] + sizes_[i];
  diag_.resize(nb);
  upper_.resize(nb);
  lower_.resize(nb);
  for (int i = 0; i < nb; ++i) {
    diag_[i] = Eigen::MatrixXd::Zero(sizes_[i], sizes_[i]);
    if (i + 1 < nb) {
      upper_[i] = Eigen::MatrixXd::Zero(sizes_[i], sizes_[i + 1]);
      lower_[i] = Eigen::MatrixXd::Zero(sizes_[i + 1], sizes_[i]);
    }
  }
  const int n = size();
  col_ptr_.assign(n + 1, 0);
  diagonal_position_.assign(n, 0);
  for (int j = 0; j < nb; ++j) {
    const int r0 = offsets_[std::max(j - 1, 0)], r1 = offsets_[std::min(j + 2, nb)];
    for (int c = offsets_[j]; c < offsets_[j + 1]; ++c) {
      col_ptr_[c + 1] = col_ptr_[c] + (r1 - r0);
      diagonal_position_[c] = col_ptr_[c] + (c - r0);
      for (int r = r0; r < r1; ++r) row_index_.push_back(r);
    }
  }
}

void BlockTridiagonalMatrix::write_compressed_columns(int j, double* values) const {
  const int nb = block_count(), nj = sizes_[j];
  for (int c = 0; c < nj; ++c) {
    int pos = col_ptr_[offsets_[j] + c];
    if (j > 0) {
      const Eigen::MatrixXd& U = upper_[j - 1];  // rows of block j - 1, columns of block j
      for (int r = 0; r < U.rows(); ++r) values[pos++] = U(r, c);
    }
    for (int r = 0; r < nj; ++r) values[pos++] = diag_[j](r, c);
    if (j + 1 < nb) {
      const Eigen::MatrixXd& L = lower_[j];  // rows of block j + 1, columns of block j
      for (int r = 0; r < L.rows(); ++r) values[pos++] = L(r, c);
    }
  }
}

void BlockTridiagonalMatrix::write_compressed_columns(double* values) const {
  for (int j = 0; j < block_count(); ++j) write_compressed_columns(j, values);
}

}  // namespace tdsim::multibody
