// Plugin entry point of "circle-cylinder" (kind contact).
#include "circle_cylinder.h"
#include "tdsim/plugin.h"

namespace {
const tdsim_param_spec kParams[] = {
    {.name = "stiffness",
     .type = TDSIM_PARAM_NUMBER,
     .unit = "N/m",
     .default_number = 1e8,
     .min = 1.0,
     .max = 1e13,
     .default_text = nullptr,
     .choices = nullptr,
     .doc = "contact stiffness k: N = k * penetration (1e8: 0.1 mm at 10 kN, 0.5 mm at 50 kN)"},
    {.name = "damping",
     .type = TDSIM_PARAM_NUMBER,
     .unit = "N*s/m",
     .default_number = 1e4,
     .min = 0.0,
     .max = 1e10,
     .default_text = nullptr,
     .choices = nullptr,
     .doc = "contact damping c: N += c * penetration rate once fully engaged"},
    {.name = "damping_ramp",
     .type = TDSIM_PARAM_NUMBER,
     .unit = "m",
     .default_number = 1e-5,
     .min = 1e-12,
     .max = 0.01,
     .default_text = nullptr,
     .choices = nullptr,
     .doc = "penetration over which the damper is blended in, so the force is continuous at first touch"},
    {.name = "stiffness_ramp",
     .type = TDSIM_PARAM_NUMBER,
     .unit = "m",
     .default_number = 0.0,
     .min = 0.0,
     .max = 0.01,
     .default_text = nullptr,
     .choices = nullptr,
     .doc = "penetration over which the spring is blended in (k delta^2 / (2 ramp), then k (delta - ramp / 2)): "
            "the stiffness is continuous at first touch; 0 (default): N = k delta from first touch"}};
}  // namespace

TDSIM_DEFINE_PLUGIN(TDSIM_KIND_CONTACT, tdsim::ContactLaw, tdsim::plugins::CircleCylinder,
                    "circle-cylinder", "1.0.0",
                    "compliant circle-in-cylinder wall contact: N = k delta + c delta' (the paper, Fig. 2)",
                    kParams)
