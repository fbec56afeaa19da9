#include "consistent_update.h"

namespace tdsim::multibody {

namespace {
// Node 2 of a beam relative to its frame origin, global: A(angles) (w[0..2] + L e_z).
V3<double> node2_offset(const FlexibleBeam& beam, const double* q) {
  return mul(beam.orientation(q), V3<double>{q[6], q[7], q[8] + beam.length()});
}
}  // namespace

void consistent_update(const MultibodyModel& m, const std::vector<double>& x, const std::vector<double>& dx,
                       double alpha, std::vector<double>& out) {
  const int n = static_cast<int>(x.size());
  for (int i = 0; i < n; ++i) out[i] = x[i] + alpha * dx[i];
  // The linear change of the offset by central differences: the error h^2 |d theta|^2 is
  // far below the step's own second order.
  const double h = 1e-4;
  for (int b = 0; b < m.beam_count(); ++b) {
    const FlexibleBeam& beam = m.beams[b];
    const int o = m.offsets[b];
    double qp[12], qm[12];  // every beam has at least the 12 coordinates r, angles, w[0..5]
    for (int k = 0; k < 12; ++k) {
      qp[k] = x[o + k] + h * dx[o + k];
      qm[k] = x[o + k] - h * dx[o + k];
    }
    const V3<double> rate = scale(0.5 / h, sub(node2_offset(beam, qp), node2_offset(beam, qm)));
    const V3<double> target = add(node2_offset(beam, x.data() + o), scale(alpha, rate));
    double* q = out.data() + o;
    const V3<double> u = mul_t(beam.orientation(q), target);
    q[6] = u[0];
    q[7] = u[1];
    q[8] = u[2] - beam.length();
  }
}

}  // namespace tdsim::multibody
