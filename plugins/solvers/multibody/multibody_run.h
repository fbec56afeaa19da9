// One operation through the multibody engine: model, start (three-step or plain dynamic),
// integration to rest, results (README.md).
#pragma once

#include <string>

#include "park_integrator.h"
#include "static_start.h"
#include "system_model.h"
#include "tdsim/engine.h"

namespace tdsim::multibody {

struct RunOptions {
  std::string algorithm = "three-step";  // three-step | dynamic | static-newton
  std::string linear_solver = "klu";
  ModelOptions model;
  IntegratorOptions integrator;
};

EngineResult run_operation(const Case& c, const Operation& op, const EngineContext& ctx, const RunOptions& options);

}  // namespace tdsim::multibody
