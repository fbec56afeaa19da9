#include "stable_equilibrium.h"

#include <algorithm>
#include <cmath>

#include "consistent_update.h"

namespace tdsim::multibody {

double radial_clearance(const SystemAssembly& sys, int contact) {
  const MultibodyModel& m = sys.model();
  const double md = sys.contact_results()[contact].md;
  return 0.5 * m.env.kase->hole_at(std::max(0.0, md)).diameter - m.contacts[contact].span.radius;
}

bool perturb_along_mode(const SystemAssembly& sys, const std::vector<double>& mode, double fraction, AlignedVector& x) {
  const MultibodyModel& m = sys.model();
  // The largest lateral displacement of a frame origin relative to its clearance.
  double largest = 0.0;
  for (std::size_t k = 0; k < m.contacts.size(); ++k) {
    const ContactSite& site = m.contacts[k];
    if (site.node != 1) continue;  // the bit (node 2) moves with its beam's frame and modes
    const int o = m.offsets[site.beam];
    const V3<double> t = m.env.well->at(sys.contact_results()[k].md).tangent;
    const V3<double> d{mode[o], mode[o + 1], mode[o + 2]};
    // The lateral move of the node, or the arc its frame's rotation sweeps at the contact
    // radius if that is more: a mode that mostly turns the frames (a twist) moves the
    // pipe's surface, not its centre, and scaled by its lateral part alone it would be
    // blown up to many radians (or not perturbed at all).
    const V3<double> turn{mode[o + 3], mode[o + 4], mode[o + 5]};
    const double lateral = std::max(norm3(sub(d, scale(dot(d, t), t))), site.span.radius * norm3(turn));
    const double clearance = radial_clearance(sys, static_cast<int>(k));
    if (clearance > 0.0) largest = std::max(largest, lateral / clearance);
  }
  if (!(largest > 0.0) || !std::isfinite(largest)) return false;
  AlignedVector moved(x.size());
  const AlignedVector direction(mode.begin(), mode.end());
  consistent_update(m, wall_contacts(sys), x, direction, fraction / largest, moved, sys.threads());
  x.swap(moved);
  return true;
}

StabilityLoopReport settle_to_stable(SystemAssembly& sys, AlignedVector& x, const StabilityLoopOptions& opt,
                                     const ToRest& to_rest, bool at_rest) {
  StabilityLoopReport rep;
  if (!opt.enabled) return rep;
  rep.last = analyse_stability(sys, x, opt.analysis);
  while (rep.last.computed) {
    if (rep.last.unstable()) {
      if (rep.perturbations >= opt.max_perturbations) {
        rep.bound_hit = true;
        break;
      }
      // analyse_stability left sys evaluated at x: its contacts are x's.
      if (!perturb_along_mode(sys, rep.last.mode, opt.perturbation_fraction, x)) break;
      ++rep.perturbations;
    } else if (at_rest) {
      break;
    }
    if (!to_rest(x, rep.last)) {
      rep.rest_failed = true;
      break;
    }
    at_rest = true;
    rep.last = analyse_stability(sys, x, opt.analysis);
  }
  return rep;
}

}  // namespace tdsim::multibody
