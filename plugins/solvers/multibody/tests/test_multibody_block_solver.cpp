// The block-tridiagonal solver against a dense LU of the same Newton matrix: the
// integrator's (mass, damping and stiffness) and the static solver's (stiffness plus a
// pseudo-time mass), with and without normal modes, on 1 and 2 threads.
#include <gtest/gtest.h>
#include "aligned_vector.h"

#include <cmath>

#include "block_tridiagonal_solver.h"
#include "multibody_test_support.h"

namespace tdsim::multibody {
namespace {

using testing::Plugins;

// A building, turning well with a tight hole: nodes press the wall, the connections bend.
const char* kCurvedCase = R"(
name: block solver
well:
  survey:
    stations: [[0, 0, 0], [80, 25, 10], [160, 60, 40], [260, 80, 60]]
  hole:
    - {name: casing, to_md: 120, diameter: 0.2205, friction: 0.2}
    - {name: open hole, to_md: 260, diameter: 0.2159, friction: 0.3}
fluid: {density: 1200}
string:
  - {name: collars, length: 40, od: 0.1651, id: 0.0714, joint_length: 10}
  - {name: pipe, length: fill, od: 0.127, id: 0.1086, linear_mass: 31.2, tool_joint_od: 0.1651, joint_length: 9.5}
operations:
  - {name: drilling, type: rotary_drilling, wob: "50 kN", tob: "5 kN*m", rop: "20 m/h", rpm: 60}
)";

// Positions off the laid string (so that contacts and bent connections are in the matrix)
// and some velocities, deterministic.
void perturb(const MultibodyModel& m, AlignedVector& x, AlignedVector& v) {
  for (int i = 1; i < m.beam_count(); ++i)
    for (int k = 0; k < m.beams[i].size(); ++k) {
      const double s = std::sin(1.7 * i + 0.9 * k);
      x[m.offsets[i] + k] += (k < 3 ? 0.02 : (k < 6 ? 0.005 : 5e-4)) * s;
      v[m.offsets[i] + k] = 0.1 * std::cos(1.3 * i + 0.7 * k);
    }
}

AlignedVector solve_with(const SystemAssembly& sys, int threads, const AlignedVector& b, long& fallbacks) {
  BlockTridiagonalSolver solver(sys.matrix(), threads, nullptr);
  EXPECT_TRUE(solver.analyze(sys.size(), sys.col_ptr().data(), sys.row_index().data())) << solver.last_error();
  EXPECT_TRUE(solver.factor(sys.values().data()));
  AlignedVector x = b;
  EXPECT_TRUE(solver.solve(x.data())) << solver.last_error();
  fallbacks = solver.fallback_count();
  return x;
}

void check_matrix(int normal_modes, double alpha_m, double beta_v, double beta_x) {
  Plugins plugins;
  ModelOptions opt;
  opt.beams_per_joint = 2;
  opt.normal_modes = normal_modes;
  auto t = testing::make_model(kCurvedCase, opt, plugins);
  const MultibodyModel& m = t->model;
  ASSERT_GE(m.beam_count(), 40);
  SystemAssembly sys(m, 1);
  AlignedVector x = m.initial_state, v(m.size(), 0.0), a(m.size(), 0.0);
  perturb(m, x, v);
  sys.evaluate(x.data(), v.data(), a.data(), true, alpha_m, beta_v, beta_x);
  const Eigen::MatrixXd A = testing::dense_matrix(sys);
  Eigen::VectorXd b(m.size());
  for (int i = 0; i < m.size(); ++i) b[i] = std::cos(0.37 * i) * (1.0 + i % 7);
  const Eigen::VectorXd reference = A.fullPivLu().solve(b);
  const AlignedVector bv(b.data(), b.data() + b.size());
  long fallbacks1 = -1, fallbacks2 = -1;
  const AlignedVector x1 = solve_with(sys, 1, bv, fallbacks1);
  const AlignedVector x2 = solve_with(sys, 2, bv, fallbacks2);
  const Eigen::Map<const Eigen::VectorXd> s1(x1.data(), m.size());
  EXPECT_LT((s1 - reference).cwiseAbs().maxCoeff(), 1e-9 * reference.cwiseAbs().maxCoeff());
  // Backward error at the level of a pivoted dense LU's.
  const double scale = A.cwiseAbs().rowwise().sum().maxCoeff() * s1.cwiseAbs().maxCoeff() + b.cwiseAbs().maxCoeff();
  EXPECT_LT((A * s1 - b).cwiseAbs().maxCoeff() / scale, 1e-13);
  EXPECT_EQ(fallbacks1, 0);  // no fallback was given: the blocks alone must do
  EXPECT_EQ(x1, x2);         // the same split on any number of threads: the same numbers
}

TEST(MultibodyBlockSolver, IntegratorMatrixMatchesDenseLu) { check_matrix(0, 1.0, 2e-3, 4e-6); }
TEST(MultibodyBlockSolver, IntegratorMatrixWithNormalModesMatchesDenseLu) { check_matrix(4, 1.0, 2e-3, 4e-6); }
TEST(MultibodyBlockSolver, StaticMatrixMatchesDenseLu) { check_matrix(0, 1.0, 0.0, 1.0); }

// With the block solver the evaluations leave the compressed values alone (the assembly
// keeps none); written from the blocks when a compressed-column solver needs them, they
// must be those an evaluation writes for one (on another thread count, too), and a
// diagonal shift must reach both alike.
TEST(MultibodyBlockSolver, CompressedValuesWrittenFromTheBlocksAreTheEvaluations) {
  Plugins plugins;
  ModelOptions opt;
  auto t = testing::make_model(kCurvedCase, opt, plugins);
  const MultibodyModel& m = t->model;
  AlignedVector x = m.initial_state, v(m.size(), 0.0), a(m.size(), 0.0);
  perturb(m, x, v);
  SystemAssembly every(m, 1), blocks_only(m, 2);
  blocks_only.set_compressed_values(false);
  every.evaluate(x.data(), v.data(), a.data(), true, 1.0, 2e-3, 4e-6);
  blocks_only.evaluate(x.data(), v.data(), a.data(), true, 1.0, 2e-3, 4e-6);
  EXPECT_TRUE(blocks_only.values().empty());
  const BlockTridiagonalMatrix& matrix = blocks_only.matrix();
  ASSERT_EQ(static_cast<std::size_t>(matrix.nonzeros()), every.values().size());
  AlignedVector written(matrix.nonzeros(), -1.0);
  matrix.write_compressed_columns(written.data());
  EXPECT_EQ(written, every.values());
  std::vector<double> shift(m.size());
  for (int k = 0; k < m.size(); ++k) shift[k] = 1.0 + 0.01 * k;
  every.add_to_diagonal(shift);
  blocks_only.add_to_diagonal(shift);
  matrix.write_compressed_columns(written.data());
  EXPECT_EQ(written, every.values());
  EXPECT_EQ(testing::dense_matrix(every)(7, 7), every.diagonal_block(0)(7, 7));
  EXPECT_NE(every.diagonal_block(0)(7, 7), 0.0);
}

}  // namespace
}  // namespace tdsim::multibody
