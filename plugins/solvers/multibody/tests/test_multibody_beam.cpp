// One flexible beam and short chains of beams against closed forms: energy conservation
// of a free beam, cantilever deflection, stretch and twist, natural frequencies
// (Euler-Bernoulli).
#include <gtest/gtest.h>
#include "aligned_vector.h"

#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/Eigenvalues>

#include "eigen_sparse_solver.h"
#include "multibody_test_support.h"

namespace tdsim::multibody {
namespace {

using testing::Plugins;

BeamSection soft_section() {
  BeamSection s;
  s.length = 2.0;
  s.EA = 1e4;
  s.GJ = 40.0;
  s.EI = 50.0;
  s.mass_per_length = 10.0;
  s.polar_inertia_per_length = 0.2;
  s.bending_inertia_per_length = 0.1;
  return s;
}

struct FreeBeam {
  FlexibleBeam beam;
  explicit FreeBeam(int normal_modes)
      : beam(std::make_shared<BeamModes>(soft_section(), normal_modes), identity3<double>(), 1.0, 0.0, 0.0) {}
  // Accelerations of the free, undamped, weightless beam.
  Eigen::VectorXd accel(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const {
    BeamInertia in;
    beam.inertia(q.data(), qd.data(), in);
    Eigen::VectorXd f = Eigen::VectorXd::Zero(q.size());
    beam.add_own_forces(q.data(), qd.data(), f.data());
    return in.mass.ldlt().solve(f - in.forces);
  }
  double energy(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const {
    BeamInertia in;
    beam.inertia(q.data(), qd.data(), in);
    return 0.5 * qd.dot(in.mass * qd) + beam.strain_energy(q.data());
  }
};

void random_state(int n, unsigned seed, Eigen::VectorXd& q, Eigen::VectorXd& qd) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  q.resize(n);
  qd.resize(n);
  for (int i = 0; i < n; ++i) {
    q[i] = i < 3 ? u(gen) : (i < 6 ? 0.4 * u(gen) : 0.02 * u(gen));
    qd[i] = i < 3 ? u(gen) : (i < 6 ? 2.0 * u(gen) : 0.1 * u(gen));
  }
  q[5] = 7.0;  // a spin far from zero
}

// Lagrange's equations conserve E = T + U exactly: q' . (M q'' + k) = 1/2 q' M' q' - U'.
// The frame rotation computed once per evaluation (A, G and their slopes by the angles)
// against the rotation matrices evaluated on dual numbers seeded on the angles.
TEST(MultibodyBeam, FrameRotationSlopesAreTheDerivativesByTheAngles) {
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const M3<double> a_ref = cardan_of(V3<double>{0.3, -0.7, 1.1});
  for (int trial = 0; trial < 20; ++trial) {
    const V3<double> ang{0.2 * u(gen), 0.2 * u(gen), 300.0 * u(gen)};  // small tilts, any spin
    const FrameRotation f = frame_rotation(a_ref, ang);
    const V3<Dual<3>> seeded{Dual<3>::variable(ang[0], 0), Dual<3>::variable(ang[1], 1), Dual<3>::variable(ang[2], 2)};
    const M3<Dual<3>> A = mul_ref(a_ref, cardan_of(seeded));
    const M3<Dual<3>> G = angular_velocity_matrix(seeded);
    const M3<Dual<3>> A2 = with_slopes(f.A, f.dA, seeded), G2 = with_slopes(f.G, f.dG, seeded);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        EXPECT_NEAR(f.A[i][j], A[i][j].v, 1e-15);
        EXPECT_NEAR(f.G[i][j], G[i][j].v, 1e-15);
        for (int k = 0; k < 3; ++k) {
          EXPECT_NEAR(f.dA[k][i][j], A[i][j].d[k], 1e-14) << trial << " dA/d" << k << " (" << i << "," << j << ")";
          EXPECT_NEAR(f.dG[k][i][j], G[i][j].d[k], 1e-14) << trial << " dG/d" << k << " (" << i << "," << j << ")";
          EXPECT_NEAR(A2[i][j].d[k], A[i][j].d[k], 1e-14);
          EXPECT_NEAR(G2[i][j].d[k], G[i][j].d[k], 1e-14);
        }
      }
  }
}

TEST(MultibodyBeam, PowerBalanceOfTheInertiaForces) {
  for (int nm : {0, 3}) {
    FreeBeam fb(nm);
    Eigen::VectorXd q, qd;
    random_state(fb.beam.size(), 11 + nm, q, qd);
    const Eigen::VectorXd qdd = fb.accel(q, qd);
    const double h = 1e-6;
    BeamInertia ip, im, in;
    const Eigen::VectorXd qp = q + h * qd, qm = q - h * qd;
    fb.beam.inertia(qp.data(), qd.data(), ip);
    fb.beam.inertia(qm.data(), qd.data(), im);
    fb.beam.inertia(q.data(), qd.data(), in);
    const Eigen::MatrixXd mdot = (ip.mass - im.mass) / (2 * h);
    const Eigen::VectorXd wd = qd.tail(fb.beam.mode_count());
    const double kinetic_rate = qd.dot(in.mass * qdd) + 0.5 * qd.dot(mdot * qd);
    // U' = dU/dw . w' with dU/dw = -(elastic forces at rest).
    const Eigen::VectorXd at_rest = Eigen::VectorXd::Zero(q.size());
    Eigen::VectorXd f = Eigen::VectorXd::Zero(q.size());
    fb.beam.add_own_forces(q.data(), at_rest.data(), f.data());
    const double strain_rate = -f.tail(fb.beam.mode_count()).dot(wd);
    EXPECT_NEAR(kinetic_rate + strain_rate, 0.0, 1e-7 * (std::abs(kinetic_rate) + std::abs(strain_rate)))
        << "normal modes " << nm;
    EXPECT_GT(std::abs(kinetic_rate), 1e-3);
  }
}

// The static solver's pseudo-transient term needs the mass matrix of a motionless beam:
// the mass-only evaluation must be the full one's at qd = 0 (whose velocity forces vanish)
// to rounding,
// and the mass matrix must not depend on qd at all.
TEST(MultibodyBeam, MotionlessInertiaIsTheInertiaAtRest) {
  for (int nm : {0, 3}) {
    FreeBeam fb(nm);
    Eigen::VectorXd q, qd;
    random_state(fb.beam.size(), 23 + nm, q, qd);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q.size());
    BeamInertia moving, resting, motionless;
    fb.beam.inertia(q.data(), qd.data(), moving);
    fb.beam.inertia(q.data(), zero.data(), resting);
    fb.beam.motionless_inertia(q.data(), fb.beam.frame(q.data()), motionless);
    // (the two are compiled apart: the compiler may contract other products into FMAs)
    const double scale = resting.mass.cwiseAbs().maxCoeff();
    EXPECT_LE((motionless.mass - resting.mass).cwiseAbs().maxCoeff(), 1e-14 * scale) << "normal modes " << nm;
    EXPECT_EQ((moving.mass - resting.mass).cwiseAbs().maxCoeff(), 0.0) << "normal modes " << nm;
    EXPECT_EQ(resting.forces.cwiseAbs().maxCoeff(), 0.0) << "normal modes " << nm;
    EXPECT_EQ(motionless.forces.size(), q.size());
    EXPECT_EQ(motionless.forces.cwiseAbs().maxCoeff(), 0.0);
    EXPECT_GT(moving.forces.cwiseAbs().maxCoeff(), 1e-3);  // (the state does move)
  }
}

// An undamped free beam tumbling, spinning and vibrating keeps its energy (classical
// fourth-order Runge-Kutta on the model's own equations, small step: the drift left is
// the integrator's, O(h^4)).
TEST(MultibodyBeam, FreeBeamConservesEnergy) {
  FreeBeam fb(2);
  Eigen::VectorXd q, qd;
  random_state(fb.beam.size(), 3, q, qd);
  const double e0 = fb.energy(q, qd);
  const double h = 2e-4;
  double emax = 0.0;
  for (int step = 0; step < 5000; ++step) {  // 1 s: many elastic periods
    const Eigen::VectorXd k1v = qd, k1a = fb.accel(q, qd);
    const Eigen::VectorXd k2v = qd + 0.5 * h * k1a, k2a = fb.accel(q + 0.5 * h * k1v, k2v);
    const Eigen::VectorXd k3v = qd + 0.5 * h * k2a, k3a = fb.accel(q + 0.5 * h * k2v, k3v);
    const Eigen::VectorXd k4v = qd + h * k3a, k4a = fb.accel(q + h * k3v, k4v);
    q += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    qd += h / 6 * (k1a + 2 * k2a + 2 * k3a + k4a);
    emax = std::max(emax, std::abs(fb.energy(q, qd) - e0));
  }
  EXPECT_LT(emax, 1e-7 * e0);
  EXPECT_GT(fb.beam.strain_energy(q.data()), 1e-6 * e0);  // the elastic modes are in play
}

// A string of beams hanging in a wide vertical hole, weightless (fluid as dense as steel).
std::string weightless_case(double length, double joint) {
  return "name: chain\nwell:\n  survey:\n    stations: [[0, 0, 0], [" + std::to_string(length + 10) +
         ", 0, 0]]\n  hole:\n    - {name: wide, to_md: " + std::to_string(length + 10) +
         ", diameter: 3.0, friction: 0.2}\nfluid: {density: 7850}\nstring:\n  - {name: pipe, length: fill, od: 0.127, "
         "id: 0.1086, joint_length: " +
         std::to_string(joint) +
         "}\noperations:\n  - {name: t, type: trip_out, speed: 0.3, bit_depth: " + std::to_string(length) + "}\n";
}

// Static equilibrium by Newton on the stiffness matrix (the loads are small: linear).
AlignedVector static_solution(const MultibodyModel& m) {
  SystemAssembly sys(m, 1);
  auto solver = make_eigen_sparse_solver();
  solver->analyze(sys.size(), sys.col_ptr().data(), sys.row_index().data());
  AlignedVector x = m.initial_state, zero(m.size(), 0.0);
  for (int it = 0; it < 30; ++it) {
    sys.evaluate(x.data(), zero.data(), zero.data(), true, 0.0, 0.0, 1.0);
    AlignedVector dx(sys.residual().size());
    for (std::size_t i = 0; i < dx.size(); ++i) dx[i] = -sys.residual()[i];
    EXPECT_TRUE(solver->factor(sys.values().data()));
    solver->solve(dx.data());
    double dmax = 0.0;
    for (std::size_t i = 0; i < dx.size(); ++i) {
      x[i] += dx[i];
      dmax = std::max(dmax, std::abs(dx[i]));
    }
    if (dmax < 1e-13) break;
  }
  return x;
}

struct Pipe {
  double EA, EI, GJ, mu, j;
};
Pipe pipe_properties() {
  const double ro = 0.0635, ri = 0.0543, A = std::numbers::pi * (ro * ro - ri * ri);
  const double I = std::numbers::pi / 4 * (std::pow(ro, 4) - std::pow(ri, 4));
  const double E = 2.07e11, G = E / 2.6;
  return {E * A, E * I, G * 2 * I, 7850 * A, 7850 * A * 0.5 * (ro * ro + ri * ri)};
}

TEST(MultibodyBeam, CantileverChainDeflectsStretchesAndTwistsAsClosedForms) {
  Plugins plugins;
  ModelOptions opt;
  opt.beams_per_joint = 1;
  const double L = 20.0;
  auto t = testing::make_model(weightless_case(L, 2.0), opt, plugins);
  MultibodyModel& m = t->model;
  ASSERT_EQ(m.beam_count(), 10);
  const Pipe p = pipe_properties();
  const int last = m.beam_count() - 1, o = m.offsets[last];
  // Lateral end load: tip deflection P L^3 / (3 EI).
  const double P = 10.0;
  m.bit_force = {P, 0.0, 0.0};
  AlignedVector x = static_solution(m);
  const double tip = m.beams[last].node2(x.data() + o)[0];
  const double expected = P * L * L * L / (3 * p.EI);
  EXPECT_NEAR(tip, expected, 0.01 * expected) << "tip " << tip << " closed form " << expected;
  // Axial end load: stretch F L / (EA), exact with the connection compliance accounted for.
  const double F = 1e4;
  m.bit_force = {0.0, 0.0, F};
  x = static_solution(m);
  const double stretch = m.beams[last].node2(x.data() + o)[2] - L;
  EXPECT_NEAR(stretch, F * L / p.EA, 1e-6 * F * L / p.EA);
  // End torque: twist M L / (GJ).
  const double M = 100.0;
  m.bit_force = {0.0, 0.0, 0.0};
  m.bit_moment = {0.0, 0.0, M};
  x = static_solution(m);
  const double twist = x[o + 5] + x[o + 11];
  EXPECT_NEAR(twist, M * L / p.GJ, 1e-4 * M * L / p.GJ);
}

// Lowest natural frequency of each kind (by where the kinetic energy of the mode is).
struct Frequencies {
  double axial = 0, torsion = 0, bending = 0;
};
Frequencies lowest_frequencies(const MultibodyModel& m) {
  SystemAssembly sys(m, 1);
  AlignedVector x = m.initial_state, zero(m.size(), 0.0);
  sys.evaluate(x.data(), zero.data(), zero.data(), true, 0.0, 0.0, 1.0);
  const Eigen::MatrixXd K = testing::dense_matrix(sys);
  sys.evaluate(x.data(), zero.data(), zero.data(), true, 1.0, 0.0, 0.0);
  const Eigen::MatrixXd M = testing::dense_matrix(sys);
  const int n = m.size() - 6;  // without the held frame
  const Eigen::MatrixXd Kf = K.bottomRightCorner(n, n), Mf = M.bottomRightCorner(n, n);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (Kf + Kf.transpose()),
                                                                0.5 * (Mf + Mf.transpose()));
  Frequencies f;
  for (int k = 0; k < n; ++k) {
    const Eigen::VectorXd phi = eig.eigenvectors().col(k);
    const Eigen::VectorXd mphi = Mf * phi;
    double e[3] = {0, 0, 0};  // axial, torsion, bending
    for (int i = 0; i < n; ++i) {
      const int g = i + 6;
      int beam = 0;
      while (m.offsets[beam + 1] <= g) ++beam;
      const int l = g - m.offsets[beam];
      const int kind = (l == 2 || l == 8) ? 0 : (l == 5 || l == 11) ? 1 : 2;
      e[kind] += phi[i] * mphi[i];
    }
    const int kind = static_cast<int>(std::max_element(e, e + 3) - e);
    const double w = std::sqrt(std::max(0.0, eig.eigenvalues()[k]));
    double& slot = kind == 0 ? f.axial : kind == 1 ? f.torsion : f.bending;
    if (slot == 0) slot = w;
  }
  return f;
}

