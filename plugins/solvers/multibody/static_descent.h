// The static solve off an unstable equilibrium: a string perturbed along an unstable mode
// must go on to a stable equilibrium, where the plain static solve (static_newton.h)
// converges to whatever equilibrium is nearest: from a string a few per cent of the
// clearance off its straight, unstable equilibrium |R| falls fastest straight back to it.
//
// Descent: Levenberg-Marquardt in the length-scaled coordinates of tangent_stiffness.h,
// (K + mu C^2) dx = -R, C = diag(coordinate lengths), i.e. K_u + mu I in the scaled
// coordinates, K with the friction as a dead load (ContactEnvironment::
// friction_as_dead_load: its unsymmetric derivatives would keep the symmetric part
// indefinite on a rotating string), mu (N/m) raised fourfold until the symmetric part is
// positive definite (symmetric_block_cholesky.h), so that every step is a descent
// direction of the energy. A step moves no frame origin more than max_translation. The
// line search asks the energy to fall (its change by the trapezoid rule, exact for a
// quadratic energy, the friction's work at the iterate's friction forces), not |R|:
// leaving an unstable equilibrium raises |R| before it falls. Along an unstable mode of
// eigenvalue k < 0 each step multiplies the perturbation by mu / (mu + k) > 1. mu falls
// fourfold after every full step and is 0 below 1e-3 of its start.
// Then the plain solve: once a full step with mu = 0 is taken the string is where K is
// positive definite, and with friction the energy with the friction frozen at each
// iterate is not one energy (the iterates can go round in circles). Where the plain solve
// stalls short of the tolerance (a kink of |R| where a contact opens), the descent again
// from there with a small mu; all within max_iterations.
#pragma once

#include "aligned_vector.h"
#include "static_newton.h"

namespace tdsim::multibody {

struct StaticDescentOptions {
  int max_iterations = 3000;        // factorisations, refused steps too
  double residual_tolerance = 1.0;  // N (static_residual)
  double max_translation = 0.01;    // m per iteration, step limit of any frame origin
  double initial_shift = 1e3;       // N/m: mu at the start (typically twice minus the lowest eigenvalue)
  int max_step_cuts = 12;           // halvings of a step in the line search
  // As StaticNewtonOptions::progress.
  std::function<void(const std::string&)> progress;
  double progress_interval = kProgressInterval;  // s
};

StaticNewtonReport solve_static_descent(SystemAssembly& sys, LinearSolver& solver, AlignedVector& x,
                                        const StaticDescentOptions& options);

}  // namespace tdsim::multibody
