// consistent_update (the static Newton's step): to first order the plain step x + alpha dx,
// and with it the stiff elements (connections, wall contacts) see what the linearisation
// predicted of them, where the plain step loads them by its second-order arcs.
#include <gtest/gtest.h>
#include "aligned_vector.h"

#include <cmath>
#include <random>

#include "consistent_update.h"
#include "multibody_test_support.h"

namespace tdsim::multibody {
namespace {

using testing::Plugins;

// A building, turning well; the string in tension, pressed on the walls of the curves.
const char* kCase = R"(
name: consistent-update
well:
  survey:
    stations: [[0, 0, 0], [60, 20, 10], [120, 50, 40], [200, 70, 60]]
  hole:
    - {name: open hole, to_md: 200, diameter: 0.2159, friction: 0.3}
fluid: {density: 1200}
string:
  - {name: collars, length: 40, od: 0.1651, id: 0.0714, joint_length: 20}
  - {name: pipe, length: fill, od: 0.127, id: 0.1086, linear_mass: 31.2, tool_joint_od: 0.1651, joint_length: 10}
operations:
  - {name: trip out, type: trip_out, speed: "0.3 m/s"}
)";

struct Fixture {
  Plugins plugins;
  std::unique_ptr<testing::TestModel> t;
  AlignedVector x, dx;
  std::vector<WallContact> wall;
  Fixture() {
    ModelOptions opt;
    opt.beams_per_joint = 1;
    t = testing::make_model(kCase, opt, plugins);
    const MultibodyModel& m = t->model;
    x = m.initial_state;
    dx.assign(m.size(), 0.0);
    // Every node 0.1 mm into the wall (10 kN at 1e8 N/m), in a random direction.
    std::mt19937 gen(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (const ContactSite& c : m.contacts) {
      if (c.node != 1 || c.beam == 0) continue;
      const int o = m.offsets[c.beam];
      const V3<double> P{x[o], x[o + 1], x[o + 2]};
      double guess = c.md;
      const WellPoint wp = m.env.well->at(m.env.well->nearest_md(P, guess));
      const V3<double> d{u(gen), u(gen), u(gen)};
      const V3<double> t = wp.tangent;
      const V3<double> lateral = sub(d, scale(dot(d, t), t));
      const double r = 0.5 * 0.2159 - c.span.radius + 1e-4;
      for (int k = 0; k < 3; ++k) x[o + k] = wp.position[k] + r * lateral[k] / norm3(lateral);
    }
    // Node 2 of every beam back at the next node (less the connection's stress-free gap),
    // so that the connections are not torn apart.
    for (int b = 0; b + 1 < m.beam_count(); ++b) {
      const int o = m.offsets[b], on = m.offsets[b + 1];
      const M3<double> A = m.beams[b].orientation(x.data() + o);
      const V3<double> p2 = sub(V3<double>{x[on], x[on + 1], x[on + 2]}, mul(A, m.connections[b].d0));
      const V3<double> u = mul_t(A, sub(p2, V3<double>{x[o], x[o + 1], x[o + 2]}));
      x[o + 6] = u[0];
      x[o + 7] = u[1];
      x[o + 8] = u[2] - m.beams[b].length();
    }
    // A step that tilts and turns every frame by a few milliradians and moves every node
    // by 20 micrometres (no contact opens or closes): the rotations swing node 2 on arcs.
    for (int b = 0; b < m.beam_count(); ++b) {
      const int o = m.offsets[b];
      for (int k = 0; k < 12; ++k) {
        if (b == 0 && k < 6) continue;  // the held top
        const double amp = k < 3 ? 2e-5 : (k < 6 ? 5e-3 : (k < 9 ? 2e-5 : 1e-3));
        dx[o + k] = amp * u(gen);
      }
      // Node 2's elastic displacement turned back against the tilt, so that node 2 stays
      // where it is to first order (a tilt alone would swing it 5 cm into the wall).
      const FlexibleBeam& beam = m.beams[b];
      double qp[12], qm[12];
      const double h = 1e-6;
      for (int k = 0; k < 12; ++k) qp[k] = qm[k] = x[o + k];
      for (int k = 3; k < 6; ++k) {
        qp[k] += h * dx[o + k];
        qm[k] -= h * dx[o + k];
      }
      auto offset = [&](const double* q) {
        return mul(beam.orientation(q), V3<double>{q[6], q[7], q[8] + beam.length()});
      };
      const V3<double> swing = scale(0.5 / h, sub(offset(qp), offset(qm)));
      const V3<double> back = mul_t(beam.orientation(x.data() + o), swing);
      for (int k = 0; k < 3; ++k) dx[o + 6 + k] -= back[k];
    }
  }
};

double distance(const AlignedVector& a, const AlignedVector& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s);
}

TEST(MultibodyConsistentUpdate, IsThePlainStepToFirstOrder) {
  Fixture f;
  const MultibodyModel& m = f.t->model;
  SystemAssembly sys(m, 1);
  const AlignedVector zero(m.size(), 0.0);
  sys.evaluate(f.x.data(), zero.data(), zero.data(), false, 0.0, 0.0, 1.0);
  f.wall = wall_contacts(sys);
  ASSERT_GT(f.wall.size(), 3u);  // the test needs nodes on the wall
  AlignedVector out(m.size()), plain(m.size());
  double previous = 0.0;
  for (double alpha : {0.4, 0.2, 0.1, 0.05}) {
    consistent_update(m, f.wall, f.x, f.dx, alpha, out);
    for (int i = 0; i < m.size(); ++i) plain[i] = f.x[i] + alpha * f.dx[i];
    const double d = distance(out, plain);
    EXPECT_GT(d, 0.0);  // it does correct something
    // The difference is of second order: a quarter for each halving of alpha.
    if (previous > 0.0) {
      EXPECT_GT(previous / d, 3.5) << alpha;
      EXPECT_LT(previous / d, 4.5) << alpha;
    }
    previous = d;
  }
}

TEST(MultibodyConsistentUpdate, StiffElementsSeeOnlyTheLinearisedChange) {
  Fixture f;
  const MultibodyModel& m = f.t->model;
  const int n = m.size();
  SystemAssembly sys(m, 1);
  const AlignedVector zero(n, 0.0);
  sys.evaluate(f.x.data(), zero.data(), zero.data(), true, 0.0, 0.0, 1.0);  // K = dR/dx
  const AlignedVector r0 = sys.residual();
  f.wall = wall_contacts(sys);
  const Eigen::MatrixXd K = testing::dense_matrix(sys);
  const Eigen::VectorXd predicted =
      Eigen::Map<const Eigen::VectorXd>(r0.data(), n) + K * Eigen::Map<const Eigen::VectorXd>(f.dx.data(), n);
  auto error_of = [&](const AlignedVector& x1) {
    sys.evaluate(x1.data(), zero.data(), zero.data(), false, 0.0, 0.0, 1.0);
    return (Eigen::Map<const Eigen::VectorXd>(sys.residual().data(), n) - predicted).cwiseAbs().maxCoeff();
  };
  AlignedVector plain(n), corrected(n);
  for (int i = 0; i < n; ++i) plain[i] = f.x[i] + f.dx[i];
  consistent_update(m, f.wall, f.x, f.dx, 1.0, corrected);
  const double e_plain = error_of(plain), e_corrected = error_of(corrected);
  // The plain step's arcs load the connections and contacts by what no linear term
  // predicts; the corrected one leaves (much) less of that. Contacts that open or close
  // in the step keep some error either way. Measured: 1.16e6 N plain, 1.6e4 N corrected.
  EXPECT_GT(e_plain, 1e5);  // N: the arcs matter at these rotations
  EXPECT_LT(e_corrected, 0.1 * e_plain) << "plain " << e_plain << " N, corrected " << e_corrected << " N";
}

// The rotation of the connection below beam b, in node 2's coordinates, as the element
// sees it (rotation_vector_small(R2^T A_next)).
V3<double> connection_rotation(const MultibodyModel& m, const AlignedVector& x, int b) {
  const double* q = x.data() + m.offsets[b];
  const M3<double> r2 = mul(m.beams[b].orientation(q), cayley(V3<double>{q[9], q[10], q[11]}));
  return rotation_vector_small(mul_tn(r2, m.beams[b + 1].orientation(x.data() + m.offsets[b + 1])));
}

// Every frame spun by phi about its own axis, node 2's elastic coordinates turned back to
// first order: a twist of the whole string that leaves its shape where it is. Its exact
// form changes no strain (the sections are round); a linear change lengthens a bent
// connection's rotation vector, or a beam's node-2 offset and bending, by phi^2 / 2.
TEST(MultibodyConsistentUpdate, ASpinOfEveryFrameLeavesTheBendingAsItWas) {
  Fixture f;
  const MultibodyModel& m = f.t->model;
  const int n = m.size(), nb = m.beam_count();
  const double phi = 0.4;  // rad: the size of Newton's spins on a 20 km string
  AlignedVector spin(n, 0.0);
  for (int b = 0; b < nb; ++b) {
    const int o = m.offsets[b];
    spin[o + 5] = phi;
    spin[o + 6] = phi * f.x[o + 7];
    spin[o + 7] = -phi * f.x[o + 6];
    spin[o + 9] = phi * f.x[o + 10];
    spin[o + 10] = -phi * f.x[o + 9];
  }
  SystemAssembly sys(m, 1);
  AlignedVector turned(n), plain(n);
  consistent_update(m, {}, f.x, spin, 1.0, turned);
  for (int i = 0; i < n; ++i) plain[i] = f.x[i] + spin[i];
  double bent = 0.0, change = 0.0;
  for (int b = 0; b + 1 < nb; ++b) {
    const V3<double> v0 = connection_rotation(m, f.x, b);
    bent = std::max(bent, norm3(v0));
    change = std::max({change, std::abs(norm3(connection_rotation(m, turned, b)) - norm3(v0)),
                       std::abs(connection_rotation(m, turned, b)[2] - v0[2])});
  }
  ASSERT_GT(bent, 1e-4);  // rad: the connections are bent (the test needs it)
  EXPECT_LT(change, 1e-9 * bent) << "largest rotation " << bent << " rad";
  // The bit's node 2 (no connection below) keeps its bending in its frame's coordinates.
  const int o = m.offsets[nb - 1];
  const double w0 = std::hypot(f.x[o + 9], f.x[o + 10]), w1 = std::hypot(turned[o + 9], turned[o + 10]);
  EXPECT_NEAR(w1, w0, 1e-12 + 1e-9 * w0);
  // And so every beam's strain energy stays, to roundoff; the plain step's grows.
  const double e0 = sys.strain_energy(f.x.data());
  EXPECT_NEAR(sys.strain_energy(turned.data()), e0, 1e-8 * e0);
  EXPECT_GT(std::abs(sys.strain_energy(plain.data()) - e0), 1e-3 * e0);
}

}  // namespace
}  // namespace tdsim::multibody
