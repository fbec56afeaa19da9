// The erd-10km well with its holds shortened or lengthened (tests/bench/cases/erd-*km.yaml,
// written by tests/bench/make_length_family.py; 10 km is share/cases/erd-10km.yaml) run by
// every engine on every operation, one thread, one iteration each. Targets
// (docs/performance.md, issue 18): static-newton <= 0.5 s per operation on erd-10km (the
// solve: stability off) and <= 30 Newton iterations on every operation of every length;
// the cost per operation grows at most linearly with string length for every engine.
// tests/bench/plot_length_scaling.sh turns this program's JSON output into the table and
// docs/figures/length-scaling.png.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "tdsim/host/analysis.h"
#include "tdsim/host/case_loader.h"

namespace {

const char* kLengths[] = {"2.5", "5", "10", "15", "20"};  // km
constexpr int kLengthCount = 5;

struct EngineChoice {
  const char* label;
  const char* engine;
  const char* algorithm;              // multibody only
  const char* stability;              // multibody only
  const char* equilibrium = nullptr;  // three-step only: newton (the default) or integration
};
const EngineChoice kEngines[] = {
    {"softstring", "softstring", nullptr, nullptr},
    {"static-chain", "static-chain", nullptr, nullptr},
    {"static-newton", "multibody", "static-newton", "false"},
    {"static-newton+stability", "multibody", "static-newton", "true"},
    {"three-step", "multibody", "three-step", "true"},
    {"three-step (integration)", "multibody", "three-step", "true", "integration"},
};
constexpr int kEngineCount = 6;

std::string case_path(int length) {
  const std::string km = kLengths[length];
  if (km == "10") return TDSIM_SHARE_DIR "/cases/erd-10km.yaml";
  return TDSIM_BENCH_CASES "/erd-" + km + "km.yaml";
}

tdsim::Case length_case(int length, const EngineChoice& e) {
  tdsim::Case c = tdsim::load_case(case_path(length));
  std::erase_if(c.models.engine_settings, [&](const auto& kv) { return kv.first != e.engine; });
  if (e.algorithm) {
    auto& sel = c.models.engine_settings["multibody"];
    sel.plugin = "multibody";
    sel.key_path = "models.multibody";
    sel.parameters["algorithm"] = {e.algorithm, "models.multibody.algorithm", 0};
    sel.parameters["stability"] = {e.stability, "models.multibody.stability", 0};
    if (e.equilibrium) sel.parameters["equilibrium"] = {e.equilibrium, "models.multibody.equilibrium", 0};
  }
  return c;
}

// The multibody run's Newton iterations, from its message ("static-newton: 12 iterations",
// "three-step: ... 40 Newton iterations ...; equilibrium: Newton, 10 iterations"): the
// integration's and the equilibrium solve's together; 0 for the other engines.
double newton_iterations(const std::string& message) {
  long n = 0;
  if (std::sscanf(message.c_str(), "static-newton: %ld iterations", &n) == 1) return static_cast<double>(n);
  const auto at = message.find(" Newton iterations");
  if (at == std::string::npos) return 0.0;
  auto from = message.rfind(' ', at - 1);
  double total = std::stod(message.substr(from + 1, at - from - 1));
  if (const auto eq = message.find("equilibrium: Newton, "); eq != std::string::npos)
    total += std::atof(message.c_str() + eq + std::strlen("equilibrium: Newton, "));
  return total;
}

// Args: engine (kEngines), length (kLengths), operation index.
void BM_LengthFamily(benchmark::State& state) {
  const EngineChoice& e = kEngines[state.range(0)];
  const int length = static_cast<int>(state.range(1));
  const tdsim::Case c = length_case(length, e);
  const auto index = static_cast<std::size_t>(state.range(2));
  tdsim::Analysis analysis;
  analysis.prepare(c, {.engines = {e.engine}, .threads = 1});
  const tdsim::Operation& op = c.operations.at(index);
  state.SetLabel(std::string(e.label) + " / " + kLengths[length] + " km / " + op.name);
  tdsim::RunRecord record;
  for (auto _ : state) {
    record = analysis.run(op, e.engine);
    benchmark::ClobberMemory();  // not DoNotOptimize(hook_load): it zeroed the double (bench_buckling.cpp)
  }
  state.counters["length_km"] = std::stod(kLengths[length]);
  state.counters["converged"] = record.result.converged ? 1.0 : 0.0;
  state.counters["hook_load_kN"] = record.result.hook_load / 1e3;
  state.counters["newton_iterations"] = newton_iterations(record.result.message);
}

// Three-step by the paper's integration to rest takes minutes per operation on the long
// strings, so it runs on the short ones only (TDSIM_BENCH_THREE_STEP_KM, default 5 km and
// below); three-step by Newton's equilibrium runs on every length.
void Arguments(benchmark::internal::Benchmark* b) {
  double three_step_km = 5.0;
  if (const char* cap = std::getenv("TDSIM_BENCH_THREE_STEP_KM")) three_step_km = std::atof(cap);
  for (int e = 0; e < kEngineCount; ++e)
    for (int l = 0; l < kLengthCount; ++l) {
      if (kEngines[e].equilibrium && std::stod(kLengths[l]) > three_step_km) continue;
      for (int op = 0; op < 3; ++op) b->Args({e, l, op});
    }
}
BENCHMARK(BM_LengthFamily)->Apply(Arguments)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
