#include "stability_analysis.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <Spectra/SymEigsShiftSolver.h>

#include "symmetric_block_cholesky.h"
#include "tangent_stiffness.h"

namespace tdsim::multibody {

namespace {

// Spectra's shift-invert operation on the factorisation of A - sigma I done beforehand.
class FactoredShiftInvert {
 public:
  using Scalar = double;
  explicit FactoredShiftInvert(const SymmetricBlockCholesky& factor) : factor_(factor) {}
  Eigen::Index rows() const { return factor_.size(); }
  Eigen::Index cols() const { return factor_.size(); }
  void set_shift(double) {}  // the factorisation already has it
  void perform_op(const double* x_in, double* y_out) const { factor_.solve(x_in, y_out); }

 private:
  const SymmetricBlockCholesky& factor_;
};

}  // namespace

StabilityAnalysis analyse_stability(SystemAssembly& sys, const AlignedVector& x, const StabilityOptions& opt) {
  StabilityAnalysis out;
  const int n = sys.size();
  const AlignedVector zero(n, 0.0);
  sys.set_friction_as_dead_load(true);
  sys.evaluate(x.data(), zero.data(), zero.data(), true, 0.0, 0.0, 1.0);
  sys.set_friction_as_dead_load(false);
  const std::vector<double> scale = coordinate_lengths(sys.model());
  const double big = largest_diagonal(sys, scale);
  if (!(big > 0.0) || !std::isfinite(big)) {
    out.message = "stability: the tangent stiffness is not finite";
    return out;
  }
  out.negative_threshold = opt.negative_tolerance * big;
  SymmetricBlockCholesky llt(sys.model());
  auto positive_definite_above = [&](double sigma) {
    ++out.factorizations;
    return llt.factor(sys, scale, big, sigma);
  };
  // sigma below the lowest eigenvalue: from just below zero down tenfold, then narrowed.
  double sigma = -opt.initial_shift * out.negative_threshold;
  if (!positive_definite_above(sigma)) {
    double above = sigma;  // an eigenvalue is below this
    bool found = false;
    for (int k = 0; k < 40 && !found; ++k) {
      above = sigma;
      sigma *= 10.0;
      found = positive_definite_above(sigma);
    }
    if (!found) {
      out.message = "stability: no shift below the spectrum found (tangent stiffness below -1e29 N/m?)";
      return out;
    }
    for (int k = 0; k < 3; ++k) {  // geometric bisection between sigma (fine) and above
      const double mid = -std::sqrt(sigma * above);
      if (positive_definite_above(mid))
        sigma = mid;
      else
        above = mid;
    }
    if (!positive_definite_above(sigma)) {  // (the last trial may have failed: refactor)
      out.message = "stability: the shifted factorisation failed";
      return out;
    }
  }
  const int nev = std::min(opt.eigenvalues, n - 1);
  const int ncv = std::min(n, std::max(opt.lanczos_vectors, 2 * nev + 1));
  FactoredShiftInvert op(llt);
  Spectra::SymEigsShiftSolver<FactoredShiftInvert> eigs(op, nev, ncv, sigma);
  eigs.init();
  eigs.compute(Spectra::SortRule::LargestMagn, 1000, opt.tolerance);
  if (eigs.info() != Spectra::CompInfo::Successful) {
    out.message = "stability: Lanczos did not converge";
    return out;
  }
  const Eigen::VectorXd values = eigs.eigenvalues();
  const Eigen::MatrixXd vectors = eigs.eigenvectors();
  std::vector<int> order(values.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int i, int j) { return values[i] < values[j]; });
  for (int i : order) out.eigenvalues.push_back(values[i]);
  out.mode.resize(n);
  for (int k = 0; k < n; ++k) out.mode[k] = vectors(k, order[0]) / scale[k];  // u = L theta back to theta
  out.computed = true;
  return out;
}

}  // namespace tdsim::multibody
