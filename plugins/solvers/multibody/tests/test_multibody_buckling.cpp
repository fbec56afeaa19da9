// Buckling and post-buckling of the multibody engine against theory, on small cases of
// straight holes without friction with a uniform compression F (WOB at the bit, the top
// held): straight below Dawson-Paslay's F_s = 2 sqrt(EI w sin(inc) / r_c), snaking without
// full turns between F_s and the helical limit F_h = 2 sqrt(2) sqrt(...) (Chen-Cheatham),
// a helix above it with Lubinski's pitch pi sqrt(8 EI / F) and Mitchell's mean contact
// force r_c F^2 / (4 EI), and the onset of instability found by a load sweep. The limits
// are computed here from their closed forms (the engine does not use them).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "multibody_test_support.h"

namespace tdsim::multibody {
namespace {

using testing::Plugins;

constexpr double kHole = 0.2159, kOd = 0.127;

// A straight hole at inclination inc (deg) of length L, pushed with wob (N), friction mu.
// The string: drill pipe with 20 m of collars at the bit. The model's bit is a free end
// (its node rolls on the wall like any other), and a free end under a dead compressive
// force buckles by itself below F_s: the end mode of a beam on an elastic foundation
// (measured on the pipe alone, 120 m horizontal: at 150 kN with 2.35 m beams, about 100 kN
// with 1 m beams, against F_s = 171 kN). The collars (six times the pipe's EI, their own
// F_s above 1 MN) hold that end, so the pipe above them buckles as the theory's string.
std::string straight_case(double inclination, double length, double wob, double mu = 0.0) {
  return "name: straight push\n"
         "well:\n"
         "  survey:\n"
         "    stations: [[0, " +
         std::to_string(inclination) + ", 0], [" + std::to_string(length) + ", " + std::to_string(inclination) +
         ", 0]]\n"
         "  hole:\n"
         "    - {name: open hole, to_md: " +
         std::to_string(length) + ", diameter: " + std::to_string(kHole) + ", friction: " + std::to_string(mu) +
         "}\n"
         "fluid: {density: 1100}\n"
         "string:\n"
         "  - {name: collars, length: 20, od: 0.1651, id: 0.0714}\n"
         "  - {name: drill pipe, length: fill, od: 0.127, id: 0.1086, linear_mass: 31.2, joint_length: 9.4}\n"
         "operations:\n"
         "  - {name: push, type: slide_drilling, wob: " +
         std::to_string(wob) + ", rop: \"10 m/h\"}\n";
}

struct Pipe {
  double EI = 0.0, w = 0.0, rc = 0.0;
  double collar_weight = 0.0;  // N/m
  double sinusoidal(double inclination_deg) const {
    return 2.0 * std::sqrt(EI * w * std::sin(inclination_deg * std::numbers::pi / 180.0) / rc);
  }
  double helical(double inclination_deg) const { return std::sqrt(2.0) * sinusoidal(inclination_deg); }
};

Pipe pipe_of(const std::string& yaml) {
  const Case c = testing::case_from_yaml(yaml);
  const StringLayout layout = lay_string(c, c.well.last_md());
  const LaidComponent& p = layout.components.front();  // the pipe (from the surface down)
  return {p.EI(), p.buoyed_weight, 0.5 * (kHole - kOd), layout.components.back().buoyed_weight};
}

RunOptions options(Algorithm algorithm, double max_beam_length = 10.0) {
  RunOptions o;
  o.algorithm = algorithm;
  o.model.beams_per_joint = 4;
  o.model.max_beam_length = max_beam_length;
  return o;
}

EngineResult run(const std::string& yaml, const RunOptions& o) {
  static Plugins plugins;
  const Case c = testing::case_from_yaml(yaml);
  return run_operation(c, c.operations[0], plugins.context(1), o);
}

std::size_t column(const EngineResult& r, const std::string& name) {
  const auto& cols = r.profile.extra_columns;
  const auto it = std::find(cols.begin(), cols.end(), name);
  EXPECT_NE(it, cols.end()) << name;
  return static_cast<std::size_t>(it - cols.begin());
}

// The lateral angles (deg) of the profile points with md in [from, to].
std::vector<const ProfilePoint*> between(const EngineResult& r, double from, double to) {
  std::vector<const ProfilePoint*> out;
  for (const ProfilePoint& p : r.profile.points)
    if (p.md >= from && p.md <= to) out.push_back(&p);
  return out;
}

int count_state(const std::vector<const ProfilePoint*>& points, BucklingState s) {
  return static_cast<int>(
      std::count_if(points.begin(), points.end(), [&](const ProfilePoint* p) { return p->buckling == s; }));
}

TEST(MultibodyBuckling, BelowTheSinusoidalLimitTheStringStaysStraight) {
  const Pipe pipe = pipe_of(straight_case(90, 120, 1e5));
  const double F = 0.8 * pipe.sinusoidal(90);
  const EngineResult r = run(straight_case(90, 120, F), options(Algorithm::ThreeStep));
  ASSERT_TRUE(r.converged) << r.message;
  ASSERT_TRUE(r.stability.computed) << r.message;
  EXPECT_GT(r.stability.lowest_eigenvalue, 0.0);
  EXPECT_EQ(r.stability.perturbations, 0);
  EXPECT_TRUE(r.buckled_intervals.empty());
  const std::size_t angle = column(r, "lateral_angle_deg");
  for (const ProfilePoint* p : between(r, 10, 90)) {
    EXPECT_LT(std::abs(p->extra[angle]), 1.0) << p->md;
    EXPECT_EQ(p->buckling, BucklingState::None) << p->md;
  }
  EXPECT_FALSE(r.lockup);
}

TEST(MultibodyBuckling, BetweenTheLimitsTheStringSnakesWithoutTurning) {
  const Pipe pipe = pipe_of(straight_case(90, 120, 1e5));
  const double F = 0.5 * (pipe.sinusoidal(90) + pipe.helical(90));  // 1.21 F_s
  const EngineResult r = run(straight_case(90, 120, F), options(Algorithm::ThreeStep));
  ASSERT_TRUE(r.converged) << r.message;
  // The straight string was unstable: perturbed once (at least), stable at the end.
  EXPECT_GE(r.stability.perturbations, 1) << r.message;
  EXPECT_GT(r.stability.lowest_eigenvalue, 0.0) << r.message;
  const std::size_t angle = column(r, "lateral_angle_deg");
  const auto mid = between(r, 15, 85);
  double lo = 1e9, hi = -1e9;
  for (const ProfilePoint* p : mid) {
    lo = std::min(lo, p->extra[angle]);
    hi = std::max(hi, p->extra[angle]);
  }
  EXPECT_GT(hi, 10.0);  // off the low side, both ways
  EXPECT_LT(lo, -10.0);
  EXPECT_LT(hi, 90.0);  // never over the top: no turns
  EXPECT_GT(lo, -90.0);
  EXPECT_EQ(count_state(mid, BucklingState::Helical), 0);
  EXPECT_GT(count_state(mid, BucklingState::Sinusoidal), static_cast<int>(mid.size()) * 3 / 4);
  ASSERT_FALSE(r.buckled_intervals.empty());
  EXPECT_EQ(r.buckled_intervals[0].state, BucklingState::Sinusoidal);
}

TEST(MultibodyBuckling, AboveTheHelicalLimitAHelixWithLubinskisPitchAndMitchellsContactForce) {
  const Pipe pipe = pipe_of(straight_case(90, 140, 1e5));
  const double F = 350e3;  // 1.45 F_h
  ASSERT_GT(F, 1.4 * pipe.helical(90));
  // Beams of 1 m: about 17 per pitch.
  const EngineResult r = run(straight_case(90, 140, F), options(Algorithm::ThreeStep, 1.0));
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_GE(r.stability.perturbations, 1);
  const double pitch = std::numbers::pi * std::sqrt(8.0 * pipe.EI / F);  // Lubinski
  const double mitchell = pipe.rc * F * F / (4.0 * pipe.EI);             // N/m
  const std::size_t angle = column(r, "lateral_angle_deg");
  const auto mid = between(r, 20, 100);
  // Pitch from the angle's mean rate of turn over the middle (full turns, any hand).
  double turned = 0.0, side = 0.0;
  for (std::size_t k = 0; k + 1 < mid.size(); ++k) turned += std::abs(mid[k + 1]->extra[angle] - mid[k]->extra[angle]);
  for (const ProfilePoint* p : mid) side += p->side_force / static_cast<double>(mid.size());
  const double measured_pitch = (mid.back()->md - mid.front()->md) * 360.0 / turned;
  EXPECT_NEAR(measured_pitch, pitch, 0.15 * pitch) << "pitch " << measured_pitch << " m, Lubinski " << pitch;
  EXPECT_NEAR(side, mitchell, 0.15 * mitchell) << "contact " << side << " N/m, Mitchell " << mitchell;
  std::printf("pitch %.4g m (Lubinski %.4g m), contact %.4g N/m (Mitchell %.4g N/m)\n", measured_pitch, pitch, side,
              mitchell);
  EXPECT_GT(count_state(mid, BucklingState::Helical), static_cast<int>(mid.size()) * 3 / 4);
  // The summary's helical interval carries the pitch too.
  const auto helix = std::find_if(r.buckled_intervals.begin(), r.buckled_intervals.end(),
                                  [](const BuckledInterval& b) { return b.state == BucklingState::Helical; });
  ASSERT_NE(helix, r.buckled_intervals.end());
  EXPECT_GT(helix->turns, 3.0);
  EXPECT_NEAR(helix->pitch, pitch, 0.15 * pitch);
}

// The lowest eigenvalue of the straight equilibrium (no perturbation) changes sign at the
// onset; found by bisection on F with static-newton (the straight string is its solution).
double onset_of_instability(double inclination, double length, double lo, double hi) {
  RunOptions o = options(Algorithm::StaticNewton);
  o.stability.max_perturbations = 0;
  auto unstable = [&](double F) {
    const EngineResult r = run(straight_case(inclination, length, F), o);
    EXPECT_TRUE(r.stability.computed) << r.message;
    return r.stability.lowest_eigenvalue < 0.0;
  };
  EXPECT_FALSE(unstable(lo));
  EXPECT_TRUE(unstable(hi));
  for (int k = 0; k < 7; ++k) {
    const double mid = 0.5 * (lo + hi);
    (unstable(mid) ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(MultibodyBuckling, LoadSweepFindsTheOnsetAtDawsonPaslayHorizontal) {
  const Pipe pipe = pipe_of(straight_case(90, 120, 1e5));
  const double fs = pipe.sinusoidal(90);
  const double onset = onset_of_instability(90, 120, 0.5 * fs, 1.5 * fs);
  EXPECT_NEAR(onset, fs, 0.15 * fs) << "onset " << onset << " N, Dawson-Paslay " << fs;
  std::printf("onset horizontal %.4g N, Dawson-Paslay %.4g N\n", onset, fs);
}

TEST(MultibodyBuckling, LoadSweepFindsTheOnsetAtDawsonPaslayInclined) {
  // 45 degrees: the weight's axial part takes w cos(45) per metre off the compression going
  // up (the collars' too): F here is the compression at the middle of the pipe.
  const Pipe pipe = pipe_of(straight_case(45, 80, 1e5));
  const double fs = pipe.sinusoidal(45), c45 = std::cos(std::numbers::pi / 4.0);
  const double drop = pipe.collar_weight * c45 * 20.0 + pipe.w * c45 * 30.0;
  const double onset = onset_of_instability(45, 80, 0.5 * fs + drop, 1.6 * fs + drop) - drop;
  EXPECT_NEAR(onset, fs, 0.15 * fs) << "onset " << onset << " N, Dawson-Paslay " << fs;
  std::printf("onset 45 deg %.4g N, Dawson-Paslay %.4g N\n", onset, fs);
}

TEST(MultibodyBuckling, InclinedAboveTheHelicalLimitWinds) {
  const Pipe pipe = pipe_of(straight_case(45, 100, 1e5));
  const double F = 1.5 * pipe.helical(45);
  const EngineResult r = run(straight_case(45, 100, F), options(Algorithm::ThreeStep, 1.0));
  ASSERT_TRUE(r.converged) << r.message;
  const auto mid = between(r, 15, 65);
  const std::size_t angle = column(r, "lateral_angle_deg");
  double turned = 0.0;
  for (std::size_t k = 0; k + 1 < mid.size(); ++k) turned += std::abs(mid[k + 1]->extra[angle] - mid[k]->extra[angle]);
  EXPECT_GT(turned, 360.0);
  EXPECT_GT(count_state(mid, BucklingState::Helical), static_cast<int>(mid.size()) / 2);
}

// Where the string buckles the direct static solve must get there too: from the
// perturbed straight string through the descent solve, to the three-step's hook load
// within the 0.5 % (with friction: the hook load carries the buckled string's
// extra drag). A buckled string with friction has more than one stable equilibrium (the
// helices' hands and turns), and the two ways to rest may end on different ones: with
// friction 0.2 on this string 0.46 % apart, at 0.1 (here) 0.3 %; on horizontal-buckling
// (test_multibody_long) 0.03 %.
TEST(MultibodyBuckling, StaticNewtonAgreesWithThreeStepOnABuckledString) {
  const double mu = 0.1;
  const std::string yaml = straight_case(90, 120, 350e3, mu);
  RunOptions integrated = options(Algorithm::ThreeStep);  // the paper's way to rest, not Newton's
  integrated.equilibrium = Equilibrium::Integration;
  const EngineResult three = run(yaml, integrated);
  const EngineResult direct = run(yaml, options(Algorithm::StaticNewton));
  ASSERT_TRUE(three.converged) << three.message;
  ASSERT_TRUE(direct.converged) << direct.message;
  EXPECT_GE(direct.stability.perturbations, 1);
  EXPECT_GT(direct.stability.lowest_eigenvalue, 0.0);
  // Buckled: the friction of the helix's contact force (Mitchell's, along the pipe) on top
  // of the weight's; at least a third of it.
  const Pipe pipe = pipe_of(yaml);
  const double weight_drag = mu * (pipe.w * 100.0 + pipe.collar_weight * 20.0);
  const double helix_drag = mu * pipe.rc * 350e3 * 350e3 / (4.0 * pipe.EI) * 100.0;
  EXPECT_LT(three.hook_load, -350e3 - weight_drag - helix_drag / 3.0);
  std::printf("hook load three-step %.6g N, static-newton %.6g N\n", three.hook_load, direct.hook_load);
  EXPECT_NEAR(direct.hook_load, three.hook_load, 0.005 * std::abs(three.hook_load));
  EXPECT_NEAR(direct.surface_torque, three.surface_torque, 0.005 * std::abs(three.surface_torque) + 5.0);
}

}  // namespace
}  // namespace tdsim::multibody
