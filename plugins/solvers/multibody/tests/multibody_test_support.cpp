#include "multibody_test_support.h"

#include <stdexcept>

#include "tdsim/errors.h"

namespace tdsim::multibody::testing {

Plugins::Plugins() {
  registry_.scan({TDSIM_BUILTIN_PLUGINS});
  const LoadedPlugin* f = registry_.find(TDSIM_KIND_FRICTION, "coulomb-regularized");
  const LoadedPlugin* c = registry_.find(TDSIM_KIND_CONTACT, "circle-cylinder");
  if (!f || !c) throw std::runtime_error("multibody tests: friction or contact plugin not built");
  friction_ = registry_.create<FrictionModel>(TDSIM_KIND_FRICTION, "coulomb-regularized", registry_.defaults(*f));
  contact_ = registry_.create<ContactLaw>(TDSIM_KIND_CONTACT, "circle-cylinder", registry_.defaults(*c));
}

EngineContext Plugins::context(int threads) {
  EngineContext ctx;
  ctx.friction = friction_.get();
  ctx.contact = contact_.get();
  ctx.threads = threads;
  ctx.make_linear_solver = [this](const std::string& name) -> std::unique_ptr<LinearSolver> {
    const LoadedPlugin* p = registry_.find(TDSIM_KIND_LINEAR_SOLVER, name);
    if (!p) throw InputError("no linear solver " + name);
    auto inst = registry_.create<LinearSolver>(TDSIM_KIND_LINEAR_SOLVER, name, registry_.defaults(*p));
    // Hand over ownership with the plugin's own deleter.
    struct Owned final : LinearSolver {
      PluginInstance<LinearSolver> s;
      explicit Owned(PluginInstance<LinearSolver> x) : s(std::move(x)) {}
      bool analyze(int n, const int* c, const int* r) override { return s->analyze(n, c, r); }
      bool factor(const double* v) override { return s->factor(v); }
      bool solve(double* b) override { return s->solve(b); }
      std::string last_error() const override { return s->last_error(); }
    };
    return std::make_unique<Owned>(std::move(inst));
  };
  return ctx;
}

Case case_from_yaml(const std::string& yaml) { return load_case_from_string(yaml, "test.yaml"); }

std::unique_ptr<TestModel> make_model(const std::string& yaml, const ModelOptions& options, const Plugins& plugins,
                                      int operation) {
  auto t = std::make_unique<TestModel>();
  t->kase = case_from_yaml(yaml);
  const Operation& op = t->kase.operations.at(operation);
  t->source.kase = &t->kase;
  t->source.layout = lay_string(t->kase, op.bit_depth > 0.0 ? op.bit_depth : t->kase.well.last_md());
  t->source.segments = segment_string(t->source.layout, options.beams_per_joint, options.max_beam_length);
  t->model = build_model(t->source, op, options, &plugins.contact(), &plugins.friction());
  return t;
}

Eigen::MatrixXd dense_matrix(const SystemAssembly& sys) {
  const int n = sys.size();
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n);
  for (int c = 0; c < n; ++c)
    for (int p = sys.col_ptr()[c]; p < sys.col_ptr()[c + 1]; ++p) m(sys.row_index()[p], c) = sys.values()[p];
  return m;
}

}  // namespace tdsim::multibody::testing
