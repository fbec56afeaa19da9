#include "block_elimination.h"

#include <algorithm>
#include <vector>

#include <Eigen/Dense>

namespace tdsim::multibody {

namespace {

constexpr int kMaxBlock = 24;  // 12 coordinates of node 2 and the frame, 12 normal modes

// N: every block's size, or Eigen::Dynamic (each block's own, at most kMaxBlock). The
// blocks live on the stack or in the vectors below: no allocation per factorisation.
template <int N> class TwistedBlockElimination final : public BlockElimination {
  static constexpr int kMax = N == Eigen::Dynamic ? kMaxBlock : N;
  using Block = Eigen::Matrix<double, N, N, Eigen::ColMajor, kMax, kMax>;
  using Coupling = Eigen::Matrix<double, N, 6, Eigen::ColMajor, kMax, 6>;
  using Vec = Eigen::Matrix<double, N, 1, Eigen::ColMajor, kMax, 1>;
  using Segment = Eigen::Map<Eigen::Matrix<double, N, 1>>;
  using Segment6 = Eigen::Map<Eigen::Matrix<double, 6, 1>>;
  using Matrix6 = Eigen::Matrix<double, 6, 6>;

 public:
  TwistedBlockElimination(const BlockTridiagonalMatrix& matrix, int threads)
      : matrix_(matrix), threads_(std::max(1, threads)), nb_(matrix.block_count()), middle_(nb_ / 2) {
    sizes_.resize(nb_);
    for (int i = 0; i < nb_; ++i) sizes_[i] = matrix_.block_size(i);
    lu_.resize(nb_);
    coupling_.resize(nb_);
    pivot_.resize(nb_);
    partial_.resize(nb_);
  }

  void factor() override {
    into_middle_from_above_.setZero();
    const int m = middle_;
    double norm_upper = 0.0, norm_lower = 0.0;
#pragma omp parallel sections num_threads(2) if (threads_ > 1)
    {
#pragma omp section
      {
        for (int i = 0; i < m; ++i) pivot_[i] = diagonal(i);
        eliminate_down(0, m);
        norm_upper = row_sum_norm(0, m + 1);
      }
#pragma omp section
      {
        for (int i = m + 1; i < nb_; ++i) pivot_[i] = diagonal(i);
        eliminate_up(m, nb_ - 1);
        norm_lower = row_sum_norm(m + 1, nb_);
      }
    }
    pivot_[m] = diagonal(m);
    if (m < nb_ - 1) pivot_[m] -= into_middle_from_below_;
    pivot_[m].template topLeftCorner<6, 6>() -= into_middle_from_above_;
    lu_[m].compute(pivot_[m]);
    norm_ = std::max(norm_upper, norm_lower);
  }

  void substitute(double* x) override {
    const int m = middle_;
    Eigen::Matrix<double, 6, 1> from_above = Eigen::Matrix<double, 6, 1>::Zero();
    // Forward passes: the upper half downwards (partial_ = S_i^-1 g_i), the lower half
    // upwards (partial_ = T_i^-1 h_i); g and h overwrite b in place.
#pragma omp parallel sections num_threads(2) if (threads_ > 1)
    {
#pragma omp section
      for (int i = 0; i < m; ++i) {
        partial_[i] = lu_[i].solve(segment(x, i));
        const Eigen::Matrix<double, 6, 1> c = lower6(i) * partial_[i];
        if (i + 1 < m)
          Segment6(x + matrix_.offset(i + 1)) -= c;
        else
          from_above = c;
      }
#pragma omp section
      for (int i = nb_ - 1; i > m; --i) {
        partial_[i] = lu_[i].solve(segment(x, i));
        segment(x, i - 1) -= upper6(i - 1) * partial_[i].template head<6>();
      }
    }
    {
      Segment xm = segment(x, m);
      xm.template head<6>() -= from_above;
      xm = lu_[m].solve(Vec(xm));
    }
    // Back substitution, from the middle outwards.
#pragma omp parallel sections num_threads(2) if (threads_ > 1)
    {
#pragma omp section
      for (int i = m - 1; i >= 0; --i) segment(x, i) = partial_[i] - coupling_[i] * Segment6(x + matrix_.offset(i + 1));
#pragma omp section
      for (int i = m + 1; i < nb_; ++i)
        segment(x, i) = partial_[i] - coupling_[i] * (lower6(i - 1) * segment(x, i - 1));
    }
  }

  double norm() const override { return norm_; }

 private:
  // The matrix's blocks with their sizes known at compile time where N is.
  auto diagonal(int i) const {
    if constexpr (N == Eigen::Dynamic)
      return matrix_.diagonal(i).block(0, 0, sizes_[i], sizes_[i]);
    else
      return matrix_.diagonal(i).template topLeftCorner<N, N>();
  }
  auto upper6(int i) const {  // the 6 nonzero columns of (i, i+1)
    if constexpr (N == Eigen::Dynamic)
      return matrix_.upper(i).template leftCols<6>();
    else
      return matrix_.upper(i).template topLeftCorner<N, 6>();
  }
  auto lower6(int i) const {  // the 6 nonzero rows of (i+1, i)
    if constexpr (N == Eigen::Dynamic)
      return matrix_.lower(i).template topRows<6>();
    else
      return matrix_.lower(i).template topLeftCorner<6, N>();
  }
  Segment segment(double* x, int i) const { return Segment(x + matrix_.offset(i), sizes_[i]); }

  void eliminate_down(int first, int last) {  // blocks first..last-1 into last
    for (int i = first; i < last; ++i) {
      lu_[i].compute(pivot_[i]);
      coupling_[i] = lu_[i].solve(Coupling(upper6(i)));
      const Matrix6 update = lower6(i) * coupling_[i];
      if (i + 1 < last)
        pivot_[i + 1].template topLeftCorner<6, 6>() -= update;
      else
        into_middle_from_above_ = update;
    }
  }

  void eliminate_up(int first, int last) {  // blocks last..first+1 into first
    for (int i = last; i > first; --i) {
      lu_[i].compute(pivot_[i]);
      coupling_[i] = lu_[i].solve(Coupling::Identity(sizes_[i], 6));
      const Matrix6 w = coupling_[i].template topRows<6>();
      const Block update = upper6(i - 1) * (w * lower6(i - 1));
      // The middle block is the upper half's too: its part from below waits for the join.
      if (i - 1 > first)
        pivot_[i - 1] -= update;
      else
        into_middle_from_below_ = update;
    }
  }

  double row_sum_norm(int first, int last) const {  // of the block rows first..last-1
    double norm = 0.0;
    for (int i = first; i < last; ++i) {
      Vec rows = diagonal(i).cwiseAbs().rowwise().sum();
      if (i + 1 < nb_) rows += matrix_.upper(i).cwiseAbs().rowwise().sum();
      if (i > 0) rows += matrix_.lower(i - 1).cwiseAbs().rowwise().sum();
      norm = std::max(norm, rows.maxCoeff());
    }
    return norm;
  }

  const BlockTridiagonalMatrix& matrix_;
  int threads_, nb_, middle_;
  std::vector<int> sizes_;
  // Factored pivot blocks: S_i (upper half and the middle), T_i (lower half).
  std::vector<Eigen::PartialPivLU<Block>> lu_;
  // Upper half: X_i = S_i^-1 U_i. Lower half: W_i = T_i^-1 E_6.
  std::vector<Coupling> coupling_;
  std::vector<Block> pivot_;  // the Schur-complemented diagonal blocks
  Matrix6 into_middle_from_above_ = Matrix6::Zero();
  Block into_middle_from_below_;  // U_m W_(m+1)[0:6] Lr_m
  double norm_ = 0.0;
  std::vector<Vec> partial_;  // S_i^-1 g_i, T_i^-1 h_i of the substitution
};

}  // namespace

std::unique_ptr<BlockElimination> make_block_elimination(const BlockTridiagonalMatrix& matrix, int threads) {
  bool all_12 = true;
  for (int i = 0; i < matrix.block_count(); ++i) all_12 = all_12 && matrix.block_size(i) == 12;
  if (all_12) return std::make_unique<TwistedBlockElimination<12>>(matrix, threads);
  return std::make_unique<TwistedBlockElimination<Eigen::Dynamic>>(matrix, threads);
}

}  // namespace tdsim::multibody
