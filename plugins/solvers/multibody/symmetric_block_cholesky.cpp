#include "symmetric_block_cholesky.h"

#include <cmath>

namespace tdsim::multibody {

SymmetricBlockCholesky::SymmetricBlockCholesky(const MultibodyModel& m)
    : n_(m.size()), nb_(m.beam_count()), offsets_(m.offsets) {
  sizes_.resize(nb_);
  for (int i = 0; i < nb_; ++i) sizes_[i] = m.beams[i].size();
  pivots_.resize(nb_);
  couplings_.resize(nb_);
  solved_.resize(nb_);
  work_.assign(n_, 0.0);
}

bool SymmetricBlockCholesky::factor(const SystemAssembly& sys, const std::vector<double>& scale, double held_diagonal,
                                    double sigma) {
  Eigen::Matrix<double, 6, 6> from_above = Eigen::Matrix<double, 6, 6>::Zero();
  for (int i = 0; i < nb_; ++i) {
    const int o = offsets_[i], ni = sizes_[i];
    const Eigen::MatrixXd& D = sys.diagonal_block(i);
    Block p(ni, ni);
    for (int c = 0; c < ni; ++c)
      for (int r = 0; r < ni; ++r) p(r, c) = 0.5 * (D(r, c) + D(c, r));
    for (int c = 0; c < ni; ++c)
      for (int r = 0; r < ni; ++r) p(r, c) /= scale[o + r] * scale[o + c];
    if (i == 0) {  // held frame: no couplings, held_diagonal on the diagonal
      p.topRows(6).setZero();
      p.leftCols(6).setZero();
      for (int k = 0; k < 6; ++k) p(k, k) = held_diagonal;
    }
    p.diagonal().array() -= sigma;
    p.topLeftCorner<6, 6>() -= from_above;
    if (!p.allFinite()) return false;
    pivots_[i].compute(p);
    if (pivots_[i].info() != Eigen::Success) return false;
    if (i + 1 == nb_) break;
    // B_i^T: column k = frame coordinate k of beam i + 1, rows = beam i.
    const Eigen::MatrixXd& U = sys.upper_block(i);  // rows beam i, cols beam i + 1
    const Eigen::MatrixXd& L = sys.lower_block(i);  // rows beam i + 1, cols beam i
    const int on = offsets_[i + 1];
    Coupling& bt = couplings_[i];
    bt.resize(ni, 6);
    for (int k = 0; k < 6; ++k)
      for (int r = 0; r < ni; ++r)
        bt(r, k) = i == 0 && r < 6 ? 0.0 : 0.5 * (L(k, r) + U(r, k)) / (scale[o + r] * scale[on + k]);
    solved_[i] = pivots_[i].solve(bt);
    from_above = bt.transpose() * solved_[i];
  }
  return true;
}

void SymmetricBlockCholesky::solve(const double* in, double* out) const {
  using Map = Eigen::Map<Eigen::VectorXd>;
  std::copy(in, in + n_, work_.begin());
  // Forward: h_i = P_i^-1 g_i, g_(i+1) = b_(i+1) - B_i h_i (the frame rows).
  for (int i = 0; i < nb_; ++i) {
    Map g(work_.data() + offsets_[i], sizes_[i]);
    const Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 24, 1> rhs = g;  // (no heap)
    g = pivots_[i].solve(rhs);
    if (i + 1 < nb_) Map(work_.data() + offsets_[i + 1], 6) -= couplings_[i].transpose() * g;
  }
  // Back: y_i = h_i - P_i^-1 B_i^T y_(i+1)[frame].
  for (int i = nb_ - 2; i >= 0; --i)
    Map(work_.data() + offsets_[i], sizes_[i]) -= solved_[i] * Map(work_.data() + offsets_[i + 1], 6);
  std::copy(work_.begin(), work_.end(), out);
}

}  // namespace tdsim::multibody
