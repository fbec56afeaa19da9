#include "static_newton.h"
#include "aligned_vector.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "consistent_update.h"

namespace tdsim::multibody {

namespace {
double norm2(const AlignedVector& r) {
  double s = 0.0;
  for (double v : r) s += v * v;
  return std::sqrt(s);
}

// The largest step of a frame origin in dx.
double max_translation_of(const MultibodyModel& m, const AlignedVector& dx) {
  double t = 0.0;
  for (int b = 0; b < m.beam_count(); ++b)
    for (int k = 0; k < 3; ++k) t = std::max(t, std::abs(dx[m.offsets[b] + k]));
  return t;
}

// A node on the wall in the last evaluation of sys that was not in `before`.
bool closed_a_contact(const SystemAssembly& sys, const std::vector<WallContact>& before) {
  const std::vector<WallContact> now = wall_contacts(sys);
  return std::any_of(now.begin(), now.end(), [&](const WallContact& c) {
    return std::none_of(before.begin(), before.end(), [&](const WallContact& b) { return b.node == c.node; });
  });
}
}  // namespace

StaticNewtonReport solve_static(SystemAssembly& sys, LinearSolver& solver, AlignedVector& x,
                                const StaticNewtonOptions& opt) {
  StaticNewtonReport rep;
  const MultibodyModel& m = sys.model();
  const int n = sys.size();
  const AlignedVector zero(n, 0.0);
  AlignedVector dx(n), trial(n);
  std::vector<WallContact> wall;
  if (!solver.analyze(n, sys.col_ptr().data(), sys.row_index().data())) {
    rep.message = "linear solver cannot analyse the pattern: " + solver.last_error();
    return rep;
  }
  // Pseudo-transient continuation (Kelley and Keyes) globalised by a line search:
  // (K + lambda M) dx = -R (an implicit-Euler step of the overdamped motion M x' = Q with
  // the pseudo time step 1 / lambda), then x + alpha dx with alpha halved until |R|
  // decreases (Armijo). lambda shrinks after every full step, doubles after a cut one and
  // grows tenfold when no cut decreases |R|, so far from equilibrium the steps follow the
  // overdamped motion and near it they are plain Newton (lambda below lambda_floor is 0).
  // lambda M damps a mode of stiffness omega^2 M by lambda / (lambda + omega^2) per step:
  // lambda_floor stays below the string's softest modes (axial, torsional; omega ~ c / L,
  // omega^2 ~ 0.1 s^-2 on a 20 km string) so that the last damped steps do not crawl
  // along them. A step that would move a frame origin more
  // than max_translation is shortened first: where contacts open and close a long step
  // throws nodes through the wall.
  double lambda = opt.initial_lambda;
  // The spins' pseudo-inertia (StaticNewtonOptions::spin_pseudo_inertia), per unit lambda.
  std::vector<double> spin_inertia(n, 0.0);
  if (opt.spin_pseudo_inertia)
    for (int b = 1; b < m.beam_count(); ++b) {
      const double L = m.beams[b].length();
      spin_inertia[m.offsets[b] + 5] = m.beams[b].mass() * L * L / 12.0;
    }
  std::vector<double> diagonal(n, 0.0);
  // R and the Newton matrix K + lambda M at `at`.
  auto evaluate_newton_matrix = [&](const AlignedVector& at) {
    sys.evaluate(at.data(), zero.data(), zero.data(), true, lambda, 0.0, 1.0);
    if (lambda > 0.0 && opt.spin_pseudo_inertia) {
      for (int i = 0; i < n; ++i) diagonal[i] = lambda * spin_inertia[i];
      sys.add_to_diagonal(diagonal);
    }
  };
  // The Newton direction d = -(K + lambda M)^-1 R from the last matrix evaluation.
  auto newton_direction = [&](AlignedVector& d) {
    for (int i = 0; i < n; ++i) d[i] = -sys.residual()[i];
    return solver.factor(sys.values().data()) && solver.solve(d.data());
  };
  // The fraction of a direction whose largest frame-origin step t is max_translation.
  auto step_limit = [&](double t) { return t > opt.max_translation ? opt.max_translation / t : 1.0; };
  AlignedVector watch_dx(n), watch_trial(n);
  // The held top's reaction at the last accepted point and its change over that step: the
  // residual's largest component does not see an error of the twist (or stretch) spread
  // over the whole string, which the top's reaction sums (StaticNewtonOptions::
  // reaction_tolerance).
  std::array<double, 6> top{};
  double top_change = HUGE_VAL;
  bool moved = true, refused_below_tolerance = false;
  double best = HUGE_VAL;
  int best_iteration = 0;
  ProgressThrottle progress(opt.progress, opt.progress_interval);
  for (int it = 0; it < opt.max_iterations; ++it) {
    if (lambda < opt.lambda_floor) lambda = 0.0;
    evaluate_newton_matrix(x);
    rep.residual = static_residual(sys);
    rep.iterations = it;
    rep.history.push_back({static_cast<double>(it), 0.0, rep.residual});
    if (progress.due()) {
      char line[120];
      std::snprintf(line, sizeof line, "static Newton: iteration %d, residual %.4g N", it, rep.residual);
      progress.send(line);
    }
    if (!std::isfinite(rep.residual)) break;
    if (moved) {
      top_change = 0.0;
      for (int k = 0; k < 6; ++k) top_change = std::max(top_change, std::abs(sys.top_reaction()[k] - top[k]));
      top = sys.top_reaction();
      moved = false;
    }
    if (rep.residual < opt.residual_tolerance && (top_change < opt.reaction_tolerance || refused_below_tolerance)) {
      rep.converged = true;
      return rep;
    }
    if (rep.residual < 0.99 * best) {
      best = rep.residual;
      best_iteration = it;
    } else if (it - best_iteration >= opt.stall_iterations) {
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    "static Newton stalled at a residual of %.3g N (no 1 %% decrease in %d iterations)", rep.residual,
                    opt.stall_iterations);
      rep.message = buf;
      return rep;
    }
    const double r0 = norm2(sys.residual());
    // The nodes on the wall at x (the line search's evaluations overwrite the contacts).
    wall = wall_contacts(sys);
    if (!newton_direction(dx)) {
      lambda = std::max(10.0 * lambda, opt.initial_lambda);
      continue;
    }
    const double tmax = max_translation_of(m, dx);
    if (!std::isfinite(tmax)) {
      lambda = std::max(10.0 * lambda, opt.initial_lambda);
      continue;
    }
    double alpha = step_limit(tmax);
    if (alpha < 1.0) lambda = std::max(2.0 * lambda, 1.0);
    const double alpha_full = alpha;
    bool decreased = false;
    const ConsistentStep step(m, wall, x, dx, sys.threads());
    for (int cut = 0; cut <= opt.max_step_cuts; ++cut) {
      step.apply(alpha, trial);
      sys.evaluate(trial.data(), zero.data(), zero.data(), false, 0.0, 0.0, 1.0);
      const double r1 = norm2(sys.residual());
      // Below the tolerance |R| is near its roundoff floor and blind to an error of the
      // twist or stretch spread over the string (reaction_tolerance): a step that keeps the
      // residual below the tolerance is taken.
      if (std::isfinite(r1) && (r1 <= (1.0 - 1e-4 * alpha) * r0 || (rep.residual < opt.residual_tolerance &&
                                                                    static_residual(sys) < opt.residual_tolerance))) {
        decreased = true;
        break;
      }
      if (cut == 0 && opt.watch_closing_contacts && std::isfinite(r1) && it + 1 < opt.max_iterations &&
          closed_a_contact(sys, wall)) {
        ++rep.watched_steps;
        ++it;  // the watched step's factorisation counts as an iteration
        evaluate_newton_matrix(trial);
        const std::vector<WallContact> trial_wall = wall_contacts(sys);
        if (newton_direction(watch_dx)) {
          ConsistentStep(m, trial_wall, trial, watch_dx, sys.threads())
              .apply(step_limit(max_translation_of(m, watch_dx)), watch_trial);
          sys.evaluate(watch_trial.data(), zero.data(), zero.data(), false, 0.0, 0.0, 1.0);
          const double r2 = norm2(sys.residual());
          if (std::isfinite(r2) && r2 <= (1.0 - 1e-4) * r0) {
            ++rep.watched_kept;
            trial.swap(watch_trial);
            decreased = true;
            break;
          }
        }
      }
      alpha *= 0.5;
    }
    if (!decreased) {  // no decrease along this direction: a shorter pseudo time step
      // (below the tolerance: |R| is at its roundoff floor and no step can tell better)
      refused_below_tolerance = rep.residual < opt.residual_tolerance;
      lambda = std::max(10.0 * lambda, 1.0);
      continue;
    }
    x.swap(trial);
    moved = true;
    refused_below_tolerance = false;
    // A full step: towards plain Newton. A cut one: the linear model was poor over that
    // step, so the pseudo time step shrinks (lambda doubled, at least lambda_floor), as a
    // trust region would. Kept there, lambda 0 lets plain Newton retry directions the
    // line search cuts a thousandfold, for tens of iterations (a 15 km variant of erd-10km:
    // docs/performance.md, "Static Newton on longer strings").
    if (!(alpha < alpha_full))
      lambda *= opt.lambda_decrease;
    else
      lambda = std::max(2.0 * lambda, opt.lambda_floor);
  }
  char buf[300];
  std::snprintf(buf, sizeof buf,
                "static Newton did not converge in %d iterations (residual %.3g N; where the string buckles "
                "there is no unique static path from the start: algorithm three-step integrates through it)",
                opt.max_iterations, rep.residual);
  rep.message = buf;
  return rep;
}

double static_residual(const SystemAssembly& sys) {
  const MultibodyModel& m = sys.model();
  const AlignedVector& q = sys.forces();
  double r = sys.force_residual(AlignedVector(sys.size(), 0.0).data());
  for (int b = 0; b < m.beam_count(); ++b) {
    const int o = m.offsets[b] + 6;  // node 2: force, then moment
    const double L = m.beams[b].length();
    r = std::max({r, std::sqrt(q[o] * q[o] + q[o + 1] * q[o + 1] + q[o + 2] * q[o + 2]),
                  std::sqrt(q[o + 3] * q[o + 3] + q[o + 4] * q[o + 4] + q[o + 5] * q[o + 5]) / L});
  }
  return r;
}

}  // namespace tdsim::multibody
