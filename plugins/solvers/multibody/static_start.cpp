#include "static_start.h"
#include "aligned_vector.h"

#include "connection_law.h"

#include "static_chain_solver.h"

#include <algorithm>
#include <cmath>

namespace tdsim::multibody {

namespace {

// The wall point of node `node` if it sat at md s: the centreline point plus its lateral
// displacement, made normal to the tangent at s.
V3<double> wall_point(const MultibodyModel& m, const StaticStart& st, int node, double s, WellPoint* wp_out) {
  const WellPoint wp = m.env.well->at(s);
  if (wp_out) *wp_out = wp;
  if (static_cast<int>(st.lateral.size()) <= node) return wp.position;
  const V3<double>& l = st.lateral[node];
  const V3<double> t = wp.tangent, c = wp.position;
  const V3<double> ln = sub(l, scale(dot(l, t), t));
  const double r = norm3(l), rn = norm3(ln);
  if (!(rn > 0.0)) return wp.position;
  return add(c, scale(r / rn, ln));
}

// Tilts (a, b) of A_ref Rx(a) Ry(b) that take the reference z to the unit vector d.
void tilt_to(const M3<double>& a_ref, const V3<double>& d, double* q) {
  const V3<double> db = mul_t(a_ref, d);
  q[4] = std::asin(std::clamp(db[0], -1.0, 1.0));
  q[3] = std::atan2(-db[1], db[2]);
}

struct ChainContact {
  double normal_force = 0.0;
  V3<double> direction{};  // unit
};

// The chain's contact at md s between its nodes j and j + 1 (nominal md; s past the last
// node: the last node's). The chain's geometry is the unstretched string's: its node j
// feels the hole at md_j, while the multibody node it stands for sits at md_j + stretch,
// metres further down on a long string in tension (8.8 m at md 9700 of erd-10km's trip
// out). Taking the chain's contact at the node's own md instead puts the start's contact
// pattern where the hole's doglegs are.

ChainContact chain_contact_at(const std::vector<static_chain::NodeState>& nodes, const AlignedVector& node_md, int j,
                              double s) {
  const auto unit = [](const Vec3& d, V3<double>& out) {
    const double n = tdsim::norm(d);
    if (!(n > 0.5)) return false;
    for (int k = 0; k < 3; ++k) out[k] = d[k] / n;
    return true;
  };
  const int last = static_cast<int>(nodes.size()) - 1;
  const int k = std::min(j + 1, last);
  const double w = k > j ? std::clamp((s - node_md[j]) / (node_md[k] - node_md[j]), 0.0, 1.0) : 0.0;
  V3<double> da{}, db{};
  const bool a = nodes[j].normal_force > 0.0 && unit(nodes[j].contact_direction, da);
  const bool b = nodes[k].normal_force > 0.0 && unit(nodes[k].contact_direction, db);
  ChainContact out;
  if (a && b) {  // both on the wall: the force and the direction in between
    const V3<double> d = add(scale(1.0 - w, da), scale(w, db));
    const double n = norm3(d);
    if (n > 1e-6) {
      out.normal_force = (1.0 - w) * nodes[j].normal_force + w * nodes[k].normal_force;
      out.direction = scale(1.0 / n, d);
      return out;
    }
  }
  // One of them off the wall (or opposite directions): the nearer one's contact.
  const bool near_a = w < 0.5;
  if (near_a ? a : b) {
    out.normal_force = near_a ? nodes[j].normal_force : nodes[k].normal_force;
    out.direction = near_a ? da : db;
  }
  return out;
}

// A node of the start as the wall sees it: its (stretched) md, the chain's tension there,
// and whether the chain presses it on the wall, with what lateral load (N/m).
struct WallSpan {
  double md = 0.0, tension = 0.0, load = 0.0;
  bool touching = false;
};

// Where the chain's contact jumps across the hole between two neighbouring nodes (the end
// of a build in tension: the inside of the curve above, the low side below), the string
// crosses the hole on a free span, which the chain's rigid segments cannot: each node
// would start on one wall or the other, the hole's width apart, and Newton would take one
// 1 cm step limit after another to take them across (erd-20km, rotating off bottom, at the
// end of the build at md 1260: 12 kN out of balance at the jump, 16 of 26 iterations).
// Here the nodes of that span start on the cable that crosses it: tension T, lateral load
// q1 towards the first wall above the jump and q2 towards the second below it; leaving the
// first wall tangentially at s0 - a and meeting the second at s0 + b, the gap d between
// the walls is crossed by y = q1 (s - s0 + a)^2 / 2T, then d - q2 (s0 + b - s)^2 / 2T,
// with q1 a = q2 b (the slopes match) and a^2 q1 (1 + q1 / q2) = 2 d T. The nodes it takes
// off both walls are added to `lifted`.
void cross_the_hole_as_a_cable(const std::vector<WallSpan>& nodes, std::vector<V3<double>>& lateral,
                               std::vector<int>& lifted) {
  const std::vector<V3<double>> wall = lateral;
  const int n = static_cast<int>(nodes.size());
  // Node k's load if the chain presses it on the same wall as side (within 60 degrees), else 0.
  const auto load_on = [&](int k, const V3<double>& side) {
    const bool same_wall = nodes[k].touching && dot(wall[k], side) > 0.5 * norm3(wall[k]) * norm3(side);
    return same_wall ? nodes[k].load : 0.0;
  };
  for (int i = 1; i + 1 < n; ++i) {
    const WallSpan &above = nodes[i], &below = nodes[i + 1];
    if (!above.touching || !below.touching) continue;
    const V3<double> across = sub(wall[i + 1], wall[i]);
    const double gap = norm3(across);
    // A jump of more than 60 degrees round the wall.
    if (!(gap > std::min(norm3(wall[i]), norm3(wall[i + 1])))) continue;
    const double t = 0.5 * (above.tension + below.tension);
    const double s0 = 0.5 * (above.md + below.md);  // the jump, between the two nodes
    // The load on each side: the largest of the three nodes beyond the jump's two, on the
    // same wall (the nodes at the jump take part of the change of curvature only).
    const auto side_load = [&](int from, int step, const V3<double>& side) {
      double q = 0.0;
      for (int k = from, c = 0; c < 3 && k >= 1 && k < n; k += step, ++c) q = std::max(q, load_on(k, side));
      return q;
    };
    // The load of the node nearest md on the given wall, the jump's own two excepted: an
    // end of the span within a beam of the jump (a tension's pull into the curve far above
    // the weight below: erd-20km trip out at md 1263, a = 3.3 m, b = 36 m) would be judged by
    // a node that takes part of the change of curvature only (495 N/m of the 1605 beyond).
    const auto load_at = [&](double md, const V3<double>& side) {
      int k = 1;
      while (k + 1 < n && std::abs(nodes[k + 1].md - md) < std::abs(nodes[k].md - md)) ++k;
      if (k == i) k = i - 1;
      if (k == i + 1) k = std::min(i + 2, n - 1);
      return load_on(k, side);
    };
    const double q1 = side_load(i - 1, -1, wall[i]), q2 = side_load(i + 2, 1, wall[i + 1]);
    bool ok = q1 > 0.0 && q2 > 0.0 && t > 0.0;
    const double a = ok ? std::sqrt(2.0 * gap * t / (q1 * (1.0 + q1 / q2))) : 0.0, b = ok ? q1 * a / q2 : 0.0;
    // Where the loads at the span's ends are not within a factor 2 of those (a string that
    // crosses the hole slowly, as its tension's pull into a curve falls below its weight),
    // the cable is not the string's shape, and the jump is kept.
    const auto near = [](double q, double ref) { return q > 0.5 * ref && q < 2.0 * ref; };
    ok = ok && near(load_at(s0 - a, wall[i]), q1) && near(load_at(s0 + b, wall[i + 1]), q2);
    if (!ok) continue;
    for (int k = 1; k < n; ++k) {
      const double s = nodes[k].md;
      if (!(s > s0 - a && s < s0 + b)) continue;
      const double y =
          s < s0 ? q1 * (s - s0 + a) * (s - s0 + a) / (2.0 * t) : gap - q2 * (s0 + b - s) * (s0 + b - s) / (2.0 * t);
      // A node within a fifth of the gap from a wall starts on it: Newton lets go of a
      // contact more easily than it makes one (the linear step carries a node that is off
      // the wall into it, unaware of the contact's stiffness, and the line search cuts).
      double f = std::clamp(y / gap, 0.0, 1.0);
      if (f < 0.2) f = 0.0;
      if (f > 0.8) f = 1.0;
      if (f > 0.0 && f < 1.0) lifted.push_back(k);
      lateral[k] = add(wall[i], scale(f, across));
    }
  }
}

}  // namespace

double wall_offset(const ContactLaw& law, double normal_force, double contact_radius, double hole_diameter,
                   const ContactPlace& place) {
  const double clearance = 0.5 * hole_diameter - contact_radius;
  if (!(normal_force > 0.0)) return clearance;
  // Newton on N(delta) = normal_force from a 1 mm guess; the step is limited to halving
  // delta so that it stays in the contact (the laws are monotone in delta).
  ContactInput in;
  in.contact_radius = contact_radius;
  in.hole_diameter = hole_diameter;
  in.place = place;
  double delta = 1e-3;
  for (int it = 0; it < 60; ++it) {
    in.penetration = delta;
    const ContactOutput out = law.evaluate(in);
    if (!(out.dforce_dpenetration > 0.0)) break;
    const double step = (out.normal_force - normal_force) / out.dforce_dpenetration;
    delta = std::max(0.5 * delta, delta - step);
    if (std::abs(step) < 1e-12) break;
  }
  return clearance + delta;
}

void set_initial_from_static(const MultibodyModel& m, const StaticStart& st, AlignedVector& x) {
  const int nb = m.beam_count();
  double s = m.node_md[0];
  V3<double> P{x[0], x[1], x[2]};
  double spin = 0.0;  // of frame i, set by the connection above it
  for (int i = 0; i < nb; ++i) {
    const FlexibleBeam& b = m.beams[i];
    double* q = x.data() + m.offsets[i];
    WellPoint wp_i = m.env.well->at(s);
    if (i > 0) {  // the held top keeps its frame
      for (int k = 0; k < 3; ++k) q[k] = P[k];
      tilt_to(b.a_ref(), wp_i.tangent, q);
      q[5] = spin;
    }
    const M3<double> A = b.orientation(q);
    const double L = b.length();
    const double k_a = b.axial_stiffness();
    // Share of the bending turn the beam takes; the connections at its ends take the rest.
    double removed = 0.0;
    if (i > 0) removed += 0.5 * m.connections[i - 1].length;
    if (i + 1 < nb) removed += 0.5 * m.connections[i].length;
    const double share = (L - removed) / L;
    const V3<double> d0 = i + 1 < nb ? m.connections[i].d0 : V3<double>{0.0, 0.0, 0.0};
    q[6 + 5] = -st.torque[i] / b.stiffness()(5, 5);
    // The connection below carries the force and torque between beams i and i + 1 too:
    // it is stretched by T / k_axial (node 2 stops that short of the next frame) and
    // twisted by M / k_torsion. Without this the start's connections carry nothing and
    // every beam's axial and torsional modes are out of balance by the full T and M.
    const bool has_next = i + 1 < nb;
    const ConnectionParameters* conn = has_next ? &m.connections[i] : nullptr;
    const double t_conn = has_next ? 0.5 * (st.tension[i] + st.tension[i + 1]) : 0.0;
    const double m_conn = has_next ? 0.5 * (st.torque[i] + st.torque[i + 1]) : 0.0;
    const V3<double> gap = has_next ? add(d0, V3<double>{0.0, 0.0, t_conn / conn->k_trans[2]}) : d0;
    double sn = m.node_md[i + 1] + st.stretch[i + 1];
    V3<double> W{};
    for (int it = 0; it < 6; ++it) {
      WellPoint wp;
      W = wall_point(m, st, i + 1, sn, &wp);
      const V3<double> tau = mul_t(A, V3<double>(wp.tangent));  // the next tangent in this frame
      q[6 + 3] = -share * tau[1];
      q[6 + 4] = share * tau[0];
      const M3<double> R2 = mul(A, cayley(V3<double>{q[9], q[10], q[11]}));
      const V3<double> p2 = sub(W, mul(R2, gap));
      const V3<double> u = mul_t(A, sub(p2, P));
      q[6 + 0] = u[0];
      q[6 + 1] = u[1];
      q[6 + 2] = u[2] - L;
      const double error = st.tension[i] - b.axial_force(q);
      sn += error / k_a;
      if (std::abs(error) < 1e-3) break;
    }
    if (has_next) {
      // The next frame's spin: this frame's, plus the beam's elastic twist, plus the
      // connection's twist under m_conn, found on the connection element itself (two
      // corrections: the moment is linear in the spin for the small tilts of the frames).
      const FlexibleBeam& nb_beam = m.beams[i + 1];
      std::array<double, 6> xb{W[0], W[1], W[2], 0.0, 0.0, q[5] + q[11]};
      tilt_to(nb_beam.a_ref(), m.env.well->at(sn).tangent, xb.data());
      const std::array<double, 12> va{};
      const std::array<double, 6> vb{};
      for (int it = 0; it < 3; ++it) {
        const ConnectionLoads<double> lo =
            connection_loads(*conn, b.a_ref(), L, nb_beam.a_ref(), q, va.data(), xb.data(), vb.data());
        xb[5] += (-m_conn - lo.moment[2]) / conn->k_rot[2];
      }
      spin = xb[5];
    }
    P = W;
    s = sn;
  }
}

std::string start_from_static_chain(const Case& c, const Operation& op, const ModelSource& src,
                                    const MultibodyModel& model, double beams_per_joint, const FrictionModel& friction,
                                    const ContactLaw* contact, AlignedVector& x) {
  static_chain::Options so;
  so.beams_per_joint = beams_per_joint;
  const static_chain::Solution chain = static_chain::solve(c, op, src.layout, src.segments, friction, so);
  if (chain.lockup || chain.nodes.size() != model.node_md.size())
    return " (static chain locked up: started from the unloaded string)";
  const int nb = model.beam_count();
  StaticStart st;
  st.tension.resize(nb);
  st.torque.resize(nb);
  for (int i = 0; i < nb; ++i) {
    st.tension[i] = chain.segments[i].mean_tension();
    st.torque[i] = chain.segments[i].torque;
  }
  // Each node at the wall where the chain's contact force presses it (StaticStart).
  st.lateral.assign(nb + 1, V3<double>{0.0, 0.0, 0.0});
  for (int i = 0; i <= nb; ++i) {
    st.stretch.push_back(chain.nodes[i].stretch);
    st.twist.push_back(chain.nodes[i].twist);
  }
  if (!contact) {
    set_initial_from_static(model, st, x);
    return "";
  }
  std::vector<WallSpan> spans(nb + 1);
  int j = 0;  // the chain node at or above md s (s grows with i)
  for (int i = 1; i <= nb; ++i) {
    const double md = model.node_md[i] + st.stretch[i];
    while (j < nb && model.node_md[j + 1] <= md) ++j;
    const ChainContact cc = chain_contact_at(chain.nodes, model.node_md, j, md);
    spans[i].md = md;
    spans[i].tension = chain.nodes[i].tension;
    if (!(cc.normal_force > 0.0)) continue;
    spans[i].touching = true;
    spans[i].load = cc.normal_force / std::max(chain.nodes[i].tributary_length, 1e-3);
    ContactPlace place;
    place.md = md;
    place.hole_section = static_cast<int>(c.hole_index_at(md));
    place.hole_section_name = c.hole[place.hole_section].name.c_str();
    const double r = wall_offset(*contact, cc.normal_force, chain.nodes[i].contact_radius,
                                 c.hole[place.hole_section].diameter, place);
    for (int k = 0; k < 3; ++k) st.lateral[i][k] = r * cc.direction[k];
  }
  std::vector<int> lifted;
  cross_the_hole_as_a_cable(spans, st.lateral, lifted);
  // A node the cable lifts off the wall has no friction: the tension and torque above it
  // lose what the chain's contact there added (the chain's force jump at the node). Left
  // in, they put the string above out of balance by it (erd-20km trip out: 3.7 kN at the
  // seven nodes its cables at md 1263 and 2800 lift), and Newton settles that stretch by
  // sliding every node on the wall below, which the line search cuts where the hole
  // curves (the 14 deg / 30 m dogleg 360 m above TD).
  // (Once per node: two cables' spans may share one.)
  std::sort(lifted.begin(), lifted.end());
  lifted.erase(std::unique(lifted.begin(), lifted.end()), lifted.end());
  for (int k : lifted) {
    const double friction_force = chain.nodes[k].tension_above - chain.nodes[k].tension_below;
    const double friction_torque = chain.nodes[k].torque_above - chain.nodes[k].torque_below;
    for (int j = 0; j < k; ++j) {
      st.tension[j] -= friction_force;
      st.torque[j] -= friction_torque;
    }
  }
  set_initial_from_static(model, st, x);
  return "";
}

}  // namespace tdsim::multibody
