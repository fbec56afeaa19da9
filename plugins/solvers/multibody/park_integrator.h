// Park's stiffly stable method with Newton iterations on the analytic Jacobian.
//
// With the three previous states, beta = 0.6 h and
//   x^ = (15 x_n - 6 x_{n-1} + x_{n-2}) / 10,  v^ = (15 v_n - 6 v_{n-1} + v_{n-2}) / 10,
// Park's formula v_{n+1} = (10 x_{n+1} - 15 x_n + 6 x_{n-1} - x_{n-2}) / (6 h) (and the
// same for accelerations) reads x_{n+1} = x^ + beta v_{n+1}, v_{n+1} = v^ + beta a_{n+1}.
// The equations of motion R(a) = M a + k - Q(x^ + beta v^ + beta^2 a, v^ + beta a) = 0 are
// solved for a_{n+1} by Newton with the matrix M + beta C + beta^2 K. Start-up (the
// method needs three past states): one step of implicit Euler (x^ = x_n, beta = h), one of
// BDF2 (x^ = (4 x_n - x_{n-1}) / 3, beta = 2 h / 3), then Park; the same restart after
// every change of the step size. The contacts' friction states (LuGre, Dahl) take the same
// formula z_{n+1} = z^ + beta z'_{n+1}, solved per contact inside each evaluation
// (friction_state_update.h): committed with the step, dropped with a rejected one; between
// steps the assembly holds the committed states, after run() the steady state again (what
// the quasi-static analyses use). Step control: a Newton failure (no convergence,
// non-finite values, a singular matrix) retries the step with h / 2; after a run of easy
// steps (3 in a row with <= easy_iterations) h doubles up to h_max. The Newton matrix is
// refreshed at the first iteration of a step and whenever a correction is not at most
// half the one before (modified Newton; such a correction is not taken but solved again
// with the matrix refreshed at that point). Each correction is taken as a
// consistent update (consistent_update.h), the accelerations following from the positions.
// A correction that raises the residual norm is watched (a Newton step from the trial point, with its Jacobian, is
// taken before judging it: a contact the full step closes is invisible to the Jacobian of
// the open side), and if that does not lower the norm below the best, halved from the best
// point, up to four times (a contact at first touch would otherwise make Newton jump
// between its two sides). Converged when no coordinate moves more than the tolerance, or
// at the roundoff floor (the residual stops falling while the corrections are within ten
// times the tolerance).
#pragma once

#include "aligned_vector.h"
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "progress_throttle.h"
#include "system_assembly.h"
#include "tdsim/linear_solver.h"
#include "tdsim/parameter_table.h"

namespace tdsim::multibody {

struct IntegratorOptions {
  double initial_step = 1e-3;  // s
  double min_step = 1e-7;      // s
  double max_step = 0.2;       // s
  // m (or rad): largest position correction at convergence. 1e-7: at 1e-8 a third of the
  // steps of erd-10km stalled at the roundoff floor (positions of 1e4 m through stiffnesses
  // of 1e9 N/m) and failed; the rest test, not this, sets the equilibrium's accuracy.
  double newton_tol = 1e-7;
  int max_newton_iterations = 10;
  // A step converged in at most this many iterations is easy; after 3 easy steps in a row
  // h doubles. 6: with 4 the steps of erd-10km grew too rarely (25 % more iterations).
  int easy_iterations = 6;
  double kinetic_energy_tol = 1.0;  // J
  double residual_tol = 1.0;        // N
  double max_time = 120.0;          // s of simulated time
  long max_steps = 2000000;
  double progress_interval = kProgressInterval;  // s of wall time
  double min_time = 0.0;                         // s: do not stop before
  // Steady motion instead of rest (the first way of friction: the string slides and turns
  // with the operation): stop when, over the last steady_window seconds, the top
  // reactions (hook load, surface torque) and the kinetic energy vary by less than
  // steady_tolerance of their values (plus 10 N, 1 N*m, 1 J).
  bool steady_motion = false;
  double steady_window = 1.0;  // s
  double steady_tolerance = 1e-3;

