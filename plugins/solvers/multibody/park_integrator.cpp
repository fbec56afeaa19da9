#include "park_integrator.h"
#include "aligned_vector.h"

#include "consistent_update.h"
#include "friction_state_update.h"
#include "step_size_control.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace tdsim::multibody {

ParkIntegrator::ParkIntegrator(SystemAssembly& system, LinearSolver& solver, const IntegratorOptions& options)
    : sys_(system), solver_(solver), opt_(options) {
  const int n = sys_.size();
  if (!solver_.analyze(n, sys_.col_ptr().data(), sys_.row_index().data()))
    throw std::runtime_error("multibody: linear solver cannot analyse the pattern: " + solver_.last_error());
  a_.assign(n, 0.0);
  xhat_ = vhat_ = x_ = v_ = rhs_ = step_ = cu_dx_ = cu_x_ = a_;
  zs_[0] = sys_.initial_friction_states();
  zhat_ = zs_[0];
}

void ParkIntegrator::reset(const AlignedVector& x, const AlignedVector& v) {
  xs_[0] = x;
  vs_[0] = v;
  order_ = 1;
  std::fill(a_.begin(), a_.end(), 0.0);
}

struct ParkIntegrator::Newton {
  double beta = 0.0;
  AlignedVector a;  // the iterate a_{n+1}
  int it = 0, jacobians = 0;
  // Modified Newton: the forces are evaluated every iteration, the element Jacobians and
  // the factorisation only when the corrections stop shrinking fast (refresh).
  bool refresh = true;
  double previous = 0.0;  // the last correction's largest coordinate
  // Globalisation (keep_trial_point): the residual norm of the last point kept, the last
  // iteration's, the halvings and watched steps so far, and the point to go back to when
  // a watched step does not pay off.
  double accepted_norm = 0.0, previous_norm = 0.0;
  int backtracks = 0, watchdogs = 0;
  bool watching = false;
  AlignedVector a_best, step_best;
};

bool ParkIntegrator::step(double h) {
  Newton nw;
  nw.beta = predict(h);
  nw.a = a_;
  const bool converged = solve_accelerations(nw);
  last_iterations_ = nw.it;
  last_jacobians_ = nw.jacobians;
  settle_friction_states(converged);
  if (!converged) return false;
  commit(nw);
  return true;
}

// Implicit Euler, BDF2 and Park by the number of past states (the start-up: park_integrator.h).
double ParkIntegrator::predict(double h) {
  const int n = sys_.size();
  const int k = std::min(order_, 3);
  double beta;
  if (k == 1) {
    beta = h;
    xhat_ = xs_[0];
    vhat_ = vs_[0];
  } else if (k == 2) {
    beta = 2.0 * h / 3.0;
    for (int i = 0; i < n; ++i) {
      xhat_[i] = (4.0 * xs_[0][i] - xs_[1][i]) / 3.0;
      vhat_[i] = (4.0 * vs_[0][i] - vs_[1][i]) / 3.0;
    }
  } else {
    beta = 0.6 * h;
    for (int i = 0; i < n; ++i) {
      xhat_[i] = (15.0 * xs_[0][i] - 6.0 * xs_[1][i] + xs_[2][i]) / 10.0;
      vhat_[i] = (15.0 * vs_[0][i] - 6.0 * vs_[1][i] + vs_[2][i]) / 10.0;
    }
  }
  if (sys_.friction_state_size() > 0) {
    park_predictor(k, h, zs_[0].data(), zs_[1].data(), zs_[2].data(), static_cast<int>(zs_[0].size()), zhat_.data());
    sys_.set_friction_states(zhat_.data(), beta);
  }
  return beta;
}

bool ParkIntegrator::solve_accelerations(Newton& nw) {
  for (; nw.it < opt_.max_newton_iterations; ++nw.it) {
    set_trial_state(nw.beta, nw.a);
    evaluate(nw);
    double norm = 0.0;
    if (!residual_norm(norm)) return false;
    if (!keep_trial_point(nw, norm)) continue;
    if (!solve_correction(nw)) return false;
    double dmax = 0.0;
    if (!take_correction(nw, dmax)) return false;
    if (newton_converged(nw, norm, dmax)) {
      ++nw.it;
      return true;
    }
    // Modified Newton: the old matrix is kept while the corrections at least halve (with
    // 0.2, five times smaller, erd-10km's three operations took 1607 matrices against 1348,
    // its first 3000 m, 6000 m and 8000 m 1142 against 1029, for about the same iterations).
    nw.refresh = nw.it > 0 && dmax > 0.5 * nw.previous;
    nw.previous = dmax;
  }
  return false;
}

