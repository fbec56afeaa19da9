// Static Newton's globalisation changes the path to the equilibrium, never the
// equilibrium: each of its parts is switched off in turn on a case where it matters, and
// the two solves must come to the same rest, the one with it in fewer iterations.
#include <gtest/gtest.h>
#include "aligned_vector.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

#include "eigen_sparse_solver.h"
#include "multibody_test_support.h"
#include "static_newton.h"
#include "static_start.h"

namespace tdsim::multibody {
namespace {

using testing::Plugins;

std::string file_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Rest {
  StaticNewtonReport report;
  double hook_load = 0.0, torque = 0.0;  // N, N*m: the held top's reactions
};

// The three-step start of operation `op` of the case, solved by static Newton with `opt`.
Rest solve_from_start(const std::string& yaml, int op, const StaticNewtonOptions& opt, const Plugins& plugins) {
  auto t = testing::make_model(yaml, ModelOptions{}, plugins, op);
  const MultibodyModel& m = t->model;
  AlignedVector x = m.initial_state;
  EXPECT_EQ(start_from_static_chain(t->kase, t->kase.operations[op], t->source, m, 1, plugins.friction(),
                                    &plugins.contact(), x),
            "");
  SystemAssembly sys(m, 1);
  auto solver = make_eigen_sparse_solver();
  Rest r;
  r.report = solve_static(sys, *solver, x, opt);
  const AlignedVector zero(m.size(), 0.0);
  sys.evaluate(x.data(), zero.data(), zero.data(), false, 0.0, 0.0, 1.0);
  r.hook_load =
      std::sqrt(sys.top_reaction()[0] * sys.top_reaction()[0] + sys.top_reaction()[1] * sys.top_reaction()[1] +
                sys.top_reaction()[2] * sys.top_reaction()[2]);
  r.torque = std::abs(sys.top_reaction()[5]);
  return r;
}

void expect_same_rest(const Rest& a, const Rest& b) {
  ASSERT_TRUE(a.report.converged) << a.report.message;
  ASSERT_TRUE(b.report.converged) << b.report.message;
  EXPECT_NEAR(a.hook_load, b.hook_load, 1e-5 * b.hook_load);
  EXPECT_NEAR(a.torque, b.torque, 1e-4 * b.torque);
}

// Operation op of the case in `file` solved with the default options and with one part
// of the globalisation switched off.
struct WithAndWithout {
  Rest with, without;
};
WithAndWithout with_and_without(const std::string& file, int op, void (*switch_off)(StaticNewtonOptions&)) {
  Plugins plugins;
  const std::string yaml = file_text(file);
  StaticNewtonOptions off;
  switch_off(off);
  return {solve_from_start(yaml, op, StaticNewtonOptions{}, plugins), solve_from_start(yaml, op, off, plugins)};
}

// case-w's trip out: a full step early in the solve puts nodes on the wall, which the
// matrix at the point before it has no stiffness for. Halving crept towards the wall (14
// iterations); the step from the trial point, with those contacts in its matrix, goes on
// from there (7, one of them the watched step's).
TEST(MultibodyStaticNewton, AStepThatClosesAContactIsWatchedNotHalved) {
  const WithAndWithout r = with_and_without(std::string(TDSIM_TEST_DATA) + "/checks/case-w.yaml", 0,  // trip out
                                            [](StaticNewtonOptions& o) { o.watch_closing_contacts = false; });
  expect_same_rest(r.with, r.without);
  EXPECT_GE(r.with.report.watched_kept, 1);
  EXPECT_EQ(r.without.report.watched_steps, 0);
  EXPECT_LT(r.with.report.iterations, r.without.report.iterations);
}

// erd-15km rotating off bottom (the length family of tests/bench): the string turns
// against friction, so Newton must find the twist of 15 km of string (GJ / L about 70
// N*m/rad) while its nodes move by millimetres. With the spins' pseudo-inertia only as
// large as their polar one, the damped steps spun the frames by radians and the line
// search cut them (22 iterations); with the tilts' (m L^2 / 12): 7.
TEST(MultibodyStaticNewton, TheSpinsAreDampedLikeTheTilts) {
  const WithAndWithout r = with_and_without(std::string(TDSIM_TEST_DATA) + "/../bench/cases/erd-15km.yaml",
                                            1,  // rotating off bottom
                                            [](StaticNewtonOptions& o) { o.spin_pseudo_inertia = false; });
  expect_same_rest(r.with, r.without);
  EXPECT_LT(r.with.report.iterations, r.without.report.iterations);
}

// erd-10km rotating off bottom with lambda shrinking by tenths (the schedule before
// StaticNewtonOptions::lambda_decrease was 0.02), judged by its largest residual alone,
// stopped with the surface torque 126 N*m (0.48 %) too high: a twist error spread
// over 2189 beams is a hundredth of a newton per beam. The top's reaction, which sums it,
// must have settled too: the torque is then that of a solve run on to the residual's
// roundoff floor.
TEST(MultibodyStaticNewton, TheSurfaceTorqueHasSettledWhenItStops) {
  Plugins plugins;
  const std::string yaml = file_text(std::string(TDSIM_SHARE_DIR) + "/cases/erd-10km.yaml");
  const int op = 1;  // rotating off bottom
  StaticNewtonOptions tenths;
  tenths.lambda_decrease = 0.1;
  StaticNewtonOptions to_floor = tenths, largest_only = tenths;
  to_floor.residual_tolerance = 1e-3;  // below the floor (0.3 N): it runs until it stalls
  to_floor.stall_iterations = 10;
  largest_only.reaction_tolerance = HUGE_VAL;
  const Rest a = solve_from_start(yaml, op, tenths, plugins);
  const Rest floor = solve_from_start(yaml, op, to_floor, plugins);
  const Rest b = solve_from_start(yaml, op, largest_only, plugins);
  ASSERT_TRUE(a.report.converged) << a.report.message;
  EXPECT_GT(floor.report.iterations, a.report.iterations);
  EXPECT_NEAR(a.torque, floor.torque, 1e-6 * floor.torque);
  EXPECT_NEAR(a.hook_load, floor.hook_load, 1e-6 * floor.hook_load);
  EXPECT_GT(std::abs(b.torque - floor.torque), 1e-3 * floor.torque);  // what it guards against
}

// Progress (a long solve's line on stderr): with no interval one line per iteration, the
// iterations counting up and the last at the converged residual; with an interval longer
// than the solve, none.
TEST(MultibodyStaticNewton, ReportsItsProgressOncePerInterval) {
  Plugins plugins;
  const std::string yaml = file_text(std::string(TDSIM_TEST_DATA) + "/checks/s-well.yaml");
  std::vector<std::string> lines;
  StaticNewtonOptions every;
  every.progress = [&](const std::string& line) { lines.push_back(line); };
  every.progress_interval = 0.0;
  const Rest r = solve_from_start(yaml, 0, every, plugins);
  ASSERT_TRUE(r.report.converged) << r.report.message;
  ASSERT_GE(lines.size(), 2u);
  EXPECT_LE(lines.size(), static_cast<std::size_t>(r.report.iterations + 1));
  int last = -1;
  double residual = HUGE_VAL;
  for (const std::string& line : lines) {
    int it = -1;
    ASSERT_EQ(std::sscanf(line.c_str(), "static Newton: iteration %d, residual %lf N", &it, &residual), 2) << line;
    EXPECT_GT(it, last) << line;
    last = it;
  }
  EXPECT_EQ(last, r.report.iterations);
  EXPECT_LT(residual, every.residual_tolerance);

  lines.clear();
  StaticNewtonOptions seldom = every;
  seldom.progress_interval = 1e9;
  ASSERT_TRUE(solve_from_start(yaml, 0, seldom, plugins).report.converged);
  EXPECT_TRUE(lines.empty()) << lines.front();
}

}  // namespace
}  // namespace tdsim::multibody