  // The engine parameters among these (the rest are set by the engine).
  template <class Visitor> void Visit(Visitor& v) {
    v.number(TDSIM_PARAM(kinetic_energy_tol), "J", 0.0, 1e9, "rest: kinetic energy below this");
    v.number(TDSIM_PARAM(residual_tol), "N", 0.0, 1e9,
             "rest: largest out-of-balance force (and moment / beam length) below this");
    v.number(TDSIM_PARAM(max_time), "s", 1e-6, 1e6, "cap on simulated time");
    v.number(TDSIM_PARAM(initial_step), "s", 1e-9, 10.0, "first time step");
    v.number(TDSIM_PARAM(max_step), "s", 1e-9, 10.0, "largest time step");
    v.number(TDSIM_PARAM(min_step), "s", 1e-12, 10.0, "smallest time step before giving up");
    v.number(TDSIM_PARAM(newton_tol), "m", 1e-15, 1.0, "Newton converged when no coordinate moves more than this");
    v.integer(TDSIM_PARAM(max_newton_iterations), 1, 100, "Newton iterations per step");
  }
};

struct IntegrationReport {
  bool converged = false;  // reached rest
  bool failed = false;     // numerical failure
  std::string message;
  double time = 0.0;
  long steps = 0, newton_iterations = 0, rejected = 0;  // iterations of rejected steps included
  long jacobians = 0;                                   // Newton matrices evaluated and factored (likewise)
  double kinetic_energy = 0.0, residual = 0.0;
  std::vector<std::vector<double>> history;       // time, kinetic energy, residual
  double hook_spread = 0.0, torque_spread = 0.0;  // steady motion: variation over the window
};

class ParkIntegrator {
 public:
  ParkIntegrator(SystemAssembly& system, LinearSolver& solver, const IntegratorOptions& options);

  // Integrates from positions x and velocities v (updated in place) until rest (or steady
  // motion), the time cap or a failure. The held coordinates (the top frame) move with
  // their initial velocities.
  IntegrationReport run(AlignedVector& x, AlignedVector& v, const std::function<void(const std::string&)>& progress);

  // One step of size h from the stored history (tests): false if Newton failed.
  void reset(const AlignedVector& x, const AlignedVector& v);
  bool step(double h);
  const AlignedVector& x() const { return xs_[0]; }
  const AlignedVector& v() const { return vs_[0]; }
  const AlignedVector& a() const { return a_; }
  int last_iterations() const { return last_iterations_; }
  // The friction states of the last accepted step (friction_state_update.h: each
  // contact's, advanced with the same formula and history as the positions; the model's
  // initial states at first). They carry over from one run() to the next.
  const AlignedVector& friction_states() const { return zs_[0]; }
  void set_friction_states(const AlignedVector& z) { zs_[0] = z; }

 private:
  // One step's Newton iteration: the accelerations it solves for and what its matrix
  // policy and globalisation carry from one iteration to the next (park_integrator.cpp).
  struct Newton;

  // The step's predictor x^, v^ (and z^ of the friction states); returns beta.
  double predict(double h);
  // Newton on R(a) = 0 from nw.a: true when converged (nw.a then holds a_{n+1}). Each
  // iteration, in this order: the trial point and its evaluation, the globalisation's
  // verdict on it, the correction solved and taken, the convergence test.
  bool solve_accelerations(Newton& nw);
  void set_trial_state(double beta, const AlignedVector& a);  // v_, x_ from the predictor and a
  void evaluate(Newton& nw);                                  // at the trial point, the matrix if nw.refresh
  void refresh_matrix(Newton& nw);                            // evaluate again, with the matrix
  bool residual_norm(double& norm) const;                     // false: a non-finite residual
  bool keep_trial_point(Newton& nw, double norm);             // false: replaced, evaluate again
  bool solve_correction(Newton& nw);                          // into rhs_; false: the solver failed
  bool newton_solve(bool factor);                             // rhs_ = -R, solved (with a new factorisation if factor)
  bool take_correction(Newton& nw, double& dmax);             // into nw.a; false: non-finite
  bool newton_converged(Newton& nw, double norm, double dmax) const;
  // The end of a step: the friction states committed (if converged) or dropped, then the
  // accepted state made the newest of the history.
  void settle_friction_states(bool converged);
  void commit(const Newton& nw);
  // A new step size voids the history of the old one: the method starts again from the
  // last accepted state (order 1), with its accelerations as Newton's first guess or zero.
  void restart_history(bool keep_accelerations);

  // run(): the figures of an accepted step, the history, the end tests.
  void measure_accepted_state(IntegrationReport& rep);
  void record_history(double t, IntegrationReport& rep, long& record_every) const;
  bool finished(double t, IntegrationReport& rep);
  // Steady motion: whether the window ending now is steady (updates the report's spreads).
  bool steady(double t, IntegrationReport& rep);

  SystemAssembly& sys_;
  LinearSolver& solver_;
  IntegratorOptions opt_;
  AlignedVector xs_[3], vs_[3];
  AlignedVector a_, xhat_, vhat_, x_, v_, rhs_, step_;
  AlignedVector zs_[3], zhat_;  // friction states: history (as xs_) and predictor
  int order_ = 0;               // number of past states available (1..3)
  int last_iterations_ = 0, last_jacobians_ = 0;
  AlignedVector cu_dx_, cu_x_;                 // the consistent update's step and result
  std::vector<std::array<double, 4>> window_;  // t, hook load, surface torque, kinetic energy
};

}  // namespace tdsim::multibody