void ParkIntegrator::set_trial_state(double beta, const AlignedVector& a) {
  const int n = sys_.size();
  for (int i = 0; i < n; ++i) {
    v_[i] = vhat_[i] + beta * a[i];
    x_[i] = xhat_[i] + beta * v_[i];
  }
}

void ParkIntegrator::evaluate(Newton& nw) {
  sys_.evaluate(x_.data(), v_.data(), nw.a.data(), nw.refresh, 1.0, nw.beta, nw.beta * nw.beta);
  if (nw.refresh) ++nw.jacobians;
}

void ParkIntegrator::refresh_matrix(Newton& nw) {
  nw.refresh = true;
  evaluate(nw);
}

bool ParkIntegrator::residual_norm(double& norm) const {
  const int n = sys_.size();
  const auto& R = sys_.residual();
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(R[i])) return false;
    norm += R[i] * R[i];
  }
  return true;
}

// Globalisation: a correction that raises the residual norm is first watched (one Newton
// step from the trial point is taken before judging it), then halved (up to four times).
// A node at first touch of the wall (the normal force has a kink there) would otherwise
// make Newton jump back and forth between the two sides of the kink for ever, and halving
// alone keeps a contact the full step closes open for ever. False: the trial point was
// replaced by another, to be evaluated instead.
bool ParkIntegrator::keep_trial_point(Newton& nw, double norm) {
  const int n = sys_.size();
  if (nw.it == 0 || norm <= nw.accepted_norm) {
    nw.watching = false;
    nw.backtracks = 0;
    nw.accepted_norm = norm;
    return true;
  }
  if (nw.watching) {
    // The watched step did not pay off: back to the best point, halve from there.
    nw.watching = false;
    nw.a = nw.a_best;
    for (int i = 0; i < n; ++i) {
      step_[i] = 0.5 * nw.step_best[i];
      nw.a[i] += step_[i];
    }
    nw.backtracks = 1;
    nw.refresh = true;
    return false;
  }
  if (nw.backtracks == 0 && nw.watchdogs < 2) {
    // Watchdog: a contact closed by the full step is invisible to the Jacobian of the
    // point before it (open contact, no stiffness), so halving keeps Newton on the
    // open side for ever. Take one Newton step from the trial point (with its own
    // Jacobian) before judging it.
    nw.watching = true;
    ++nw.watchdogs;
    nw.a_best = nw.a;
    nw.step_best = step_;
    for (int i = 0; i < n; ++i) nw.a_best[i] -= step_[i];
    if (!nw.refresh) refresh_matrix(nw);
    return true;
  }
  if (nw.backtracks < 4) {
    ++nw.backtracks;
    for (int i = 0; i < n; ++i) {
      step_[i] *= 0.5;
      nw.a[i] -= step_[i];
    }
    return false;
  }
  // Halved four times and still higher: taken as it is.
  nw.backtracks = 0;
  nw.accepted_norm = norm;
  return true;
}

bool ParkIntegrator::solve_correction(Newton& nw) {
  if (!newton_solve(nw.refresh)) return false;
  if (nw.refresh || nw.it == 0) return true;
  // A correction from the old matrix that is not at least half the one before says
  // the old matrix no longer describes the system here: it is not taken, the
  // matrix is refreshed at this point and the correction solved again. Taken, such
  // corrections were mostly garbage: near rest the residual is at its roundoff floor
  // (a few tenths of a newton from the bottom hole assembly's 5e10 N/m connections)
  // and the old matrix turned it into spin corrections of 1e-4 to 3e-3 rad, which
  // raised the residual a thousandfold and cost two to six more iterations a step
  // (erd-10km rotary drilling: 1315 iterations, 702 matrices to 691 and 501 (with the
  // threshold 0.2 then); 1 thread 19.6-22.6 s to 11.5 s).
  const int n = sys_.size();
  const double b2 = nw.beta * nw.beta;
  double d = 0.0;
  for (int i = 0; i < n; ++i) d = std::max(d, std::abs(b2 * rhs_[i]));
  if (d <= 0.5 * nw.previous) return true;
  refresh_matrix(nw);
  return newton_solve(true);
}

bool ParkIntegrator::newton_solve(bool factor) {
  const int n = sys_.size();
  const auto& R = sys_.residual();
  for (int i = 0; i < n; ++i) rhs_[i] = -R[i];
  if (factor && !solver_.factor(sys_.values().data())) return false;
  return solver_.solve(rhs_.data());
}

