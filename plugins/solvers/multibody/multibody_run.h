// One operation through the multibody engine: model, start (three-step or plain dynamic),
// integration to rest, results (README.md).
#pragma once

#include <cstdint>
#include <string>

#include "aligned_vector.h"
#include "park_integrator.h"
#include "stable_equilibrium.h"
#include "static_start.h"
#include "system_model.h"
#include "tdsim/engine.h"
#include "tdsim/parameter_table.h"

namespace tdsim::multibody {

enum class Algorithm { ThreeStep, Dynamic, StaticNewton };
const char* algorithm_name(Algorithm a);  // "three-step" | "dynamic" | "static-newton"

// How three-step goes from the static chain's start to the equilibrium under the
// operation's loads. The paper integrates the equations of motion to rest; from a start
// that near the equilibrium, static-newton's solve gets there in 10-20 iterations where the
// integration takes 600-750 (erd-10km), and the integration then only confirms rest (and
// goes on from there where the equilibrium is unstable, or where Newton did not converge).
enum class Equilibrium { Newton, Integration };

// The engine's parameters (the plugin's Settings): each declared once, in the Visit of
// the struct it belongs to.
struct RunOptions {
  Algorithm algorithm = Algorithm::ThreeStep;
  Equilibrium equilibrium = Equilibrium::Newton;  // three-step only
  std::string linear_solver = "block-tridiagonal";
  ModelOptions model;
  IntegratorOptions integrator;
  StabilityLoopOptions stability;       // every equilibrium found is checked (README "Stability")
  double imperfection_amplitude = 0.0;  // m; 0: a straight start (imperfection.h)
  std::uint64_t imperfection_seed = 1;

  template <class Visitor> void Visit(Visitor& v) {
    v.choice(TDSIM_PARAM(algorithm),
             {{"three-step", Algorithm::ThreeStep},
              {"dynamic", Algorithm::Dynamic},
              {"static-newton", Algorithm::StaticNewton}},
             "three-step: start from the static chain (paper 3.2); dynamic: from the unloaded string; "
             "static-newton: the equilibrium directly (pseudo-transient Newton from the three-step start)");
    v.choice(TDSIM_PARAM(equilibrium), {{"newton", Equilibrium::Newton}, {"integration", Equilibrium::Integration}},
             "three-step's way from the static chain's start to the equilibrium: newton (static-newton's solve, "
             "then the integration confirms rest; from the static chain's start if Newton does not converge) or "
             "integration (the paper's: the equations of motion integrated to rest, 30-50x slower)");
    v.text(TDSIM_PARAM(linear_solver),
           "block-tridiagonal (the chain's own two-ended block elimination, KLU behind it) or a linear-solver "
           "plugin (klu, umfpack, banded, eigen-lu) for the Newton matrix");
    model.Visit(v);
    integrator.Visit(v);
    v.flag(Param<bool>{"stability", stability.enabled},
           "check every equilibrium found: the lowest eigenvalues of the tangent stiffness; a negative one is "
           "perturbed along its mode and the run goes on to rest");
    v.integer(Param<int>{"max_perturbations", stability.max_perturbations}, 0, 1000,
              "bound on the perturbations along unstable modes (reported when hit)");
    v.number(Param<double>{"perturbation_fraction", stability.perturbation_fraction}, "", 1e-6, 1.0,
             "largest lateral displacement of a perturbation along an unstable mode, as a fraction of the radial "
             "clearance");
    v.number(TDSIM_PARAM(imperfection_amplitude), "m", 0.0, 1.0,
             "initial crookedness: largest lateral displacement of the start by a sum of sine waves (0: none)");
    v.integer(TDSIM_PARAM(imperfection_seed), 0, 2147483647L,
              "seed of the crookedness' random phases (the same seed, the same string)");
  }
};

// Velocities of the whole string moving as one with the operation: each frame along the
// hole tangent at its node at axial_velocity (m/s, + downhole), spinning at
// angular_velocity (rad/s); the modes at rest (the first way's start).
void set_rigid_motion(const MultibodyModel& model, const AlignedVector& x, double axial_velocity,
                      double angular_velocity, AlignedVector& v);

EngineResult run_operation(const Case& c, const Operation& op, const EngineContext& ctx, const RunOptions& options);

}  // namespace tdsim::multibody
