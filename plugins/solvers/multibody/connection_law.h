// The force law of the viscous-elastic 6-DOF connection between node 2 of beam a (the
// upper one) and node 1 (the frame origin) of beam b (the element that evaluates it in
// the system: connection_element.h).
//
// Relative displacement d = R2^T (p1 - p2) - d0 and relative rotation
// phi = vee(R_rel - R_rel^T) / 2, R_rel = R2^T A_b, both in the frame R2 of node 2 of beam
// a (its frame times the Cayley rotation of its elastic end rotation); d0 is the
// (sub-millimetre) gap left by laying straight beams along a curved hole, taken as stress
// free. Force f = K d + C d', moment m = K_r phi + C_r omega_rel (diagonal, in R2: x, y
// shear / bending, z axial / torsion). The law is written once on a scalar template: with
// double it gives the generalised forces, with Dual<N> also their exact derivatives with
// respect to the coordinates and velocities it depends on.
#pragma once

#include <array>

#include "spatial_math.h"

namespace tdsim::multibody {

struct ConnectionParameters {
  std::array<double, 3> k_trans{}, c_trans{};  // N/m, N*s/m: shear x, shear y, axial
  std::array<double, 3> k_rot{}, c_rot{};      // N*m/rad, N*m*s/rad: bending x, y, torsion
  V3<double> d0{};                             // m, stress-free relative displacement
  double length = 0.0;                         // m, l_c: the piece of beam it stands for
  // rad/s: the string turning as a whole at this rate (the first way of friction) bends
  // the connection of a curved string round and round; the dampers then act on the rates
  // relative to that turning (a bend fixed in space, seen from the frame turning at
  // omega about z, has the rate omega (v_y, -v_x, 0)), or they would dissipate.
  double spin_reference = 0.0;
};

// The stiffness rule (README: "Connections"): a piece of length l_c of the weaker beam,
// critically damped (ratio zeta) against the smaller mass / rotary inertia of the two.
struct ConnectionBeamProperties {
  double length, EA, GJ, EI, mass, polar_inertia, bending_inertia;
};
ConnectionParameters connection_parameters(const ConnectionBeamProperties& a, const ConnectionBeamProperties& b,
                                           double length_ratio, double damping_ratio);

template <class T> struct ConnectionLoads {
  std::array<T, 12> qa{};   // generalised forces on beam a: r, angles, w[0..5]
  std::array<T, 6> qb{};    // on beam b: r, angles
  V3<T> force{}, moment{};  // f and m in the connection frame
};

// xa: beam a (r, angles, w[0..5]) and va its rates; xb, vb: beam b (r, angles); fa, fb
// the beams' frame rotations at the values of their angles.
template <class T>
ConnectionLoads<T> connection_loads(const ConnectionParameters& p, const FrameRotation& fa, double length_a,
                                    const FrameRotation& fb, const T* xa, const T* va, const T* xb, const T* vb) {
  const V3<T> ang_a{xa[3], xa[4], xa[5]}, ang_b{xb[3], xb[4], xb[5]};
  const M3<T> A_a = with_slopes(fa.A, fa.dA, ang_a);
  const M3<T> A_b = with_slopes(fb.A, fb.dA, ang_b);
  const V3<T> u2{xa[6], xa[7], xa[8] + length_a};
  const V3<T> psi2{xa[9], xa[10], xa[11]};
  const M3<T> R2 = mul(A_a, cayley(psi2));
  const V3<T> r_a{xa[0], xa[1], xa[2]}, r_b{xb[0], xb[1], xb[2]};
  const V3<T> p2 = add(r_a, mul(A_a, u2));
  const V3<T> delta = sub(r_b, p2);
  const V3<T> d = sub(mul_t(R2, delta), lift<T>(p.d0));
  // Rates.
  const M3<T> G_a = with_slopes(fa.G, fa.dG, ang_a), G_b = with_slopes(fb.G, fb.dG, ang_b);
  const V3<T> om_a = mul(G_a, V3<T>{va[3], va[4], va[5]});
  const V3<T> om_b = mul(G_b, V3<T>{vb[3], vb[4], vb[5]});
  const V3<T> p2_rate = add(V3<T>{va[0], va[1], va[2]}, mul(A_a, add(cross(om_a, u2), V3<T>{va[6], va[7], va[8]})));
  const V3<T> d_rate = mul_t(R2, sub(V3<T>{vb[0], vb[1], vb[2]}, p2_rate));
  const V3<T> om_rel = mul_t(R2, sub(mul(A_b, om_b), mul(A_a, add(om_a, V3<T>{va[9], va[10], va[11]}))));
  const V3<T> phi = rotation_vector_small(mul_tn(R2, A_b));
  ConnectionLoads<T> out;
  const double w = p.spin_reference;
  const V3<T> d_turn{w * d[1], -(w * d[0]), T(0.0)}, phi_turn{w * phi[1], -(w * phi[0]), T(0.0)};
  for (int i = 0; i < 3; ++i) {
    out.force[i] = p.k_trans[i] * d[i] + p.c_trans[i] * (d_rate[i] - d_turn[i]);
    out.moment[i] = p.k_rot[i] * phi[i] + p.c_rot[i] * (om_rel[i] - phi_turn[i]);
  }
  const V3<T> f_glob = mul(R2, out.force), m_glob = mul(R2, out.moment);
  // On b: -f, -m at p1. On a: +f at p2 and the moment that balances the pair.
  const V3<T> fa_body = mul_t(A_a, f_glob);
  const V3<T> ma_body = mul_t(A_a, add(m_glob, cross(delta, f_glob)));
  const V3<T> qpi_a = add(cross(u2, fa_body), ma_body);
  const V3<T> qth_a = mul_t(G_a, qpi_a);
  const V3<T> qth_b = mul_t(G_b, mul_t(A_b, scale(-1.0, m_glob)));
  for (int i = 0; i < 3; ++i) {
    out.qa[i] = f_glob[i];
    out.qa[3 + i] = qth_a[i];
    out.qa[6 + i] = fa_body[i];
    out.qa[9 + i] = ma_body[i];
    out.qb[i] = -f_glob[i];
    out.qb[3 + i] = qth_b[i];
  }
  return out;
}

// The same from the beams' reference frames (the rotations computed here).
template <class T>
ConnectionLoads<T> connection_loads(const ConnectionParameters& p, const M3<double>& a_ref_a, double length_a,
                                    const M3<double>& a_ref_b, const T* xa, const T* va, const T* xb, const T* vb) {
  const FrameRotation fa = frame_rotation(a_ref_a, {value_of(xa[3]), value_of(xa[4]), value_of(xa[5])});
  const FrameRotation fb = frame_rotation(a_ref_b, {value_of(xb[3]), value_of(xb[4]), value_of(xb[5])});
  return connection_loads(p, fa, length_a, fb, xa, va, xb, vb);
}

}  // namespace tdsim::multibody