// The correction dx = beta^2 da taken consistently (consistent_update.h: node 2 on the
// straight line, wall nodes around the wall, the connections' rotation linear), as the
// static solve takes its steps; the accelerations follow from the positions, so Park's
// formulas hold exactly. Large steps of erd-10km failed on the frames' spin (twist
// corrections of 0.01-0.1 rad bend the connections by the product of the angles):
// 15-19 % fewer iterations. False: a non-finite correction.
bool ParkIntegrator::take_correction(Newton& nw, double& dmax) {
  const int n = sys_.size();
  const double beta = nw.beta, b2 = beta * beta;
  bool ok = true;
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(rhs_[i])) ok = false;
    cu_dx_[i] = b2 * rhs_[i];
    dmax = std::max(dmax, std::abs(cu_dx_[i]));
  }
  if (!ok) return false;
  consistent_update(sys_.model(), wall_contacts(sys_), x_, cu_dx_, 1.0, cu_x_, sys_.threads());
  for (int i = 0; i < n; ++i) {
    const double consistent = (cu_x_[i] - xhat_[i] - beta * vhat_[i]) / b2;
    step_[i] = consistent - nw.a[i];
    nw.a[i] = consistent;
  }
  return true;
}

// Converged when no coordinate moves more than the tolerance, or at the roundoff floor:
// there the residual stops falling (positions of 1e4 m through connection stiffnesses of
// 1e9 N/m leave newtons of noise) while the corrections stay near the tolerance.
bool ParkIntegrator::newton_converged(Newton& nw, double norm, double dmax) const {
  const bool at_floor = nw.it > 0 && dmax <= 10.0 * opt_.newton_tol && norm > 0.25 * nw.previous_norm;
  nw.previous_norm = norm;
  return dmax <= opt_.newton_tol || at_floor;
}

void ParkIntegrator::settle_friction_states(bool converged) {
  if (sys_.friction_state_size() == 0) return;
  // The states of the last evaluation: the converged iterate's, within Newton's tolerance.
  if (converged) {
    zs_[2].swap(zs_[1]);
    zs_[1].swap(zs_[0]);
    zs_[0] = sys_.friction_states();
  }
  sys_.set_friction_states(zs_[0].data(), 0.0);  // held until the next step
}

void ParkIntegrator::commit(const Newton& nw) {
  set_trial_state(nw.beta, nw.a);
  xs_[2].swap(xs_[1]);
  xs_[1].swap(xs_[0]);
  xs_[0] = x_;
  vs_[2].swap(vs_[1]);
  vs_[1].swap(vs_[0]);
  vs_[0] = v_;
  a_ = nw.a;
  order_ = std::min(order_ + 1, 3);
}

void ParkIntegrator::restart_history(bool keep_accelerations) {
  order_ = 1;
  if (!keep_accelerations) std::fill(a_.begin(), a_.end(), 0.0);
}

namespace {

std::string time_cap_message(bool steady_motion, double t, const IntegrationReport& rep) {
  char buf[200];
  std::snprintf(buf, sizeof buf,
                steady_motion
                    ? "did not reach steady motion within %.4g s of simulated time (kinetic energy %.3g J, "
                      "residual %.3g N)"
                    : "did not reach rest within %.4g s of simulated time (kinetic energy %.3g J, residual %.3g N)",
                t, rep.kinetic_energy, rep.residual);
  return buf;
}

std::string newton_failure_message(double t, double h) {
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "Newton iterations failed at t = %.6g s even with a step of %.3g s (non-finite values, a "
                "singular matrix or no convergence)",
                t, h);
  return buf;
}

// The integration's progress line, at most once per interval of wall time.
class ProgressReport {
 public:
  ProgressReport(const std::function<void(const std::string&)>& progress, double interval)
      : throttle_(progress, interval) {}
  void operator()(double t, const IntegrationReport& rep, double h) {
    if (!throttle_.due()) return;
    char buf[200];
    std::snprintf(buf, sizeof buf, "multibody: t = %.4f s, kinetic energy %.4g J, residual %.4g N, step %.3g s", t,
                  rep.kinetic_energy, rep.residual, h);
    throttle_.send(buf);
  }

 private:
  ProgressThrottle throttle_;
};

}  // namespace

