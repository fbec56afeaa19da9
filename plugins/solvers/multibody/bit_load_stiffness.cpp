#include "bit_load_stiffness.h"

#include "dual.h"
#include "spatial_math.h"

namespace tdsim::multibody {

Eigen::MatrixXd bit_load_stiffness(const MultibodyModel& m, const double* q) {
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(12, 12);
  const V3<double>& F = m.bit_force;
  const V3<double>& M = m.bit_moment;
  if (dot(F, F) == 0.0 && dot(M, M) == 0.0) return k;
  const FlexibleBeam& beam = m.beams.back();
  using D = Dual<12>;
  D x[12];
  for (int i = 0; i < 12; ++i) x[i] = D::variable(q[i], i);
  const V3<D> angles{x[3], x[4], x[5]};
  const FrameRotation frame = beam.frame(q);
  const M3<D> A = with_slopes(frame.A, frame.dA, angles);
  const M3<D> G = with_slopes(frame.G, frame.dG, angles);
  const V3<D> Fb = mul_t(A, lift<D>(F)), Mb = mul_t(A, lift<D>(M));
  const V3<D> u2{x[6], x[7], x[8] + beam.length()};
  const V3<D> q_angles = mul_t(G, add(cross(u2, Fb), Mb));
  // Q_r = F is constant: its rows stay zero.
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 12; ++j) {
      k(3 + i, j) = -q_angles[i].d[j];
      k(6 + i, j) = -Fb[i].d[j];
      k(9 + i, j) = -Mb[i].d[j];
    }
  return k;
}

}  // namespace tdsim::multibody
