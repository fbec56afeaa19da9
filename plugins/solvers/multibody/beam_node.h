// The kinematics of a beam's end nodes and the generalised forces of a force and moment
// applied there, on any scalar (double, or Dual<N> for exact derivatives). Node 1 is the
// frame origin, its coordinates (r, angles); node 2 the far end, (r, angles, w[0..5]).
#pragma once

#include "spatial_math.h"

namespace tdsim::multibody {

// Generalised forces q (6 at node 1, 12 at node 2) of a force F and moment M (global) at
// the node; frame: the beam's frame rotation at the values of its angles.
template <int node, class T>
void node_generalized(const T* x, double length, const FrameRotation& frame, const V3<T>& F, const V3<T>& M, T* q) {
  const V3<T> ang{x[3], x[4], x[5]};
  const M3<T> A = with_slopes(frame.A, frame.dA, ang);
  const M3<T> G = with_slopes(frame.G, frame.dG, ang);
  const V3<T> Fb = mul_t(A, F), Mb = mul_t(A, M);
  V3<T> qpi = Mb;
  if constexpr (node == 2) {
    const V3<T> u2{x[6], x[7], x[8] + length};
    qpi = add(cross(u2, Fb), Mb);
    for (int i = 0; i < 3; ++i) {
      q[6 + i] = Fb[i];
      q[9 + i] = Mb[i];
    }
  }
  const V3<T> qth = mul_t(G, qpi);
  for (int i = 0; i < 3; ++i) {
    q[i] = F[i];
    q[3 + i] = qth[i];
  }
}

// Position, velocity and angular velocity (global) of the node.
template <int node, class T>
void node_kinematics(const T* x, const T* v, double length, const FrameRotation& frame, V3<T>& P, V3<T>& P_rate,
                     V3<T>& omega) {
  const V3<T> ang{x[3], x[4], x[5]};
  const M3<T> A = with_slopes(frame.A, frame.dA, ang);
  const V3<T> om = mul(with_slopes(frame.G, frame.dG, ang), V3<T>{v[3], v[4], v[5]});
  P = {x[0], x[1], x[2]};
  P_rate = {v[0], v[1], v[2]};
  if constexpr (node == 2) {
    const V3<T> u2{x[6], x[7], x[8] + length};
    P = add(P, mul(A, u2));
    P_rate = add(P_rate, mul(A, add(cross(om, u2), V3<T>{v[6], v[7], v[8]})));
    omega = mul(A, add(om, V3<T>{v[9], v[10], v[11]}));
  } else {
    omega = mul(A, om);
  }
}

}  // namespace tdsim::multibody