IntegrationReport ParkIntegrator::run(AlignedVector& x, AlignedVector& v,
                                      const std::function<void(const std::string&)>& progress) {
  IntegrationReport rep;
  reset(x, v);
  window_.clear();
  StepSizeControl control(opt_.initial_step, opt_.max_step, opt_.easy_iterations);
  ProgressReport report_progress(progress, opt_.progress_interval);
  double t = 0.0;
  long record_every = 1;
  while (true) {
    if (t >= opt_.max_time || rep.steps >= opt_.max_steps) {
      rep.message = time_cap_message(opt_.steady_motion, t, rep);
      break;
    }
    const double hs = std::min(control.step(), opt_.max_time - t + 1e-12);
    if (!step(hs)) {
      ++rep.rejected;
      rep.newton_iterations += last_iterations_;
      rep.jacobians += last_jacobians_;
      control.rejected();
      restart_history(false);
      if (control.step() < opt_.min_step) {
        rep.failed = true;
        rep.message = newton_failure_message(t, control.step() / 0.5);
        break;
      }
      continue;
    }
    t += hs;
    ++rep.steps;
    rep.newton_iterations += last_iterations_;
    rep.jacobians += last_jacobians_;
    measure_accepted_state(rep);
    record_history(t, rep, record_every);
    report_progress(t, rep, hs);
    if (finished(t, rep)) {
      rep.converged = true;
      break;
    }
    if (control.accepted(last_iterations_)) restart_history(true);
  }
  if (rep.history.empty() || rep.history.back()[0] != t) rep.history.push_back({t, rep.kinetic_energy, rep.residual});
  sys_.set_friction_states(nullptr, 0.0);  // what follows (static analyses) takes the steady state
  rep.time = t;
  x = xs_[0];
  v = vs_[0];
  return rep;
}

void ParkIntegrator::measure_accepted_state(IntegrationReport& rep) {
  rep.kinetic_energy = sys_.kinetic_energy(vs_[0].data());
  // The forces of the last evaluation are those before Newton's last correction: near
  // rest, with the steps long and the connections stiff (1e9 N/m), the predictor's
  // error of a fraction of a nanometre alone shows as a newton of out-of-balance force.
  // When the rest test may pass, the forces are evaluated at the accepted state itself
  // (the curved test case otherwise sat at rest for 55 s of simulated time showing
  // 0.3 N against its tolerance of 0.1 N).
  if (!opt_.steady_motion && rep.kinetic_energy < opt_.kinetic_energy_tol)
    sys_.evaluate(xs_[0].data(), vs_[0].data(), a_.data(), false, 1.0, 0.0, 0.0);
  rep.residual = sys_.force_residual(vs_[0].data());
}

// Every record_every-th step; thinned by half whenever it reaches 20000 points, so it stays bounded.
void ParkIntegrator::record_history(double t, IntegrationReport& rep, long& record_every) const {
  if (rep.steps % record_every == 0) rep.history.push_back({t, rep.kinetic_energy, rep.residual});
  if (rep.history.size() < 20000) return;
  std::vector<std::vector<double>> thin;
  for (std::size_t i = 0; i < rep.history.size(); i += 2) thin.push_back(rep.history[i]);
  rep.history.swap(thin);
  record_every *= 2;
}

// Rest (or steady motion), not before min_time.
bool ParkIntegrator::finished(double t, IntegrationReport& rep) {
  if (t < opt_.min_time) return false;
  if (opt_.steady_motion) return steady(t, rep);
  return rep.kinetic_energy < opt_.kinetic_energy_tol && rep.residual < opt_.residual_tol;
}

bool ParkIntegrator::steady(double t, IntegrationReport& rep) {
  const MultibodyModel& m = sys_.model();
  const auto& R = sys_.top_reaction();
  const double hook = -(R[0] * m.top_axis[0] + R[1] * m.top_axis[1] + R[2] * m.top_axis[2]);
  window_.push_back({t, hook, R[5], rep.kinetic_energy});
  std::size_t first = 0;
  while (first < window_.size() && window_[first][0] < t - opt_.steady_window) ++first;
  if (first == 0) return false;  // the history does not span a whole window yet
  window_.erase(window_.begin(), window_.begin() + static_cast<std::ptrdiff_t>(first - 1));
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (const auto& w : window_)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], w[k + 1]);
      hi[k] = std::max(hi[k], w[k + 1]);
    }
  rep.hook_spread = hi[0] - lo[0];
  rep.torque_spread = hi[1] - lo[1];
  const double floor[3] = {10.0, 1.0, 1.0};
  for (int k = 0; k < 3; ++k)
    if (hi[k] - lo[k] > opt_.steady_tolerance * std::max(std::abs(hi[k]), std::abs(lo[k])) + floor[k]) return false;
  return true;
}

}  // namespace tdsim::multibody