TEST(MultibodyBeam, ChainNaturalFrequenciesMatchEulerBernoulli) {
  Plugins plugins;
  ModelOptions opt;
  opt.beams_per_joint = 1;
  const double L = 20.0;
  auto t = testing::make_model(weightless_case(L, 1.0), opt, plugins);  // 20 beams
  const Pipe p = pipe_properties();
  const Frequencies f = lowest_frequencies(t->model);
  const double axial = 0.5 * std::numbers::pi / L * std::sqrt(p.EA / p.mu);
  const double torsion = 0.5 * std::numbers::pi / L * std::sqrt(p.GJ / p.j);
  const double bending = 1.8751040687 * 1.8751040687 / (L * L) * std::sqrt(p.EI / p.mu);
  EXPECT_NEAR(f.axial, axial, 0.005 * axial);
  EXPECT_NEAR(f.torsion, torsion, 0.005 * torsion);
  EXPECT_NEAR(f.bending, bending, 0.01 * bending);
}

TEST(MultibodyBeam, NormalModesConvergeTheBendingFrequencyOfOneBeam) {
  Plugins plugins;
  const double L = 20.0;
  const Pipe p = pipe_properties();
  const double bending = 1.8751040687 * 1.8751040687 / (L * L) * std::sqrt(p.EI / p.mu);
  double err_cb = 0, err_nm = 0;
  for (int nm : {0, 4}) {
    ModelOptions opt;
    opt.beams_per_joint = 1;
    opt.max_beam_length = 2.0 * L;  // one beam whatever its length
    opt.normal_modes = nm;
    auto t = testing::make_model(weightless_case(L, L), opt, plugins);  // one beam
    ASSERT_EQ(t->model.beam_count(), 1);
    const double e = std::abs(lowest_frequencies(t->model).bending - bending) / bending;
    (nm == 0 ? err_cb : err_nm) = e;
  }
  EXPECT_LT(err_cb, 0.01);  // the cubic constraint modes alone: Rayleigh-Ritz, 0.5 % high
  EXPECT_LT(err_nm, 1e-4);  // with 4 fixed-interface modes: converged
  EXPECT_LT(err_nm, err_cb);
}

}  // namespace
}  // namespace tdsim::multibody
