#include "static_descent.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "consistent_update.h"
#include "symmetric_block_cholesky.h"
#include "tangent_stiffness.h"

namespace tdsim::multibody {

namespace {

// The energy of the string with the friction taken as the dead load it is at x (r0 the
// residual and f0 the friction's generalised forces there): its change from x to trial
// by the trapezoid rule, (R0 + R1 + F1 - F0) . step / 2 (R = -Q; sys evaluated at trial),
// and its first-order prediction R0 . step.
void energy_change(const SystemAssembly& sys, const AlignedVector& x, const AlignedVector& trial,
                   const AlignedVector& r0, const std::vector<std::vector<double>>& f0, AlignedVector& step,
                   double& change, double& predicted) {
  const AlignedVector& r1 = sys.residual();
  change = predicted = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    step[i] = trial[i] - x[i];
    change += 0.5 * (r0[i] + r1[i]) * step[i];
    predicted += r0[i] * step[i];
  }
  change += 0.5 * (sys.friction_work(sys.friction_forces(), step) - sys.friction_work(f0, step));
}

// Raises mu (fourfold, from at least mu_floor) until S K_sym S + mu I is positive definite
// (S = 1 / scale; the friction a dead load in sys's last matrix), then adds mu C^2 to the
// matrix for the step. False if no mu up to 4^40 times does.
bool shift_to_positive_definite(SystemAssembly& sys, SymmetricBlockCholesky& cholesky, const std::vector<double>& scale,
                                double mu_floor, double& mu) {
  const double held = largest_diagonal(sys, scale);
  int raised = 0;
  while (!cholesky.factor(sys, scale, held, -mu)) {
    if (++raised > 40) return false;
    mu = std::max(4.0 * mu, mu_floor);
  }
  std::vector<double> shift(scale.size());
  for (std::size_t i = 0; i < scale.size(); ++i) shift[i] = mu * scale[i] * scale[i];
  sys.add_to_diagonal(shift);
  return true;
}

// The descent phase from x with mu starting at mu_start, for at most budget iterations
// (rep: its iterations appended to the history). Returns true where it reached the
// positive definite region (a full step with mu = 0): the plain solve takes over there.
bool descend(SystemAssembly& sys, LinearSolver& solver, AlignedVector& x, const StaticDescentOptions& opt,
             double mu_start, int budget, StaticNewtonReport& rep, ProgressThrottle& progress) {
  const MultibodyModel& m = sys.model();
  const int n = sys.size();
  const AlignedVector zero(n, 0.0);
  const std::vector<double> scale = coordinate_lengths(m);
  AlignedVector dx(n), trial(n), step(n), residual0(n);
  SymmetricBlockCholesky cholesky(m);
  const double mu_floor = 1e-3 * std::max(opt.initial_shift, 1e-9);
  double mu = mu_start;
  const int first = rep.history.empty() ? 0 : rep.iterations + 1;
  bool handed_over = false;
  sys.set_friction_output(true);
  for (int it = first; it < first + budget; ++it) {
    sys.set_friction_as_dead_load(true);
    sys.evaluate(x.data(), zero.data(), zero.data(), true, 0.0, 0.0, 1.0);
    sys.set_friction_as_dead_load(false);
    rep.residual = static_residual(sys);
    rep.iterations = it;
    rep.history.push_back({static_cast<double>(it), 0.0, rep.residual});
    if (progress.due()) {
      char line[140];
      std::snprintf(line, sizeof line, "static descent off an unstable equilibrium: iteration %d, residual %.4g N", it,
                    rep.residual);
      progress.send(line);
    }
    if (!std::isfinite(rep.residual)) break;
    if (rep.residual < opt.residual_tolerance) {
      rep.converged = true;
      break;
    }
    if (!shift_to_positive_definite(sys, cholesky, scale, mu_floor, mu)) break;
    residual0 = sys.residual();
    const std::vector<std::vector<double>> friction0 = sys.friction_forces();
    // The nodes on the wall at x (the line search's evaluations overwrite the contacts).
    const std::vector<WallContact> wall = wall_contacts(sys);
    for (int i = 0; i < n; ++i) dx[i] = -residual0[i];
    const bool solved = solver.factor(sys.values().data()) && solver.solve(dx.data());
    double tmax = 0.0;
    for (int b = 0; b < m.beam_count() && solved; ++b)
      for (int k = 0; k < 3; ++k) tmax = std::max(tmax, std::abs(dx[m.offsets[b] + k]));
    if (!solved || !std::isfinite(tmax)) {
      mu = std::max(4.0 * mu, mu_floor);
      continue;
    }
    // The way off an unstable equilibrium is long and every step of it limited: the
    // limit shortens the step, it does not raise mu.
    double alpha = tmax > opt.max_translation ? opt.max_translation / tmax : 1.0;
    const double alpha_full = alpha;
    bool accepted = false;
    const ConsistentStep update(m, wall, x, dx, sys.threads());
    for (int cut = 0; cut <= opt.max_step_cuts && !accepted; ++cut) {
      if (cut > 0) alpha *= 0.5;
      update.apply(alpha, trial);
      sys.evaluate(trial.data(), zero.data(), zero.data(), false, 0.0, 0.0, 1.0);
      double change, predicted;
      energy_change(sys, x, trial, residual0, friction0, step, change, predicted);
      accepted = std::isfinite(change) && predicted < 0.0 && change <= 1e-4 * predicted;  // Armijo
    }
    if (!accepted) {
      mu = std::max(4.0 * mu, mu_floor);
      continue;
    }
    x.swap(trial);
    if (alpha < alpha_full) continue;
    // A full step with mu = 0: the string is where the stiffness is positive definite, off
    // the unstable equilibrium. With friction there is no energy to descend (the friction
    // frozen at each iterate let the iterates go round in circles: measured on a
    // horizontal string at friction 0.5), so the plain static solve takes it from here.
    if (mu == 0.0) {
      handed_over = true;
      break;
    }
    mu *= 0.25;
    if (mu < mu_floor) mu = 0.0;
  }
  sys.set_friction_output(false);
  return handed_over;
}

}  // namespace

