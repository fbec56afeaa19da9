// The stability of a static equilibrium: the lowest eigenvalues of the symmetric part of
// the tangent stiffness K = -dQ/dx at rest (every force element, contacts and friction
// included), in the length-scaled coordinates of tangent_stiffness.h (N/m).
//
// A straight string on the low side of a horizontal hole is an equilibrium under any
// compression (every force is symmetric about the vertical plane, so a solve that starts
// symmetric stays symmetric); above the sinusoidal limit it is unstable, and K has a
// negative eigenvalue whose mode is a lateral wave. The lowest eigenvalues come from
// shift-invert Lanczos (Spectra's SymEigsShiftSolver) on a sparse Cholesky factorisation
// of K_sym - sigma I with sigma below the lowest eigenvalue. The factorisation is its own
// certificate: it succeeds exactly when K_sym - sigma I is positive definite. So sigma
// starts just below zero (a thousandth of the matrix's roundoff level) and, where the factorisation
// fails (an eigenvalue below sigma), steps down tenfold until it succeeds and is then
// narrowed by geometric bisection, so that Lanczos converges fast on the eigenvalues just
// above it.
#pragma once

#include <string>
#include <vector>

#include "aligned_vector.h"
#include "system_assembly.h"

namespace tdsim::multibody {

struct StabilityOptions {
  int eigenvalues = 3;       // how many of the lowest
  int lanczos_vectors = 30;  // Spectra's ncv
  // Relative accuracy of the eigenvalues of the shifted inverse (Spectra's tol). The mode
  // is the perturbation's direction, and the way to the buckled rest follows it: with
  // 2 eigenvalues, 20 vectors and 1e-6 (a fifth cheaper on erd-10km) the long case of
  // bench_buckling took 2044 iterations and two perturbations instead of 892 and one.
  double tolerance = 1e-10;
  // An eigenvalue below -negative_tolerance * (largest diagonal entry) is negative (the
  // equilibrium unstable); the symmetric part of the assembled matrix is exact to the
  // roundoff of its largest entries (connections, contacts: 1e8-1e11 N/m).
  double negative_tolerance = 1e-11;
  // The first shift sigma, as a fraction of that threshold below zero. Lanczos on the
  // shifted inverse separates the lowest eigenvalues by (lambda_2 - lambda_1) /
  // (lambda_2 - sigma): at sigma = -threshold (5.4 N/m on erd-10km) every eigenvalue
  // of the string's soft modes (1e-4 - 1e-2 N/m) maps to nearly 1 / 5.4, and the restarts
  // grew with their number, i.e. with the length (31 products on 2.5 km, 297 on 20 km); at
  // a thousandth of it 31 on every length of the family. An eigenvalue between the shift
  // and -threshold (roundoff-level, still stable) only costs a few more factorisations.
  double initial_shift = 1e-3;
};

struct StabilityAnalysis {
  bool computed = false;
  std::vector<double> eigenvalues;  // the lowest, ascending, N/m
  std::vector<double> mode;         // the lowest one's eigenvector, in the model's coordinates
  double negative_threshold = 0.0;  // N/m: below -this an eigenvalue counts as negative
  int factorizations = 0;
  std::string message;  // what failed, when not computed

  bool unstable() const { return computed && !eigenvalues.empty() && eigenvalues[0] < -negative_threshold; }
};

// Evaluates the tangent stiffness of sys at positions x (velocities and accelerations zero)
// and returns its lowest eigenvalues with the lowest mode.
StabilityAnalysis analyse_stability(SystemAssembly& sys, const AlignedVector& x, const StabilityOptions& options = {});

}  // namespace tdsim::multibody
