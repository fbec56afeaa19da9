#include "static_newton.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tdsim::multibody {

namespace {
double norm2(const std::vector<double>& r) {
  double s = 0.0;
  for (double v : r) s += v * v;
  return std::sqrt(s);
}
}  // namespace

StaticNewtonReport solve_static(SystemAssembly& sys, LinearSolver& solver, std::vector<double>& x,
                                const StaticNewtonOptions& opt) {
  StaticNewtonReport rep;
  const MultibodyModel& m = sys.model();
  const int n = sys.size();
  const std::vector<double> zero(n, 0.0);
  std::vector<double> dx(n), trial(n);
  if (!solver.analyze(n, sys.col_ptr().data(), sys.row_index().data())) {
    rep.message = "linear solver cannot analyse the pattern: " + solver.last_error();
    return rep;
  }
  // Pseudo-transient continuation (Kelley and Keyes): (K + lambda M) dx = -R, every step
  // taken (an implicit-Euler step of the overdamped motion M x' = Q with the pseudo time
  // step 1 / lambda), lambda following the residual (switched evolution relaxation:
  // lambda_{k+1} = lambda_k |R_k| / |R_{k-1}|), so that it vanishes as R does and the
  // last iterations are plain Newton. A step that would move a node more than
  // max_translation is refused and lambda raised.
  double lambda = opt.initial_lambda, previous_norm = 0.0;
  for (int it = 0; it < opt.max_iterations; ++it) {
    sys.evaluate(x.data(), zero.data(), zero.data(), true, lambda, 0.0, 1.0);
    rep.residual = sys.force_residual(zero.data());
    rep.iterations = it;
    rep.history.push_back({static_cast<double>(it), 0.0, rep.residual});
    if (!std::isfinite(rep.residual)) break;
    if (rep.residual < opt.residual_tolerance) {
      rep.converged = true;
      return rep;
    }
    const double r0 = norm2(sys.residual());
    if (previous_norm > 0.0 && r0 > opt.growth_limit * previous_norm) {
      // The last step made things much worse (a contact set changed, a soft mode ran
      // away): take it back and go on with a shorter pseudo time step.
      x.swap(trial);
      lambda = std::max(4.0 * lambda, opt.initial_lambda);
      previous_norm = 0.0;
      continue;
    }
    if (previous_norm > 0.0) lambda = std::max(lambda * opt.lambda_decrease * std::min(1.0, r0 / previous_norm), 0.0);
    if (lambda < opt.lambda_floor) lambda = 0.0;
    for (int i = 0; i < n; ++i) dx[i] = -sys.residual()[i];
    if (!solver.factor(sys.values().data()) || !solver.solve(dx.data())) {
      lambda = std::max(10.0 * lambda, opt.initial_lambda);
      continue;
    }
    double tmax = 0.0;
    for (int b = 0; b < m.beam_count(); ++b)
      for (int k : {0, 1, 2, 6, 7, 8}) tmax = std::max(tmax, std::abs(dx[m.offsets[b] + k]));
    if (tmax > opt.max_translation || !std::isfinite(tmax)) {
      lambda = std::max(4.0 * lambda, opt.initial_lambda);
      previous_norm = 0.0;
      continue;
    }
    trial = x;  // kept to take the step back
    for (int i = 0; i < n; ++i) x[i] += dx[i];
    previous_norm = r0;
  }
  char buf[160];
  std::snprintf(buf, sizeof buf, "static Newton did not converge in %d iterations (residual %.3g N)",
                opt.max_iterations, rep.residual);
  rep.message = buf;
  return rep;
}

}  // namespace tdsim::multibody
