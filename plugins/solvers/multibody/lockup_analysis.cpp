#include "lockup_analysis.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tdsim::multibody {

namespace {

// Axial compression at every node from the top (top: the held top's reaction along its
// axis; connections: minus their axial force; the bit: not read, 0).
std::vector<double> node_compression(const SystemAssembly& sys) {
  const MultibodyModel& m = sys.model();
  const int nb = m.beam_count();
  std::vector<double> c(nb + 1, 0.0);
  const auto& R = sys.top_reaction();
  c[0] = R[0] * m.top_axis[0] + R[1] * m.top_axis[1] + R[2] * m.top_axis[2];
  for (int j = 0; j + 1 < nb; ++j) c[j + 1] = -sys.connection_loads()[j].force[2];
  return c;
}

// The generalised force of a force F (global) at node 2 of a beam with coordinates q.
void node2_generalized(const FlexibleBeam& beam, const double* q, const V3<double>& F, double* out) {
  const FrameRotation frame = beam.frame(q);
  const V3<double> Fb = mul_t(frame.A, F);
  const V3<double> u2{q[6], q[7], q[8] + beam.length()};
  const V3<double> qth = mul_t(frame.G, cross(u2, Fb));
  for (int i = 0; i < 3; ++i) {
    out[i] = F[i];
    out[3 + i] = qth[i];
    out[6 + i] = Fb[i];
  }
}

}  // namespace

LockupAnalysis lockup_from_transfer(const std::vector<double>& transfer, const AlignedVector& md, double limit) {
  LockupAnalysis out;
  out.transfer = transfer;
  if (transfer.empty() || !std::all_of(transfer.begin(), transfer.end(), [](double t) { return std::isfinite(t); })) {
    out.message = "lock-up: the WOB transfer is not finite (a numerical failure, not a lock-up)";
    return out;
  }
  out.computed = true;
  out.top_transfer = transfer.front();
  // Whether the surface can still push the bit is the top's transfer; where along the
  // string it stops, the first node going up from the bit past the limit (or, past a
  // fold, the first whose transfer has turned negative). A node's own transfer can dip
  // below zero where the friction of a curve shifts with the load (erd-10km: near the
  // bit) while the string as a whole pushes fine: only the top decides.
  const bool fold = out.top_transfer < 0.0;
  out.locked = fold || out.top_transfer > limit;
  if (out.locked)
    for (std::size_t k = transfer.size(); k-- > 0;)
      if (fold ? transfer[k] < 0.0 : transfer[k] > limit) {
        out.md = md[k];
        break;
      }
  char buf[200];
  if (fold)
    std::snprintf(buf, sizeof buf,
                  "past the fold of the load path: the compression at the top would fall by %.3g N per N more WOB",
                  -out.top_transfer);
  else
    std::snprintf(buf, sizeof buf, "the compression at the top grows %.3g times as fast as the WOB", out.top_transfer);
  out.message = buf;
  return out;
}

LockupAnalysis analyse_lockup(SystemAssembly& sys, LinearSolver& solver, const AlignedVector& x, double limit) {
  const MultibodyModel& m = sys.model();
  const int n = sys.size(), nb = m.beam_count();
  const AlignedVector zero(n, 0.0);
  sys.evaluate(x.data(), zero.data(), zero.data(), true, 0.0, 0.0, 1.0);
  // dQ / dWOB: the bit force is -WOB t at node 2 of the last beam.
  AlignedVector dx(n, 0.0);
  const int o = m.offsets[nb - 1];
  const double bit_tension_norm = norm3(m.bit_force);
  const V3<double> t = bit_tension_norm > 0.0 ? scale(-1.0 / bit_tension_norm, m.bit_force)
                                              : V3<double>(m.env.well->at(m.node_md[nb]).tangent);
  node2_generalized(m.beams[nb - 1], x.data() + o, scale(-1.0, t), dx.data() + o);
  if (nb == 1)
    for (int k = 0; k < 6; ++k) dx[k] = 0.0;  // (the held frame)
  LockupAnalysis fail;
  if (!solver.factor(sys.values().data()) || !solver.solve(dx.data())) {
    fail.message = "lock-up: the tangent stiffness could not be solved (" + solver.last_error() + ")";
    return fail;
  }
  double largest = 0.0;
  for (double d : dx) largest = std::max(largest, std::abs(d));
  if (!std::isfinite(largest)) {
    fail.message = "lock-up: the WOB transfer is not finite (a numerical failure, not a lock-up)";
    return fail;
  }
  if (!(largest > 0.0)) return lockup_from_transfer(std::vector<double>(nb + 1, 1.0), m.node_md, limit);
  // Central differences along dx, by a step that moves no coordinate more than 1e-6 (m).
  const double h = 1e-6 / largest;
  AlignedVector xp(n), xm(n);
  for (int i = 0; i < n; ++i) {
    xp[i] = x[i] + h * dx[i];
    xm[i] = x[i] - h * dx[i];
  }
  sys.evaluate(xp.data(), zero.data(), zero.data(), false, 0.0, 0.0, 1.0);
  const std::vector<double> cp = node_compression(sys);
  sys.evaluate(xm.data(), zero.data(), zero.data(), false, 0.0, 0.0, 1.0);
  const std::vector<double> cm = node_compression(sys);
  sys.evaluate(x.data(), zero.data(), zero.data(), false, 0.0, 0.0, 1.0);  // back to x
  std::vector<double> transfer(nb + 1, 1.0);
  for (int k = 0; k < nb; ++k) transfer[k] = (cp[k] - cm[k]) / (2.0 * h);
  return lockup_from_transfer(transfer, m.node_md, limit);
}

}  // namespace tdsim::multibody
