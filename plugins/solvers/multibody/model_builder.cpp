// Building the multibody model from the case: beams, reference frames, connections,
// contacts, loads (README: "Model").
#include <algorithm>
#include "aligned_vector.h"
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>

#include "system_model.h"

namespace tdsim::multibody {

namespace {

V3<double> normalized(const V3<double>& v) { return scale(1.0 / norm3(v), v); }

// The minimal rotation taking unit a to unit b, applied to x.
V3<double> transport(const V3<double>& a, const V3<double>& b, const V3<double>& x) {
  const double c = dot(a, b);
  const V3<double> k = cross(a, b);
  const V3<double> kx = cross(k, x);
  return add(add(x, kx), scale(1.0 / (1.0 + c), cross(k, kx)));
}

M3<double> frame_of(const V3<double>& x, const V3<double>& z) {
  const V3<double> y = cross(z, x);
  M3<double> a;
  for (int i = 0; i < 3; ++i) {
    a[i][0] = x[i];
    a[i][1] = y[i];
    a[i][2] = z[i];
  }
  return a;
}

BeamSection section_of(const LaidComponent& c, double length) {
  BeamSection s;
  s.length = length;
  s.EA = c.EA();
  s.GJ = c.GJ();
  s.EI = c.EI();
  s.mass_per_length = c.linear_mass;
  const double ro = 0.5 * c.od, ri = 0.5 * c.id;
  s.polar_inertia_per_length = c.linear_mass * 0.5 * (ro * ro + ri * ri);
  s.bending_inertia_per_length = 0.5 * s.polar_inertia_per_length;
  return s;
}

}  // namespace

MultibodyModel build_model(const ModelSource& src, const Operation& op, const ModelOptions& opt,
                           const ContactLaw* contact, const FrictionModel* friction) {
  const Case& kase = *src.kase;
  const auto& segs = src.segments;
  if (segs.empty()) throw std::invalid_argument("multibody: the string has no segments");
  MultibodyModel m;
  const int nb = static_cast<int>(segs.size());

  // Node positions on the centreline; beams along the chords.
  std::vector<V3<double>> nodes(nb + 1);
  m.node_md.resize(nb + 1);
  for (int i = 0; i < nb; ++i) {
    m.node_md[i] = segs[i].top_md;
    nodes[i] = kase.well.at(segs[i].top_md).position;
  }
  m.node_md[nb] = segs[nb - 1].bottom_md;
  nodes[nb] = kase.well.at(segs[nb - 1].bottom_md).position;

  // Twist-free reference frames: the natural frame's x at the top, carried down by
  // parallel transport, so that no reference frame has a spurious twist.
  std::vector<M3<double>> frames(nb);
  V3<double> z_prev = normalized(sub(nodes[1], nodes[0]));
  V3<double> x_prev = kase.well.natural_frame(segs[0].top_md).x;
  x_prev = normalized(sub(x_prev, scale(dot(x_prev, z_prev), z_prev)));
  for (int i = 0; i < nb; ++i) {
    const V3<double> z = normalized(sub(nodes[i + 1], nodes[i]));
    V3<double> x = i == 0 ? x_prev : transport(z_prev, z, x_prev);
    x = normalized(sub(x, scale(dot(x, z), z)));
    frames[i] = frame_of(x, z);
    z_prev = z;
    x_prev = x;
  }
  m.top_axis = {frames[0][0][2], frames[0][1][2], frames[0][2][2]};

  // Connection parameters first: the beams' stiffness is compensated for the piece of
  // length l_c / 2 at each connected end that the connection stands for.
  std::vector<ConnectionBeamProperties> props(nb);
  for (int i = 0; i < nb; ++i) {
    const LaidComponent& c = src.layout.components[segs[i].component];
    const BeamSection s = section_of(c, segs[i].length());
    props[i] = {s.length,
                s.EA,
                s.GJ,
                s.EI,
                s.mass_per_length * s.length,
                s.polar_inertia_per_length * s.length,
                s.bending_inertia_per_length * s.length + s.mass_per_length * s.length * s.length * s.length / 12.0};
  }
  AlignedVector removed(nb, 0.0);
  for (int j = 0; j + 1 < nb; ++j) {
    ConnectionParameters p =
        connection_parameters(props[j], props[j + 1], opt.connection_length_ratio, opt.connection_damping_ratio);
    // Stress-free gap: node 1 of beam j+1 relative to node 2 of beam j, in beam j's frame.
    const V3<double> p2 =
        add(nodes[j], scale(segs[j].length(), V3<double>{frames[j][0][2], frames[j][1][2], frames[j][2][2]}));
    p.d0 = mul_t(frames[j], sub(nodes[j + 1], p2));
    if (opt.friction_velocity == FrictionVelocity::Motion) p.spin_reference = op.angular_velocity();
    removed[j] += 0.5 * p.length;
    removed[j + 1] += 0.5 * p.length;
    m.connections.push_back(p);
  }

  // Beams; one set of modes per distinct section.
  std::map<std::pair<std::size_t, long long>, std::shared_ptr<const BeamModes>> mode_cache;
  // and one elasticity per set of modes and compensation factor (the same factor to the bit)
  std::map<std::pair<const BeamModes*, double>, std::shared_ptr<const BeamElasticity>> elasticity_cache;
  m.beams.reserve(nb);
  m.offsets.reserve(nb + 1);
  m.beam_component.reserve(nb);
  m.offsets.push_back(0);
  double torsion_compliance = 0.0, torsion_inertia = 0.0;
  for (int i = 0; i < nb; ++i) {
    const LaidComponent& c = src.layout.components[segs[i].component];
    const double L = segs[i].length();
    const auto key = std::make_pair(segs[i].component, std::llround(L * 1e9));
    auto& modes = mode_cache[key];
    if (!modes) modes = std::make_shared<BeamModes>(section_of(c, L), opt.normal_modes);
    const double factor = L / (L - removed[i]);
    auto& elasticity = elasticity_cache[{modes.get(), factor}];
    if (!elasticity) elasticity = std::make_shared<BeamElasticity>(*modes, factor, opt.structural_damping);
    m.beams.emplace_back(modes, elasticity, frames[i], c.buoyed_weight);
    m.offsets.push_back(m.offsets.back() + m.beams.back().size());
    m.beam_component.push_back(segs[i].component);
    torsion_compliance += L / c.GJ();
    torsion_inertia += modes->section().polar_inertia_per_length * L;
  }
  m.external_damping = opt.external_damping >= 0.0
                           ? opt.external_damping
                           : (0.5 * std::numbers::pi) / std::sqrt(torsion_compliance * torsion_inertia);

  // Contacts at every connection (node 1 of beams 1..nb-1) and at the bit.
  // The component of a connection's contact is the beam's below it (at the bit: the last).
  for (int i = 1; i < nb; ++i) {
    const LaidComponent& above = src.layout.components[segs[i - 1].component];
    const LaidComponent& below = src.layout.components[segs[i].component];
    const ContactSpan span{std::max(above.contact_radius(), below.contact_radius()),
                           0.5 * (segs[i - 1].length() + segs[i].length()), contact_place(kase, below, m.node_md[i])};
    m.contacts.push_back({i, 1, span, m.node_md[i]});
  }
  const LaidComponent& last = src.layout.components[segs[nb - 1].component];
  m.contacts.push_back(
      {nb - 1, 2,
       ContactSpan{last.contact_radius(), 0.5 * segs[nb - 1].length(), contact_place(kase, last, m.node_md[nb])},
       m.node_md[nb]});

  m.env.well = &kase.well;
  m.env.contact = contact;
  m.env.friction = friction;
  m.env.way = opt.friction_velocity;
  m.env.lateral_friction = opt.lateral_friction;
  m.env.axial_velocity = op.axial_velocity();
  m.env.angular_velocity = op.angular_velocity();
  m.env.kase = &kase;

  const V3<double> t_bit = kase.well.at(m.node_md[nb]).tangent;
  m.bit_force = scale(op.bit_tension(), t_bit);
  m.bit_moment = scale(-op.bit_torque(), t_bit);

  m.initial_state.assign(m.size(), 0.0);
  for (int i = 0; i < nb; ++i)
    for (int k = 0; k < 3; ++k) m.initial_state[m.offsets[i] + k] = nodes[i][k];
  return m;
}

}  // namespace tdsim::multibody
