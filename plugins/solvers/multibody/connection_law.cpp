#include "connection_law.h"

#include <algorithm>
#include <cmath>

namespace tdsim::multibody {

ConnectionParameters connection_parameters(const ConnectionBeamProperties& a, const ConnectionBeamProperties& b,
                                           double length_ratio, double damping_ratio) {
  ConnectionParameters p;
  const double lc = length_ratio * std::min(a.length, b.length);
  const double EA = std::min(a.EA, b.EA), GJ = std::min(a.GJ, b.GJ), EI = std::min(a.EI, b.EI);
  const double m = std::min(a.mass, b.mass);
  const double jp = std::min(a.polar_inertia, b.polar_inertia);
  const double jb = std::min(a.bending_inertia, b.bending_inertia);
  p.length = lc;
  p.k_trans = {12.0 * EI / (lc * lc * lc), 12.0 * EI / (lc * lc * lc), EA / lc};
  p.k_rot = {EI / lc, EI / lc, GJ / lc};
  for (int i = 0; i < 3; ++i) {
    p.c_trans[i] = 2.0 * damping_ratio * std::sqrt(p.k_trans[i] * m);
    p.c_rot[i] = 2.0 * damping_ratio * std::sqrt(p.k_rot[i] * (i == 2 ? jp : jb));
  }
  return p;
}

}  // namespace tdsim::multibody
