#include "consistent_update.h"
#include "aligned_vector.h"

#include <algorithm>
#include <cmath>

namespace tdsim::multibody {

namespace {
// Node 2 of a beam relative to its frame origin, global: A(angles) (w[0..2] + L e_z).
V3<double> node2_offset(const FlexibleBeam& beam, const M3<double>& A, const double* q) {
  return mul(A, V3<double>{q[6], q[7], q[8] + beam.length()});
}
V3<double> node2_offset(const FlexibleBeam& beam, const double* q) {
  return node2_offset(beam, beam.orientation(q), q);
}

V3<double> node_position(const MultibodyModel& m, const AlignedVector& x, int node) {
  if (node < m.beam_count()) {
    const int o = m.offsets[node];
    return {x[o], x[o + 1], x[o + 2]};
  }
  const int o = m.offsets[node - 1];
  return add(V3<double>{x[o], x[o + 1], x[o + 2]}, node2_offset(m.beams[node - 1], x.data() + o));
}

// The rotation of the connection below a beam as the element sees it:
// rotation_vector_small(R2^T A_next), with R2 = A cayley(w[3..5]) node 2's orientation
// (qa the beam's coordinates, A its frame's and A_next the next beam's orientation).
V3<double> connection_rotation(const M3<double>& A, const double* qa, const M3<double>& A_next) {
  const M3<double> r2 = mul(A, cayley(V3<double>{qa[9], qa[10], qa[11]}));
  return rotation_vector_small(mul_tn(r2, A_next));
}

M3<double> transposed(const M3<double>& a) {
  M3<double> t;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t[i][j] = a[j][i];
  return t;
}

// The rotation R with rotation_vector_small(R) = v: sin(angle) * axis = v.
M3<double> rotation_with_small_vector(const V3<double>& v) {
  const double s = std::min(norm3(v), 1.0);
  M3<double> r{{{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}}};
  if (!(s > 0.0)) return r;
  const V3<double> a = scale(1.0 / norm3(v), v);
  const double c = 1.0 - std::sqrt(1.0 - s * s);
  const M3<double> k{{{0.0, -a[2], a[1]}, {a[2], 0.0, -a[0]}, {-a[1], a[0], 0.0}}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] += s * k[i][j] + c * (a[i] * a[j] - (i == j ? 1.0 : 0.0));
  return r;
}

// The Cayley vector p of R (cayley(p) = R): p = 2 tan(angle / 2) axis.
V3<double> cayley_vector(const M3<double>& r) {
  const V3<double> v = rotation_vector_small(r);
  const double s = norm3(v), c = 0.5 * (r[0][0] + r[1][1] + r[2][2] - 1.0);
  if (!(s > 0.0)) return {0.0, 0.0, 0.0};
  const double angle = std::atan2(s, c);
  return scale(2.0 * std::tan(0.5 * angle) / s, v);
}

// A rotation vector v, in coordinates of a frame that spins by `spin` about its own z axis
// over the whole step, after the fraction alpha of a step that changes it by rate (per unit
// step, linearly): the spin's part of that change, -spin e_z x v, taken as the exact turn
// R_z(-alpha spin) v it stands for, the rest linearly. To first order v + alpha rate; for a
// pure spin |v| stays, where the linear change would lengthen it by (alpha spin)^2 / 2.
V3<double> turned_with_spin(const V3<double>& v, const V3<double>& rate, double spin, double alpha) {
  const V3<double> u = add(v, scale(alpha, add(rate, scale(spin, V3<double>{-v[1], v[0], 0.0}))));
  const double c = std::cos(alpha * spin), s = std::sin(alpha * spin);
  return {c * u[0] + s * u[1], -s * u[0] + c * u[1], u[2]};
}

// The part of v normal to the unit vector t.
V3<double> normal_part(const V3<double>& v, const V3<double>& t) { return sub(v, scale(dot(v, t), t)); }
}  // namespace

std::vector<WallContact> wall_contacts(const SystemAssembly& sys) {
  const MultibodyModel& m = sys.model();
  std::vector<WallContact> out;
  for (std::size_t k = 0; k < m.contacts.size(); ++k) {
    const ContactResult& c = sys.contact_results()[k];
    const int node = m.contacts[k].node == 1 ? m.contacts[k].beam : m.contacts[k].beam + 1;
    if (c.normal_force > 0.0) out.push_back({node, c.md});
  }
  return out;
}

ConsistentStep::ConsistentStep(const MultibodyModel& m, const std::vector<WallContact>& contacts,
                               const AlignedVector& x, const AlignedVector& dx, int threads)
    : m_(m), x_(x), dx_(dx), threads_(threads) {
  const int n = static_cast<int>(x.size());
  const int nb = m.beam_count();
  const double h = 1e-4;
  AlignedVector xp(n), xm(n);  // x +- h dx
  // The frames' orientations at x and x +- h dx, computed once per beam (each is needed
  // for the beam's own node 2 and the connection above the next).
  std::vector<M3<double>> A_x(nb), A_p(nb), A_m(nb);
  node2_offset_.resize(nb);
  node2_rate_.resize(nb);
  connection_rotation_.assign(nb, V3<double>{0.0, 0.0, 0.0});
  connection_rate_.assign(nb, V3<double>{0.0, 0.0, 0.0});
  // The held top never touches; the bit (node 2 of the last beam) keeps its linear step.
  for (const WallContact& c : contacts)
    if (c.node > 0 && c.node < nb) wall_.push_back({.node = c.node, .md = c.md});
  const int nc = static_cast<int>(wall_.size());
  // Every loop below touches each beam's own coordinates only: work-shared, the same
  // numbers on any number of threads.
#pragma omp parallel num_threads(threads) if (threads > 1)
  {
#pragma omp for schedule(static)
    for (int b = 0; b < nb; ++b) {
      for (int i = m.offsets[b]; i < m.offsets[b + 1]; ++i) {
        xp[i] = x[i] + h * dx[i];
        xm[i] = x[i] - h * dx[i];
      }
      const int o = m.offsets[b];
      A_x[b] = m.beams[b].orientation(x.data() + o);
      A_p[b] = m.beams[b].orientation(&xp[o]);
      A_m[b] = m.beams[b].orientation(&xm[o]);
    }
#pragma omp for schedule(static)
    for (int k = 0; k < nc; ++k) {
      WallNode& w = wall_[k];
      const WellPoint wp = m.env.well->at(w.md);
      w.old_position = node_position(m, x, w.node);
      w.centre = wp.position;
      w.tangent = wp.tangent;
      w.before = normal_part(sub(w.old_position, w.centre), w.tangent);
      w.r = norm3(w.before);
    }
    // Node 2's offset: its linear change by central differences (the error
    // h^2 |d theta|^2 is far below the step's own second order).
#pragma omp for schedule(static)
    for (int b = 0; b < nb; ++b) {
      const FlexibleBeam& beam = m.beams[b];
      const int o = m.offsets[b];
      node2_rate_[b] = scale(0.5 / h, sub(node2_offset(beam, A_p[b], &xp[o]), node2_offset(beam, A_m[b], &xm[o])));
      node2_offset_[b] = node2_offset(beam, A_x[b], x.data() + o);
    }
#pragma omp for schedule(static)
    for (int b = 0; b < nb - 1; ++b) {
      const int oa = m.offsets[b];
      connection_rate_[b] = scale(0.5 / h, sub(connection_rotation(A_p[b], &xp[oa], A_p[b + 1]),
                                               connection_rotation(A_m[b], &xm[oa], A_m[b + 1])));
      connection_rotation_[b] = connection_rotation(A_x[b], x.data() + oa, A_x[b + 1]);
    }
  }
}

void ConsistentStep::apply(double alpha, AlignedVector& out) const {
  const MultibodyModel& m = m_;
  const AlignedVector& x = x_;
  const AlignedVector& dx = dx_;
  const int nb = m.beam_count();
  const int nc = static_cast<int>(wall_.size());
  std::vector<V3<double>> shift(nb + 1, V3<double>{0.0, 0.0, 0.0});
  // The result's frame orientations (its angles are the linear ones: the corrections below
  // move positions and node-2 coordinates only).
  std::vector<M3<double>> A_out(nb);
#pragma omp parallel num_threads(threads_) if (threads_ > 1)
  {
#pragma omp for schedule(static)
    for (int b = 0; b < nb; ++b) {
      for (int i = m.offsets[b]; i < m.offsets[b + 1]; ++i) out[i] = x[i] + alpha * dx[i];
      A_out[b] = m.beams[b].orientation(out.data() + m.offsets[b]);
    }
    // Nodes on the wall: the shift that takes the linear position back to the linear
    // distance from the centreline (a second-order correction normal to the hole axis).
#pragma omp for schedule(static)
    for (int k = 0; k < nc; ++k) {
      const WallNode& w = wall_[k];
      const double r = w.r;
      if (!(r > 1e-9)) continue;
      const int o = m.offsets[w.node];
      const V3<double> moved{out[o], out[o + 1], out[o + 2]};
      const V3<double> after = normal_part(sub(moved, w.centre), w.tangent);
      const double r_after = norm3(after);
      if (!(r_after > 1e-9)) continue;
      const double r_target = r + dot(sub(moved, w.old_position), scale(1.0 / r, w.before));
      shift[w.node] = scale(r_target / r_after - 1.0, after);
      for (int i = 0; i < 3; ++i) out[o + i] += shift[w.node][i];
    }
    // Node 2 of every beam: the old offset plus its linear change, plus the shift of the
    // next node less that of its own frame origin.
#pragma omp for schedule(static)
    for (int b = 0; b < nb; ++b) {
      V3<double> target = add(node2_offset_[b], scale(alpha, node2_rate_[b]));
      target = add(target, sub(shift[b + 1], shift[b]));
      double* q = out.data() + m.offsets[b];
      const V3<double> u = mul_t(A_out[b], target);
      q[6] = u[0];
      q[7] = u[1];
      q[8] = u[2] - m.beams[b].length();
    }
    // Node 2's elastic rotation w[3..5] of every beam with a connection below it: whatever
    // gives the connection its old rotation plus its change, the next frame's spin taken as
    // the exact turn (reads the frames only).
#pragma omp for schedule(static)
    for (int b = 0; b < nb - 1; ++b) {
      const int oa = m.offsets[b];
      const V3<double> target =
          turned_with_spin(connection_rotation_[b], connection_rate_[b], dx[m.offsets[b + 1] + 5], alpha);
      // R2 = A_next R_rel^T, with R_rel the connection's rotation R2^T A_next.
      const M3<double> r2 = mul(A_out[b + 1], transposed(rotation_with_small_vector(target)));
      const V3<double> p = cayley_vector(mul_tn(A_out[b], r2));
      for (int i = 0; i < 3; ++i) out[oa + 9 + i] = p[i];
    }
  }
  // The bit's node 2 has no connection below: its elastic rotation, in its own frame,
  // turns with that frame's spin the same way.
  const int o = m.offsets[nb - 1];
  const V3<double> bit = turned_with_spin(V3<double>{x[o + 9], x[o + 10], x[o + 11]},
                                          V3<double>{dx[o + 9], dx[o + 10], dx[o + 11]}, dx[o + 5], alpha);
  for (int i = 0; i < 3; ++i) out[o + 9 + i] = bit[i];
}

void consistent_update(const MultibodyModel& m, const std::vector<WallContact>& contacts, const AlignedVector& x,
                       const AlignedVector& dx, double alpha, AlignedVector& out, int threads) {
  ConsistentStep(m, contacts, x, dx, threads).apply(alpha, out);
}

}  // namespace tdsim::multibody