StaticNewtonReport solve_static_descent(SystemAssembly& sys, LinearSolver& solver, AlignedVector& x,
                                        const StaticDescentOptions& opt) {
  StaticNewtonReport rep;
  if (!solver.analyze(sys.size(), sys.col_ptr().data(), sys.row_index().data())) {
    rep.message = "linear solver cannot analyse the pattern: " + solver.last_error();
    return rep;
  }
  // Descent, then the plain solve; where that stalls short of the tolerance (a kink of
  // |R| where a contact opens), the descent again from there with a small mu, and so on
  // within the iteration budget.
  double mu = std::max(opt.initial_shift, 1e-9);
  ProgressThrottle progress(opt.progress, opt.progress_interval);
  while (rep.iterations < opt.max_iterations) {
    const bool handed_over = descend(sys, solver, x, opt, mu, opt.max_iterations - rep.iterations, rep, progress);
    if (rep.converged || !handed_over || !std::isfinite(rep.residual)) break;
    StaticNewtonOptions plain;
    plain.residual_tolerance = opt.residual_tolerance;
    plain.progress = opt.progress;
    plain.progress_interval = opt.progress_interval;
    plain.max_iterations = std::max(1, opt.max_iterations - rep.iterations);
    const StaticNewtonReport last = solve_static(sys, solver, x, plain);
    for (auto row : last.history) {
      row[0] += rep.iterations + 1;
      rep.history.push_back(row);
    }
    rep.iterations += 1 + last.iterations;
    rep.residual = last.residual;
    if (last.converged) {
      rep.converged = true;
      break;
    }
    mu = 1e-3 * std::max(opt.initial_shift, 1e-9);
  }
  if (rep.converged) return rep;
  char buf[300];
  std::snprintf(buf, sizeof buf,
                "static solve off an unstable equilibrium did not converge in %d iterations (residual %.3g N)",
                rep.iterations, rep.residual);
  rep.message = buf;
  return rep;
}

}  // namespace tdsim::multibody
