// The equilibrium of the same model solved directly: Newton on the static residual
// R(x) = -Q(x, v = 0) with the stiffness matrix K = -dQ/dx (the Park Jacobian without its
// damping), from the three-step (or plain) start: damped by lambda M (lambda adapted to
// the decrease of |R|) and limited in step length, because where contacts open and close a
// full Newton step can throw a node through the wall.
#pragma once

#include <string>
#include <vector>

#include "system_assembly.h"
#include "tdsim/linear_solver.h"

namespace tdsim::multibody {

struct StaticNewtonOptions {
  int max_iterations = 1000;
  double residual_tolerance = 1.0;  // N (force_residual)
  double max_translation = 0.01;    // m per iteration, step limit of any frame or node
  double initial_lambda = 1e3;      // 1/s2: weight of the mass matrix in the first steps
  double lambda_decrease = 0.5;     // lambda shrinks by this (times the residual ratio) per step
  double growth_limit = 1e6;        // a step that multiplies |R| by more is taken back
  double lambda_floor = 1.0;        // 1/s2: below it lambda is 0 (plain Newton)
  // (max_iterations counts refused steps too)
};

struct StaticNewtonReport {
  bool converged = false;
  int iterations = 0;
  double residual = 0.0;
  std::string message;
  std::vector<std::vector<double>> history;  // iteration, 0, residual
};

StaticNewtonReport solve_static(SystemAssembly& sys, LinearSolver& solver, std::vector<double>& x,
                                const StaticNewtonOptions& options);

}  // namespace tdsim::multibody
