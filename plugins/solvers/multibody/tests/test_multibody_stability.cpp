// The stability analysis: the block Cholesky factorisation of the symmetric tangent
// stiffness against a dense one; the lowest eigenvalue against the dense eigenvalues of the
// forces' own derivatives (central differences of the generalised forces: every load,
// the dead loads at the bit included); the lowest mode of a straight string below the
// buckling limits against the closed form of its twist. (The signs on straight and
// buckled strings: test_multibody_buckling.cpp.)
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Eigenvalues>

#include <numbers>

#include "eigen_sparse_solver.h"
#include "multibody_test_support.h"
#include "static_newton.h"
#include "static_start.h"
#include "stability_analysis.h"
#include "symmetric_block_cholesky.h"
#include "tangent_stiffness.h"

namespace tdsim::multibody {
namespace {

using testing::Plugins;

using testing::kShortCurvedCase;

// The dense scaled symmetric part of sys's last matrix, the held diagonal as the block
// factorisation sets it.
Eigen::MatrixXd dense_symmetric(const SystemAssembly& sys, const std::vector<double>& scale, double held) {
  const Eigen::MatrixXd m = testing::dense_matrix(sys);
  Eigen::MatrixXd a = 0.5 * (m + m.transpose());
  for (int i = 0; i < a.rows(); ++i)
    for (int j = 0; j < a.cols(); ++j) a(i, j) /= scale[i] * scale[j];
  for (int k = 0; k < 6; ++k) {
    a.row(k).setZero();
    a.col(k).setZero();
    a(k, k) = held;
  }
  return a;
}

TEST(MultibodyStability, BlockCholeskyIsTheDenseFactorisation) {
  Plugins plugins;
  ModelOptions mo;
  mo.beams_per_joint = 1;
  auto t = testing::make_model(kShortCurvedCase, mo, plugins);
  SystemAssembly sys(t->model, 1);
  const AlignedVector zero(sys.size(), 0.0);
  sys.evaluate(t->model.initial_state.data(), zero.data(), zero.data(), true, 0.0, 0.0, 1.0);
  const std::vector<double> scale = coordinate_lengths(t->model);
  const double held = largest_diagonal(sys, scale);
  const Eigen::MatrixXd a = dense_symmetric(sys, scale, held);
  const Eigen::VectorXd lambda =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a, Eigen::EigenvaluesOnly).eigenvalues();
  SymmetricBlockCholesky llt(t->model);
  // Positive definite exactly above the lowest eigenvalue.
  EXPECT_TRUE(llt.factor(sys, scale, held, lambda[0] - 1e-6 * std::abs(lambda[0]) - 1e-9));
  EXPECT_FALSE(llt.factor(sys, scale, held, lambda[0] + 1e-3 * (lambda[1] - lambda[0])));
  // A solve is the dense one.
  const double sigma = lambda[0] - 1.0;
  ASSERT_TRUE(llt.factor(sys, scale, held, sigma));
  Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(sys.size(), -1.0, 2.0), x(sys.size());
  llt.solve(b.data(), x.data());
  const Eigen::VectorXd ref = (a - sigma * Eigen::MatrixXd::Identity(a.rows(), a.cols())).ldlt().solve(b);
  EXPECT_LT((x - ref).norm(), 1e-8 * ref.norm());
}

// A horizontal hole of length L holding drill pipe only (2.35 m beams), pushed at the bit
// with wob (N), without friction.
std::string horizontal_pipe(double length, double wob) {
  const std::string l = std::to_string(length);
  return "name: horizontal pipe\nwell:\n  survey:\n    stations: [[0, 90, 0], [" + l +
         ", 90, 0]]\n  hole:\n    - {name: open hole, to_md: " + l +
         ", diameter: 0.2159, friction: 0.0}\nfluid: {density: 1100}\nstring:\n  - {name: drill pipe, length: fill, "
         "od: "
         "0.127, id: 0.1086, linear_mass: 31.2, joint_length: 9.4}\noperations:\n  - {name: push, type: "
         "slide_drilling, "
         "wob: " +
         std::to_string(wob) + ", rop: \"10 m/h\"}\n";
}

// The case's model (4 beams per joint) brought to its static equilibrium (the straight
// string on the low side: it starts symmetric and stays so).
struct AtRest {
  std::unique_ptr<testing::TestModel> t;
  std::unique_ptr<SystemAssembly> sys;
  AlignedVector x;
};
AtRest at_rest(const std::string& yaml, const Plugins& plugins) {
  AtRest r;
  ModelOptions mo;
  mo.beams_per_joint = 4;
  r.t = testing::make_model(yaml, mo, plugins);
  r.sys = std::make_unique<SystemAssembly>(r.t->model, 1);
  r.x = r.t->model.initial_state;
  const Case& c = r.t->kase;
  start_from_static_chain(c, c.operations[0], r.t->source, r.t->model, mo.beams_per_joint, plugins.friction(),
                          &plugins.contact(), r.x);
  auto solver = make_eigen_sparse_solver();
  const StaticNewtonReport rep = solve_static(*r.sys, *solver, r.x, StaticNewtonOptions{});
  EXPECT_TRUE(rep.converged) << rep.message;
  return r;
}

// The stiffness of the forces along v (in the model's coordinates; unit norm in the
// scaled ones): -v . dQ/dx v by central differences of the generalised forces at x.
double stiffness_along(SystemAssembly& sys, const AlignedVector& x, const std::vector<double>& v) {
  const int n = sys.size();
  const AlignedVector zero(n, 0.0);
  const double h = 1e-6;  // (v's largest entries are O(1) m)
  AlignedVector plus = x, minus = x;
  for (int k = 6; k < n; ++k) {
    plus[k] += h * v[k];
    minus[k] -= h * v[k];
  }
  sys.evaluate(plus.data(), zero.data(), zero.data(), false, 0.0, 0.0, 0.0);
  const AlignedVector q_plus = sys.forces();
  sys.evaluate(minus.data(), zero.data(), zero.data(), false, 0.0, 0.0, 0.0);
  double k = 0.0;
  for (int i = 6; i < n; ++i) k -= v[i] * (q_plus[i] - sys.forces()[i]) / (2.0 * h);
  return k;
}

// Pushed at the bit with 100 kN the straight pipe's free end is unstable: its end beam
// turns under the dead load, whose lever arm turns with it. That stiffness (-F/L on the
// end's tilt) is not in the assembled matrix (bit_load_stiffness.h): without it the
// analysis found this string stable (+290 N/m, its twist) where the forces say -3741 N/m
// (and on bench_buckling a stable string's twist came out at -0.094 N/m against +0.085).
TEST(MultibodyStability, LowestEigenvalueIsTheForcesOwnWithTheBitLoad) {
  Plugins plugins;
  AtRest r = at_rest(horizontal_pipe(60, 1e5), plugins);
  const StabilityAnalysis a = analyse_stability(*r.sys, r.x);
  ASSERT_TRUE(a.computed) << a.message;
  EXPECT_TRUE(a.unstable());
  // The Rayleigh quotient of the forces' own derivative along the mode is the eigenvalue
  // (it is above it along any other direction).
  const double along = stiffness_along(*r.sys, r.x, a.mode);
  EXPECT_NEAR(a.eigenvalues[0], along, 1e-4 * std::abs(along));
}

// Below every buckling limit (10 kN; Dawson-Paslay's 171 kN, the free end's tens of kN)
// the lowest mode of a long string is its twist, the top held and the bit free of
// torque (slide drilling without friction): a shaft fixed at one end, free at the other,
// lowest eigenvalue GJ (pi / 2 L_s)^2 / L in the coordinates measured as arcs at the
// beam length L (the Rayleigh quotient of the quarter sine, its norm sum (L theta_i)^2).
TEST(MultibodyStability, StraightStringBelowTheLimitsHasItsTwistLowestAndPositive) {
  Plugins plugins;
  const double length = 120.0;
  AtRest r = at_rest(horizontal_pipe(length, 1e4), plugins);
  const StabilityAnalysis a = analyse_stability(*r.sys, r.x);
  ASSERT_TRUE(a.computed) << a.message;
  EXPECT_FALSE(a.unstable());
  const Case& c = r.t->kase;
  const LaidComponent& pipe = lay_string(c, c.well.last_md()).components.front();
  const double L = 9.4 / 4.0, ls = r.t->model.node_md.back();
  const double twist = pipe.GJ() * std::pow(std::numbers::pi / (2.0 * ls), 2) / L;
  EXPECT_NEAR(a.eigenvalues[0], twist, 0.03 * twist);  // (70.13 against 68.99 N/m)
  // The mode is the frames' spin (u = L theta on each beam's third angle).
  const MultibodyModel& m = r.t->model;
  double spin = 0.0, all = 0.0;
  const std::vector<double> scale = coordinate_lengths(m);
  for (int k = 0; k < m.size(); ++k) all += std::pow(a.mode[k] * scale[k], 2);
  for (int b = 0; b < m.beam_count(); ++b) spin += std::pow(a.mode[m.offsets[b] + 5] * scale[m.offsets[b] + 5], 2);
  EXPECT_GT(spin / all, 0.99);
}

}  // namespace
}  // namespace tdsim::multibody
