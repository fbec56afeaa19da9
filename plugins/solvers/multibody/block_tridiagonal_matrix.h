// The Newton matrix of a chain of beams: block tridiagonal, one block row per beam.
//
// This is the seam between the assembly and the solver that factors the matrix. The
// assembly (system_assembly.h) fills the blocks (i, i), (i, i+1) and (i+1, i) of each
// matrix evaluation; the block-tridiagonal solver factors them as they are, through
// diagonal() / upper() / lower(). A solver that takes compressed columns (a LinearSolver
// plugin: klu, umfpack, eigen-lu, banded) gets the values in the fixed pattern
// col_ptr() / row_index() from write_compressed_columns(), an explicit copy into a buffer
// of the caller's that runs only when such a solver needs it: nothing here caches them.
//
// Block row i holds the coordinates offset(i) .. offset(i) + block_size(i) of beam i.
// A beam couples to its neighbours only through the 6 frame coordinates of the lower one,
// so only the first 6 columns of upper(i) and the first 6 rows of lower(i) can be
// nonzero; the blocks and the pattern are nevertheless whole (n_i x n_(i+1)), so the
// compressed pattern is the one every compressed-column solver has always been given.
#pragma once

#include <vector>

#include <Eigen/Dense>

namespace tdsim::multibody {

class BlockTridiagonalMatrix {
 public:
  // sizes: the number of coordinates of each block row (beam).
  explicit BlockTridiagonalMatrix(const std::vector<int>& sizes);

  int size() const { return offsets_.back(); }
  int block_count() const { return static_cast<int>(sizes_.size()); }
  int block_size(int i) const { return sizes_[i]; }
  int offset(int i) const { return offsets_[i]; }
  const std::vector<int>& offsets() const { return offsets_; }

  // (i, i): block_size(i) square. (i, i+1): block_size(i) x block_size(i+1), nonzero in
  // its first 6 columns. (i+1, i): block_size(i+1) x block_size(i), nonzero in its first
  // 6 rows. upper / lower exist for i < block_count() - 1.
  Eigen::MatrixXd& diagonal(int i) { return diag_[i]; }
  Eigen::MatrixXd& upper(int i) { return upper_[i]; }
  Eigen::MatrixXd& lower(int i) { return lower_[i]; }
  const Eigen::MatrixXd& diagonal(int i) const { return diag_[i]; }
  const Eigen::MatrixXd& upper(int i) const { return upper_[i]; }
  const Eigen::MatrixXd& lower(int i) const { return lower_[i]; }

  // Compressed-column pattern (rows sorted within each column): the columns of block j
  // hold the rows of blocks j - 1, j and j + 1, contiguous.
  const std::vector<int>& col_ptr() const { return col_ptr_; }
  const std::vector<int>& row_index() const { return row_index_; }
  int nonzeros() const { return col_ptr_.back(); }
  // Position in the compressed values of the diagonal entry of coordinate k.
  int diagonal_position(int k) const { return diagonal_position_[k]; }

  // Writes the values of block column j (the columns of beam j) into values, which holds
  // nonzeros() entries in the pattern above. Block columns are disjoint, so threads may
  // write different ones at once.
  void write_compressed_columns(int j, double* values) const;
  // All block columns.
  void write_compressed_columns(double* values) const;

 private:
  std::vector<int> sizes_, offsets_;
  std::vector<Eigen::MatrixXd> diag_, upper_, lower_;
  std::vector<int> col_ptr_, row_index_, diagonal_position_;
};

}  // namespace tdsim::multibody
