// The equilibrium of the same model solved directly: Newton on the static residual
// R(x) = -Q(x, v = 0) with the stiffness matrix K = -dQ/dx (the Park Jacobian without its
// damping), from the three-step (or plain) start: damped by lambda M (pseudo-transient
// continuation), globalised by a line search on |R|, limited in step length (where
// contacts open and close a full Newton step can throw a node through the wall), and with
// every node 2 moved along the linearised step rather than on the arc of its frame's
// rotation (consistent_update in the source: the stiff connections would otherwise see
// the arc's second-order shortening as kilonewtons of force no step predicted).
#pragma once

#include "aligned_vector.h"
#include <functional>
#include <string>
#include <vector>

#include "progress_throttle.h"
#include "system_assembly.h"
#include "tdsim/linear_solver.h"

namespace tdsim::multibody {

struct StaticNewtonOptions {
  int max_iterations = 300;
  // A line on the solve's progress (iteration, residual) at most once per
  // progress_interval of wall time (ProgressThrottle); may be empty.
  std::function<void(const std::string&)> progress;
  double progress_interval = kProgressInterval;  // s
  double residual_tolerance = 1.0;               // N (static_residual)
  // N, N*m: and the last step changed the held top's reaction (force, generalised moment)
  // by less than this. The residual's largest component misses a twist error spread over
  // the string: erd-10km rotating off bottom stood at 0.35 N with the surface torque
  // 0.52 % (137 N*m) above the 26,299.92 N*m two more steps give. Below the tolerance a
  // step is taken if it keeps the residual there, as |R| is then near its roundoff floor.
  double reaction_tolerance = 1.0;
  // m per iteration, step limit of any frame origin. Where a start is off by the hole's
  // width (8 cm on erd-10km) 1 cm made Newton's first iterations crawl (20 km trip out: 6
  // of them moving one node at md 1261 by 6 cm); 2, 3 or 4 cm take the same iterations
  // within 1 on the length family, and a node a long step throws at the wall is watched
  // (watch_closing_contacts).
  double max_translation = 0.02;
  double initial_lambda = 1e2;  // 1/s2: weight of the mass matrix in the first steps
  // lambda shrinks by this after a full step (grows x2 after a cut one). Each damped step
  // leaves lambda / (lambda + omega^2) of a mode's error, and the string's softest modes
  // (stretch, twist: omega^2 ~ 10 s^-2 on 2.5 km, 0.15 on 20 km) soften with the square of
  // its length: by tenths (lambda 20, 2, 0.2, 0.02) a 20 km string still kept 56 % and 11 %
  // of its stretch error in the last two damped steps, where a 2.5 km one kept 2 % and 0.2 %,
  // so the long strings took two more iterations. By fiftieths (4, 0.08, then plain Newton)
  // the family of tests/bench takes 99 iterations instead of 120, 6 on every operation
  // of 20 km (docs/performance.md, "A length-independent iteration count").
  double lambda_decrease = 0.02;
  // 1/s2: below it lambda is 0 (plain Newton). Well below omega^2 of the string's lowest
  // axial and torsional modes (0.1-1 s^-2 for 10-20 km): at 1.0 the damped steps
  // converged by a factor ~0.9 per step on a 15 km string.
  double lambda_floor = 0.01;
  int max_step_cuts = 12;  // halvings of the step in the line search
  // Stalled: the best residual has not fallen by 1 % in this many iterations (a string
  // that buckles: the plain solve sits at a kink of |R| for ever; the stability analysis
  // and the descent solve go on from there).
  int stall_iterations = 40;
  // (max_iterations counts the factorisations, refused steps and watched ones too)
  // The pseudo-transient term gives every frame's spin the rotary inertia of the beam about
  // a transverse axis (m L^2 / 12) instead of its polar one (m r^2, 1e-3 of it): the whole
  // string's torsion is soft (GJ / L), so without it the damped steps spun a long string's
  // frames by radians to tens of radians at once while its tilts moved by millimetres.
  bool spin_pseudo_inertia = true;
  // A full step that raises |R| and puts a node on the wall that was off it is watched:
  // one Newton step from the trial point, with its own matrix (which has that contact's
  // stiffness), is taken and kept if it ends below |R| at x; otherwise the line search
  // halves the first step as before. (The matrix at x has no stiffness for an open contact,
  // so halving alone crept towards the wall over several iterations.)
  bool watch_closing_contacts = true;
};

struct StaticNewtonReport {
  bool converged = false;
  int iterations = 0;     // factorisations
  int watched_steps = 0;  // full steps watched (watch_closing_contacts)
  int watched_kept = 0;   // of which the step from the trial point was kept
  double residual = 0.0;
  std::string message;
  std::vector<std::vector<double>> history;  // iteration, 0, residual
};

// The out-of-balance of a static state: SystemAssembly::force_residual (the frames) and
// the same on the node-2 coordinates (force, moment / beam length), N.
double static_residual(const SystemAssembly& sys);

StaticNewtonReport solve_static(SystemAssembly& sys, LinearSolver& solver, AlignedVector& x,
                                const StaticNewtonOptions& options);

}  // namespace tdsim::multibody
