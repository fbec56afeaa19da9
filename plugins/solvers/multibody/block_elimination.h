// Twisted block elimination of a BlockTridiagonalMatrix: dense LU with partial pivoting of
// each Schur-complemented diagonal block, no fill outside the blocks, from both ends at
// once (the upper half downwards, the lower half upwards, meeting at the middle beam).
// The two halves are independent, so two threads factor and substitute them side by
// side; the split is the same whatever the number of threads, so the results are too.
//
// Notation: D_i = A(i, i); U_i = the 6 nonzero columns of A(i, i+1) (the frame of beam
// i + 1); Lr_i = the 6 nonzero rows of A(i+1, i). Upper half (i < m), downwards:
//   S_0 = D_0, X_i = S_i^-1 U_i, S_(i+1) = D_(i+1) - [Lr_i X_i in its top-left 6 x 6].
// Lower half (i > m), upwards:
//   T_(nb-1) = D_(nb-1), W_i = T_i^-1 E_6 (its first 6 columns), T_(i-1) = D_(i-1) - U_(i-1) W_i[0:6] Lr_(i-1).
// Middle: Z = D_m - [Lr_(m-1) X_(m-1)] - U_m W_(m+1)[0:6] Lr_m.
//
// Where every block has 12 coordinates (beams without normal modes, the default) the
// blocks are fixed-size Eigen matrices, whose LU and products Eigen unrolls (the
// factorisation and the substitution of erd-10km's blocks: docs/performance.md); with
// normal modes, blocks of any size up to 24. Both are exact LU of the same matrix: they
// differ in rounding only.
#pragma once
#include <memory>

#include "block_tridiagonal_matrix.h"

namespace tdsim::multibody {

class BlockElimination {
 public:
  virtual ~BlockElimination() = default;
  // Factors the matrix's blocks as they are now, and takes its infinity norm.
  virtual void factor() = 0;
  // x = A^-1 x with the last factors.
  virtual void substitute(double* x) = 0;
  // The infinity norm of the matrix at the last factor().
  virtual double norm() const = 0;
};

// matrix: read at each factor(); it must outlive the elimination. threads > 1: the two
// halves on two threads.
std::unique_ptr<BlockElimination> make_block_elimination(const BlockTridiagonalMatrix& matrix, int threads);

}  // namespace tdsim::multibody
