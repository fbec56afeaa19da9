// The multibody engine's inner kernels on the shipped erd-10km case (2189 beams), at the
// three-step start of rotary drilling: one Newton iteration is one evaluation with the
// matrix, one block factorisation, one solve and one consistent update. Measured apart
// so that a change to one of them is seen above the noise of a whole run (which varies
// by up to 40 % on a shared machine). Args: threads.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <vector>

#include "block_tridiagonal_solver.h"
#include "consistent_update.h"
#include "eigen_sparse_solver.h"
#include "multibody_run.h"
#include "static_start.h"
#include "system_assembly.h"
#include "tdsim/host/case_loader.h"
#include "tdsim/host/registry.h"
#include "tdsim/string_layout.h"

namespace {

using namespace tdsim;
using namespace tdsim::multibody;

// The case, its plugins and the model at the three-step start, built once.
struct Erd10kmStart {
  PluginRegistry registry;
  PluginInstance<FrictionModel> friction{nullptr, nullptr};
  PluginInstance<ContactLaw> contact{nullptr, nullptr};
  Case kase;
  ModelSource source;
  std::unique_ptr<MultibodyModel> model;
  AlignedVector x, v, a;

  Erd10kmStart() {
    registry.scan({TDSIM_BUILTIN_PLUGINS});
    const LoadedPlugin* f = registry.find(TDSIM_KIND_FRICTION, "coulomb-regularized");
    const LoadedPlugin* c = registry.find(TDSIM_KIND_CONTACT, "circle-cylinder");
    friction = registry.create<FrictionModel>(TDSIM_KIND_FRICTION, "coulomb-regularized", registry.defaults(*f));
    contact = registry.create<ContactLaw>(TDSIM_KIND_CONTACT, "circle-cylinder", registry.defaults(*c));
    kase = load_case(TDSIM_SHARE_DIR "/cases/erd-10km.yaml");
    const Operation& op = kase.operations.at(0);  // rotary drilling
    ModelOptions options;
    source.kase = &kase;
    source.layout = lay_string(kase, kase.well.last_md());
    source.segments = segment_string(source.layout, options.beams_per_joint, options.max_beam_length);
    model = std::make_unique<MultibodyModel>(build_model(source, op, options, contact.get(), friction.get()));
    x = model->initial_state;
    start_from_static_chain(kase, op, source, *model, options.beams_per_joint, *friction, contact.get(), x);
    v.assign(x.size(), 0.0);
    a.assign(x.size(), 0.0);
  }
};

Erd10kmStart& start() {
  static Erd10kmStart s;
  return s;
}

constexpr double kBeta = 0.6 * 0.01;  // Park's beta at a step of 10 ms

void BM_EvaluateWithMatrix(benchmark::State& state) {
  Erd10kmStart& s = start();
  SystemAssembly sys(*s.model, static_cast<int>(state.range(0)));
  sys.set_compressed_values(false);  // as with the (default) block-tridiagonal solver
  for (auto _ : state) {
    sys.evaluate(s.x.data(), s.v.data(), s.a.data(), true, 1.0, kBeta, kBeta * kBeta);
    benchmark::DoNotOptimize(sys.residual().data());
  }
  state.counters["beams"] = s.model->beam_count();
}

void BM_EvaluateForcesOnly(benchmark::State& state) {
  Erd10kmStart& s = start();
  SystemAssembly sys(*s.model, static_cast<int>(state.range(0)));
  for (auto _ : state) {
    sys.evaluate(s.x.data(), s.v.data(), s.a.data(), false, 1.0, kBeta, kBeta * kBeta);
    benchmark::DoNotOptimize(sys.residual().data());
  }
}

void BM_BlockFactorAndSolve(benchmark::State& state) {
  Erd10kmStart& s = start();
  const int threads = static_cast<int>(state.range(0));
  SystemAssembly sys(*s.model, threads);
  sys.evaluate(s.x.data(), s.v.data(), s.a.data(), true, 1.0, kBeta, kBeta * kBeta);
  BlockTridiagonalSolver solver(sys.matrix(), threads, make_eigen_sparse_solver());
  solver.analyze(sys.size(), sys.col_ptr().data(), sys.row_index().data());
  AlignedVector rhs(sys.size());
  for (auto _ : state) {
    for (int i = 0; i < sys.size(); ++i) rhs[i] = -sys.residual()[i];
    solver.factor(sys.values().data());
    solver.solve(rhs.data());
    benchmark::DoNotOptimize(rhs.data());
  }
}

void BM_ConsistentUpdate(benchmark::State& state) {
  Erd10kmStart& s = start();
  const int threads = static_cast<int>(state.range(0));
  SystemAssembly sys(*s.model, threads);
  sys.evaluate(s.x.data(), s.v.data(), s.a.data(), false, 1.0, kBeta, kBeta * kBeta);
  const std::vector<WallContact> wall = wall_contacts(sys);
  AlignedVector dx(sys.size(), 1e-6), out(sys.size());
  for (auto _ : state) {
    consistent_update(*s.model, wall, s.x, dx, 1.0, out, threads);
    benchmark::DoNotOptimize(out.data());
  }
}

// The fastest of the repetitions is the one least disturbed by the machine's other load.
double fastest(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }
#define TDSIM_KERNEL_BENCHMARK(f)     \
  BENCHMARK(f)                        \
      ->Arg(1)                        \
      ->Arg(2)                        \
      ->Unit(benchmark::kMillisecond) \
      ->UseRealTime()                 \
      ->Repetitions(7)                \
      ->ComputeStatistics("min", fastest)
TDSIM_KERNEL_BENCHMARK(BM_EvaluateWithMatrix);
TDSIM_KERNEL_BENCHMARK(BM_EvaluateForcesOnly);
TDSIM_KERNEL_BENCHMARK(BM_BlockFactorAndSolve);
TDSIM_KERNEL_BENCHMARK(BM_ConsistentUpdate);

}  // namespace

BENCHMARK_MAIN();
