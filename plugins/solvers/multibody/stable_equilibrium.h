// From an equilibrium to a stable one: analyse its stability (stability_analysis.h); while
// the lowest eigenvalue is negative, perturb the string along that mode and go on to rest
// (Park's integration for three-step and dynamic, the static solve for static-newton),
// up to a bounded number of perturbations.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "aligned_vector.h"
#include "stability_analysis.h"
#include "system_assembly.h"

namespace tdsim::multibody {

struct StabilityLoopOptions {
  bool enabled = true;
  int max_perturbations = 8;
  // Largest lateral displacement of a node by the perturbation, as a fraction of the
  // radial clearance there: small enough to stay in the linear range of the mode (a few
  // per cent of the clearance), large enough that the string leaves the unstable
  // equilibrium in a few of its growth times.
  double perturbation_fraction = 0.05;
  StabilityOptions analysis;
};

struct StabilityLoopReport {
  StabilityAnalysis last;  // of the final equilibrium
  int perturbations = 0;
  bool bound_hit = false;    // still unstable after max_perturbations
  bool rest_failed = false;  // a continuation did not reach rest (its message in the run's)
};

// The radial clearance (hole radius - contact radius) at a contact site, at the md the
// last evaluation of sys found for it, m.
double radial_clearance(const SystemAssembly& sys, int contact);

// x plus the mode scaled so that the largest lateral (normal to the hole) displacement of
// a frame origin, or the arc its rotation sweeps at the contact radius where that is
// more, is `fraction` of the radial clearance at that node, taken as a consistent update
// (nodes on the wall slide around it). sys: evaluated at x (its contacts say which nodes
// touch the wall). False if the mode neither moves nor turns any frame of a contact.
bool perturb_along_mode(const SystemAssembly& sys, const std::vector<double>& mode, double fraction, AlignedVector& x);

// to_rest(x, analysis): from positions x (velocities zero) on to the next equilibrium, x
// updated; false if it did not get there. analysis: the stability of the state it starts
// from (before the perturbation). at_rest: whether x is an equilibrium already (the
// static solve may have stalled short of one: then it goes on to rest first).
using ToRest = std::function<bool(AlignedVector& x, const StabilityAnalysis& analysis)>;
StabilityLoopReport settle_to_stable(SystemAssembly& sys, AlignedVector& x, const StabilityLoopOptions& options,
                                     const ToRest& to_rest, bool at_rest = true);

}  // namespace tdsim::multibody
