#include "multibody_run.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "aligned_vector.h"
#include "block_tridiagonal_solver.h"
#include "buckled_shape.h"
#include "eigen_sparse_solver.h"
#include "imperfection.h"
#include "lockup_analysis.h"
#include "static_descent.h"
#include "static_newton.h"
#include "static_start.h"
#include "tdsim/errors.h"
#include "tdsim/string_layout.h"

namespace tdsim::multibody {

namespace {

// The profile and the summary of the state x (sys evaluated at it). top_travel: how far
// the held top has moved downhole (the first way), m.
void fill_result(const Operation& op, const SystemAssembly& sys, const AlignedVector& x, double top_travel,
                 EngineResult& res) {
  const MultibodyModel& m = sys.model();
  const int nb = m.beam_count();
  res.profile.extra_columns = {"contact_force_N", "lateral_offset_m",  "twist_rad",
                               "stretch_m",       "bending_moment_Nm", "lateral_angle_deg"};
  const auto& R = sys.top_reaction();
  res.hook_load = -(R[0] * m.top_axis[0] + R[1] * m.top_axis[1] + R[2] * m.top_axis[2]);
  res.surface_torque = R[5];
  // Contact index per node.
  std::vector<int> contact_of_node(nb + 1, -1);
  for (std::size_t k = 0; k < m.contacts.size(); ++k) {
    const ContactSite& s = m.contacts[k];
    contact_of_node[s.node == 1 ? s.beam : s.beam + 1] = static_cast<int>(k);
  }
  res.max_side_force = 0.0;
  for (int node = 0; node <= nb; ++node) {
    ProfilePoint p;
    p.md = m.node_md[node];
    double contact = 0.0, offset = 0.0, twist = 0.0, stretch = 0.0, bending = 0.0;
    if (node == 0) {
      p.tension = res.hook_load;
      p.torque = res.surface_torque;
    } else if (node == nb) {
      p.tension = op.bit_tension();
      p.torque = op.bit_torque();
      const int o = m.offsets[nb - 1];
      twist = x[5] - (x[o + 5] + x[o + 11]);
    } else {
      const ConnectionLoads<double>& L = sys.connection_loads()[node - 1];
      p.tension = L.force[2];
      p.torque = -L.moment[2];
      bending = std::hypot(L.moment[0], L.moment[1]);
      twist = x[5] - x[m.offsets[node] + 5];
    }
    const int k = contact_of_node[node];
    if (k >= 0) {
      const ContactResult& cr = sys.contact_results()[k];
      contact = cr.normal_force;
      offset = cr.offset;
      stretch = cr.md - m.node_md[node] - top_travel;
      p.side_force = contact / m.contacts[k].span.length;
    }
    p.extra = {contact, offset, twist, stretch, bending, 0.0};
    res.max_side_force = std::max(res.max_side_force, p.side_force);
    res.profile.points.push_back(std::move(p));
  }
  // The buckling state and the lateral angle from the beams' geometry (buckled_shape.h).
  std::vector<double> tension(nb + 1);
  for (int node = 0; node <= nb; ++node) tension[node] = res.profile.points[node].tension;
  std::vector<NodeGeometry> geometry = node_geometry(sys, x, tension);
  res.buckled_intervals = classify_buckling(geometry);
  for (int node = 0; node <= nb; ++node) {
    ProfilePoint& p = res.profile.points[node];
    p.buckling = geometry[node].state;
    p.extra.back() = geometry[node].angle * 180.0 / std::numbers::pi;
  }
}

// What the run's message says of the stability, and the summary's report.
std::string stability_text(const StabilityLoopOptions& opt, const StabilityLoopReport& st, EngineResult& res) {
  if (!opt.enabled) return "";
  StabilityReport& out = res.stability;
  out.perturbations = st.perturbations;
  char buf[300];
  if (!st.last.computed) {
    out.message = st.last.message.empty() ? "not analysed" : st.last.message;
    return "; stability: " + out.message;
  }
  out.computed = true;
  out.lowest_eigenvalue = st.last.eigenvalues.front();
  if (st.bound_hit)
    std::snprintf(buf, sizeof buf, "still unstable after %d perturbations (the bound, max_perturbations)",
                  st.perturbations);
  else if (st.rest_failed)
    std::snprintf(buf, sizeof buf, "the way to rest after perturbation %d failed", st.perturbations);
  else if (st.last.unstable())
    std::snprintf(buf, sizeof buf, "unstable after %d perturbations (the mode moves no frame of a contact)",
                  st.perturbations);
  else
    std::snprintf(buf, sizeof buf, "stable after %d perturbations", st.perturbations);
  out.message = buf;
  std::snprintf(buf, sizeof buf, "; stability: lowest eigenvalue %.4g N/m, %d perturbations%s", out.lowest_eigenvalue,
                st.perturbations,
                st.bound_hit || st.rest_failed || st.last.unstable() ? (" (" + out.message + ")").c_str() : "");
  return buf;
}

// Lock-up (lockup_analysis.h) into the result. A lock-up is a result: the run is then
// converged, and where it did not come to rest (no equilibrium carries the WOB) the hook
// load and surface torque are not defined (NaN, as the soft string's); the profile is the
// last state reached. Returns the message's lead.
std::string report_lockup(const LockupAnalysis& lock, bool at_rest, EngineResult& res) {
  if (!lock.computed || !lock.locked) return "";
  res.lockup = true;
  res.lockup_md = lock.md;
  if (!at_rest) {
    res.hook_load = res.surface_torque = std::numeric_limits<double>::quiet_NaN();
    res.converged = true;
  }
  char buf[300];
  std::snprintf(buf, sizeof buf, "locked up: %s%s; ", lock.message.c_str(),
                at_rest ? "" : ", no equilibrium carries the WOB: the profile is the last state reached");
  return buf;
}

// What the message says of the friction states the integration carried (if the model has any).
std::string integrated_states_note(const SystemAssembly& sys, Algorithm algorithm) {
  const int n = sys.friction_state_size();
  if (n == 0) return "";
  char buf[160];
  std::snprintf(buf, sizeof buf, "; friction states: integrated (%d per contact%s)", n,
                algorithm == Algorithm::ThreeStep ? "; the static start at the steady state" : "");
  return buf;
}

// static-newton's way to a stable rest: the plain solve, then (where the string buckles
// the solve may stall short of the unstable straight equilibrium) the stability loop on
// from there, each perturbed state brought to rest by the descent solve.
struct StaticRest {
  StaticNewtonReport last;  // of the last solve (converged, residual, message)
  int iterations = 0;       // of all solves
  std::vector<std::vector<double>> history;
  StabilityLoopReport stability;
};

StaticRest solve_to_stable_rest(const RunOptions& opt, SystemAssembly& sys, LinearSolver& solver, AlignedVector& x,
                                const std::function<void(const std::string&)>& progress) {
  StaticRest out;
  StaticNewtonOptions so;
  so.residual_tolerance = opt.integrator.residual_tol;
  so.progress = progress;
  out.last = solve_static(sys, solver, x, so);
  out.iterations = out.last.iterations;
  out.history = out.last.history;
  if (!std::isfinite(out.last.residual)) return out;
  out.stability = settle_to_stable(
      sys, x, opt.stability,
      [&](AlignedVector& xx, const StabilityAnalysis& before) {
        StaticDescentOptions descent;
        descent.residual_tolerance = so.residual_tolerance;
        descent.progress = progress;
        const double lowest = before.eigenvalues.front();
        descent.initial_shift = lowest < 0.0 ? -2.0 * lowest : std::max(lowest, 1e-3);
        out.last = solve_static_descent(sys, solver, xx, descent);
        for (auto row : out.last.history) {
          row[0] += out.iterations;
          out.history.push_back(row);
        }
        out.iterations += out.last.iterations;
        return out.last.converged;
      },
      out.last.converged);
  return out;
}

// Three-step's way to the equilibrium by static-newton's (Equilibrium::Newton): x moves
// to the stable rest it finds if it converges, and stays at the static chain's start if
// not (the integration then takes the whole way, as the paper's algorithm does). With
// friction from the beams' own motion (the first way) there is no static equilibrium to
// solve for. Returns what the run's message says of it; stability: the way's stability
// loop, left empty (no analysis, no perturbations) where x stays at the start.
std::string newton_to_equilibrium(const RunOptions& opt, bool first_way, SystemAssembly& sys, LinearSolver& solver,
                                  AlignedVector& x, StabilityLoopReport& stability,
                                  const std::function<void(const std::string&)>& progress) {
  stability = {};
  if (first_way) return "; equilibrium: by integration (friction from the motion)";
  AlignedVector solved = x;
  const StaticRest rest = solve_to_stable_rest(opt, sys, solver, solved, progress);
  char buf[240];
  if (rest.last.converged) {
    x = std::move(solved);
    stability = rest.stability;
    const int perturbations = stability.perturbations;
    std::snprintf(buf, sizeof buf, "; equilibrium: Newton, %d iterations%s, then the integration to rest",
                  rest.iterations,
                  perturbations > 0 ? (" and " + std::to_string(perturbations) + " perturbations").c_str() : "");
  } else {
    std::snprintf(buf, sizeof buf,
                  "; equilibrium: by integration (Newton did not converge in %d iterations, residual %.3g N)",
                  rest.iterations, rest.last.residual);
  }
  return buf;
}

EngineResult run_static_newton(const Operation& op, const RunOptions& opt, SystemAssembly& sys, LinearSolver& solver,
                               AlignedVector& x, const std::string& note,
                               const std::function<void(const std::string&)>& progress) {
  const int n = sys.size();
  StaticRest rest = solve_to_stable_rest(opt, sys, solver, x, progress);
  const StaticNewtonReport& sr = rest.last;
  const int iterations = rest.iterations;
  std::vector<std::vector<double>>& history = rest.history;
  const StabilityLoopReport& st = rest.stability;
  const AlignedVector zero(n, 0.0);
  EngineResult res;
  const bool finite = std::all_of(x.begin(), x.end(), [](double q) { return std::isfinite(q); });
  LockupAnalysis lock;
  if (finite) lock = analyse_lockup(sys, solver, x);
  sys.evaluate(x.data(), zero.data(), zero.data(), false, 1.0, 0.0, 0.0);
  fill_result(op, sys, x, 0.0, res);
  res.converged = sr.converged;
  char buf[200];
  std::snprintf(buf, sizeof buf, "static-newton: %d iterations, residual %.3g N", iterations, sr.residual);
  std::string text = buf + stability_text(opt.stability, st, res) + note;
  add_friction_state_note(text, *sys.model().env.friction);
  const std::string locked = report_lockup(lock, sr.converged, res);
  res.message = locked + (sr.converged || res.lockup ? text : sr.message + "; " + text);
  Series hist;
  hist.name = "kinetic-energy";
  hist.columns = {"iteration", "kinetic_energy_J", "residual_N"};  // a static solve: no kinetic energy (0)
  hist.rows = std::move(history);
  res.series.push_back(std::move(hist));
  return res;
}

// start_stability: the stability loop of the way to the start x (three-step by Newton), or
// null; its perturbations are counted with the integration's own.
EngineResult run_integration(const Operation& op, const EngineContext& ctx, const RunOptions& opt, SystemAssembly& sys,
                             LinearSolver& solver, AlignedVector& x, const std::string& note,
                             const StabilityLoopReport* start_stability) {
  const MultibodyModel& model = sys.model();
  const bool first_way = opt.model.friction_velocity == FrictionVelocity::Motion;
  AlignedVector v(model.size(), 0.0);
  IntegratorOptions integrator = opt.integrator;
  if (first_way) {
    // The paper's first way: the string moves with the operation (the held top is driven
    // at the axial speed and the rpm) and the friction takes the sliding velocity of each
    // contact from that motion. Every beam starts moving as the whole string does, along
    // the hole at its node and spinning at the rpm; the run ends at steady motion.
    set_rigid_motion(model, x, op.axial_velocity(), op.angular_velocity(), v);
    sys.set_damping_reference(v);
    integrator.steady_motion = true;
    // Steady motion ends when the top reactions stop varying, so the path matters: with
    // the steps growing after 6 iterations they grew into failures and back (the curved
    // test case's first-way rotary drilling: 8085 steps, 1914 rejected, against 737, 114).
    integrator.easy_iterations = 4;
  }
  ParkIntegrator park(sys, solver, integrator);
  IntegrationReport rep = park.run(x, v, ctx.progress);
  // A moving string (the first way) is not at rest: its stability is not the static one.
  StabilityLoopOptions stability = opt.stability;
  stability.enabled = stability.enabled && !first_way;
  StabilityLoopReport st;
  // A start the way to it found stable, confirmed at rest by one step of the integration:
  // the analysis would be repeated on the same state (0.25-0.5 s of an erd-10km operation).
  const bool start_checked = start_stability && start_stability->last.computed && !start_stability->last.unstable() &&
                             rep.converged && rep.steps == 1;
  if (start_checked)
    st = *start_stability;
  else if (rep.converged)
    st = settle_to_stable(sys, x, stability, [&](AlignedVector& xx, const StabilityAnalysis&) {
      // On to rest from the perturbed state, the history continuing in time.
      AlignedVector vv(model.size(), 0.0);
      IntegrationReport more = park.run(xx, vv, ctx.progress);
      for (auto row : more.history) {
        row[0] += rep.time;
        rep.history.push_back(row);
      }
      rep.time += more.time;
      rep.steps += more.steps;
      rep.rejected += more.rejected;
      rep.newton_iterations += more.newton_iterations;
      rep.jacobians += more.jacobians;
      rep.converged = more.converged;
      if (!more.converged) rep.message = more.message;
      v = vv;
      return more.converged;
    });
  const bool finite = std::all_of(x.begin(), x.end(), [](double q) { return std::isfinite(q); });
  LockupAnalysis lock;
  if (finite && !first_way) lock = analyse_lockup(sys, solver, x);
  // Final evaluation at the end state for the results, with the integrated friction states.
  if (sys.friction_state_size() > 0) sys.set_friction_states(park.friction_states().data(), 0.0);
  sys.evaluate(x.data(), v.data(), park.a().data(), false, 1.0, 0.0, 0.0);
  sys.set_friction_states(nullptr, 0.0);

  EngineResult res;
  fill_result(op, sys, x, first_way ? op.axial_velocity() * rep.time : 0.0, res);
  res.converged = rep.converged;
  char buf[300];
  std::snprintf(buf, sizeof buf, "%s: %ld steps (%ld rejected), %ld Newton iterations (%ld matrices), %.4g s simulated",
                algorithm_name(opt.algorithm), rep.steps, rep.rejected, rep.newton_iterations, rep.jacobians, rep.time);
  if (start_stability && !start_checked) st.perturbations += start_stability->perturbations;
  std::string text = buf + stability_text(stability, st, res) + note + integrated_states_note(sys, opt.algorithm);
  if (first_way) {
    char more[200];
    std::snprintf(more, sizeof more,
                  "; first way: over the last %.3g s the hook load varied by %.3g N, the torque by %.3g N*m",
                  integrator.steady_window, rep.hook_spread, rep.torque_spread);
    text += more;
  }
  const std::string locked = report_lockup(lock, rep.converged, res);
  res.message = locked + (rep.converged || res.lockup ? text : rep.message + "; " + text);
  Series ke;
  ke.name = "kinetic-energy";
  ke.columns = {"time_s", "kinetic_energy_J", "residual_N"};
  ke.rows = std::move(rep.history);
  res.series.push_back(std::move(ke));
  return res;
}

}  // namespace

const char* algorithm_name(Algorithm a) {
  switch (a) {
    case Algorithm::ThreeStep: return "three-step";
    case Algorithm::Dynamic: return "dynamic";
    case Algorithm::StaticNewton: return "static-newton";
  }
  return "three-step";
}

void set_rigid_motion(const MultibodyModel& m, const AlignedVector& x, double axial_velocity, double angular_velocity,
                      AlignedVector& v) {
  std::fill(v.begin(), v.end(), 0.0);
  for (int i = 0; i < m.beam_count(); ++i) {
    const int o = m.offsets[i];
    const V3<double> P{x[o], x[o + 1], x[o + 2]};
    double guess = m.node_md[i];
    const V3<double> t = i == 0 ? m.top_axis : V3<double>(m.env.well->at(m.env.well->nearest_md(P, guess)).tangent);
    for (int k = 0; k < 3; ++k) v[o + k] = axial_velocity * t[k];
    v[o + 5] = angular_velocity;  // body spin rate (the tilts a, b stay small)
  }
}

EngineResult run_operation(const Case& c, const Operation& op, const EngineContext& ctx, const RunOptions& opt) {
  const bool first_way = opt.model.friction_velocity == FrictionVelocity::Motion;
  if (first_way && opt.algorithm == Algorithm::StaticNewton)
    throw InputError(
        "models.multibody.friction_velocity: motion (friction from the beams' own motion) needs an integration "
        "(three-step or dynamic), not static-newton");

  ModelSource src;
  src.kase = &c;
  src.layout = lay_string(c, op.bit_depth);
  src.segments = segment_string(src.layout, opt.model.beams_per_joint, opt.model.max_beam_length);
  const MultibodyModel model = build_model(src, op, opt.model, ctx.contact, ctx.friction);
  SystemAssembly sys(model, ctx.threads);
  std::unique_ptr<LinearSolver> solver;
  auto plugin_solver = [&](const std::string& name) {
    return ctx.make_linear_solver ? ctx.make_linear_solver(name) : make_eigen_sparse_solver();
  };
  if (opt.linear_solver == "block-tridiagonal") {
    // The chain's own block elimination, with KLU (or whatever the host has) behind it for
    // the rare matrix it cannot solve accurately.
    std::unique_ptr<LinearSolver> fallback;
    try {
      fallback = plugin_solver("klu");
    } catch (const InputError&) {
      fallback = plugin_solver("eigen-lu");
    }  // no klu in a build without SuiteSparse
    if (!fallback) fallback = make_eigen_sparse_solver();
    solver = std::make_unique<BlockTridiagonalSolver>(sys.matrix(), ctx.threads, std::move(fallback));
    sys.set_compressed_values(false);  // the solver reads the blocks
  } else {
    try {
      solver = plugin_solver(opt.linear_solver);
    } catch (const InputError& e) {
      // One line naming the file, the key and its line, with what is there to choose.
      int line = 0;
      if (const auto it = c.models.engine_settings.find("multibody"); it != c.models.engine_settings.end())
        if (const auto p = it->second.parameters.find("linear_solver"); p != it->second.parameters.end())
          line = p->second.line;
      throw InputError(input_error_message(c.source_file.string(), line, "models.multibody.linear_solver",
                                           std::string(e.what()) + "; or block-tridiagonal (the default)"));
    }
  }
  if (!solver) throw InputError("models.multibody.linear_solver: no linear solver '" + opt.linear_solver + "'");

  AlignedVector x = model.initial_state;
  std::string note;
  if (opt.algorithm == Algorithm::ThreeStep || opt.algorithm == Algorithm::StaticNewton)
    note = start_from_static_chain(c, op, src, model, opt.model.beams_per_joint, *ctx.friction, ctx.contact, x);
  if (opt.imperfection_amplitude > 0.0) apply_imperfection(model, opt.imperfection_amplitude, opt.imperfection_seed, x);
  if (opt.algorithm == Algorithm::StaticNewton) return run_static_newton(op, opt, sys, *solver, x, note, ctx.progress);
  if (opt.algorithm == Algorithm::ThreeStep && opt.equilibrium == Equilibrium::Newton) {
    StabilityLoopReport stability;
    note += newton_to_equilibrium(opt, first_way, sys, *solver, x, stability, ctx.progress);
    return run_integration(op, ctx, opt, sys, *solver, x, note, &stability);
  }
  return run_integration(op, ctx, opt, sys, *solver, x, note, nullptr);
}

}  // namespace tdsim::multibody
