#include "system_assembly.h"

#include "bit_load_stiffness.h"

#include <algorithm>
#include <cmath>

#include <omp.h>

namespace tdsim::multibody {

namespace {

std::vector<int> beam_sizes(const MultibodyModel& m) {
  std::vector<int> sizes;
  for (const FlexibleBeam& b : m.beams) sizes.push_back(b.size());
  return sizes;
}

}  // namespace

SystemAssembly::SystemAssembly(const MultibodyModel& model, int threads)
    : model_(model), env_(model.env), threads_(std::max(1, threads)), matrix_(beam_sizes(model)) {
  const int nb = model_.beam_count();
  const int n = model_.size();
  values_.assign(matrix_.nonzeros(), 0.0);
  residual_.assign(n, 0.0);
  forces_.assign(n, 0.0);
  beams_.reserve(nb);
  for (int i = 0; i < nb; ++i) beams_.emplace_back(model_.beams[i], model_.offsets[i]);
  beams_.back().set_node2_loads(model_.bit_force, model_.bit_moment);  // dead loads at the bit
  connections_.reserve(model_.connections.size());
  for (std::size_t j = 0; j < model_.connections.size(); ++j)
    connections_.emplace_back(model_.connections[j], static_cast<int>(j));
  const std::size_t nc = model_.contacts.size();
  contact_settings_.env = &env_;
  contact_settings_.state_size = model_.env.friction ? model_.env.friction->state_size() : 0;
  contact_settings_.predictor.assign(nc * contact_settings_.state_size, 0.0);
  contact_settings_.solved = contact_settings_.predictor;
  contacts_.reserve(nc);
  for (std::size_t k = 0; k < nc; ++k)
    contacts_.emplace_back(model_.contacts[k], static_cast<int>(k), contact_settings_);
  // The fixed order of every beam's sums: the connection above (its b side), the
  // connection below (its a side), then the beam's contacts in the model's order.
  touching_.resize(nb);
  coupling_.resize(nb);
  for (const ConnectionElement& c : connections_) {
    const int j = static_cast<int>(&c - connections_.data());
    coupling_[j].push_back(&c);
  }
  for (int i = 0; i < nb; ++i) {
    if (i > 0) touching_[i].push_back(&connections_[i - 1]);
    if (i < static_cast<int>(connections_.size())) touching_[i].push_back(&connections_[i]);
  }
  for (const ContactElement& c : contacts_) touching_[c.beam()].push_back(&c);
  element_input_.beams = &beams_;
  beam_eval_.damping_reference = &damping_reference_;
}

void SystemAssembly::set_compressed_values(bool each_evaluation) {
  compressed_each_evaluation_ = each_evaluation;
  // Written only while a compressed-column solver needs them; the memory goes otherwise.
  if (each_evaluation)
    values_.assign(matrix_.nonzeros(), 0.0);
  else
    AlignedVector().swap(values_);
}

// One loop per kind of element, each work-shared with a barrier after it; the element's
// evaluation inlines into its loop (beam_element.h says why that matters).
void SystemAssembly::evaluate_beams() {
  const int nb = static_cast<int>(beams_.size());
#pragma omp for schedule(static)
  for (int i = 0; i < nb; ++i) beams_[i].evaluate(beam_eval_);
}

void SystemAssembly::evaluate_connections(const ElementInput& in) {
  const int nconn = static_cast<int>(connections_.size());
#pragma omp for schedule(static)
  for (int j = 0; j < nconn; ++j) connections_[j].evaluate(in);
}

void SystemAssembly::evaluate_contacts(const ElementInput& in) {
  const int nc = static_cast<int>(contacts_.size());
#pragma omp for schedule(static)
  for (int k = 0; k < nc; ++k) contacts_[k].evaluate(in);
}

void SystemAssembly::assemble(const double* a, bool matrix, double alpha_m, double beta_v, double beta_x) {
  const int nb = static_cast<int>(beams_.size());
#pragma omp for schedule(static)
  for (int i = 0; i < nb; ++i) {
    const BeamElement& beam = beams_[i];
    const int o = beam.offset(), ni = beam.size();
    Eigen::Map<Eigen::VectorXd> Q(forces_.data() + o, ni);
    Q = beam.own_forces();
    for (const ForceElement* e : touching_[i]) e->add_forces(i, Q);
    double* R = residual_.data() + o;
    beam.residual(a + o, Q.data(), beam_eval_.at_rest, R);
    if (i == 0) {
      for (int k = 0; k < 6; ++k) {
        top_reaction_[k] = R[k];
        R[k] = 0.0;
      }
    }
    if (!matrix) continue;
    Eigen::MatrixXd& D = matrix_.diagonal(i);
    beam.matrix(beam_eval_, alpha_m, beta_v, beta_x, D);
    // The dead loads at the bit are fixed in space, but their lever arm turns with the last
    // beam: their stiffness (bit_load_stiffness.h) belongs in the matrix as much as the
    // beams' own (without it Newton's steps are off by it under a large WOB, and the
    // stability analysis saw a twist of the whole string as unstable).
    if (i == nb - 1 && beta_x != 0.0) D.topLeftCorner(12, 12) += beta_x * bit_load_stiffness(model_, beam_eval_.x + o);
    for (const ForceElement* e : touching_[i]) e->subtract_diagonal_jacobian(i, D);
    if (i + 1 < nb) {
      matrix_.upper(i).setZero();
      matrix_.lower(i).setZero();
      for (const ForceElement* e : coupling_[i]) e->subtract_coupling_jacobian(i, matrix_.upper(i), matrix_.lower(i));
    }
    if (i == 0) {  // held frame: identity rows and columns
      D.topRows(6).setZero();
      D.leftCols(6).setZero();
      for (int k = 0; k < 6; ++k) D(k, k) = 1.0;
      if (nb > 1) {
        matrix_.upper(0).topRows(6).setZero();
        matrix_.lower(0).leftCols(6).setZero();
      }
    }
  }
  if (!matrix || !compressed_each_evaluation_) return;  // (the same on every thread: no thread skips a barrier)
    // (barrier: block column j holds the coupling block (j-1, j) of beam j - 1's assembly)
#pragma omp for schedule(static)
  for (int j = 0; j < nb; ++j) matrix_.write_compressed_columns(j, values_.data());
}

void SystemAssembly::add_to_diagonal(const std::vector<double>& d) {
  for (int j = 0; j < matrix_.block_count(); ++j) {
    const int o = matrix_.offset(j);
    for (int k = j == 0 ? 6 : 0; k < matrix_.block_size(j); ++k) {
      matrix_.diagonal(j)(k, k) += d[o + k];
      if (compressed_each_evaluation_) values_[matrix_.diagonal_position(o + k)] += d[o + k];
    }
  }
}

std::vector<std::vector<double>> SystemAssembly::friction_forces() const {
  std::vector<std::vector<double>> f;
  f.reserve(contacts_.size());
  for (const ContactElement& c : contacts_) f.push_back(c.friction_forces());
  return f;
}

double SystemAssembly::friction_work(const std::vector<std::vector<double>>& f, const AlignedVector& step) const {
  double w = 0.0;
  for (std::size_t k = 0; k < f.size(); ++k) {
    const int o = model_.offsets[model_.contacts[k].beam];
    for (std::size_t i = 0; i < f[k].size(); ++i) w += f[k][i] * step[o + i];
  }
  return w;
}

void SystemAssembly::set_friction_states(const double* predictor, double beta) {
  ContactSettings& s = contact_settings_;
  s.states_on = predictor != nullptr && s.state_size > 0;
  s.state_beta = beta;
  if (s.states_on) {
    std::copy(predictor, predictor + s.predictor.size(), s.predictor.begin());
    std::copy(s.predictor.begin(), s.predictor.end(), s.solved.begin());
  }
}

AlignedVector SystemAssembly::initial_friction_states() const {
  const int state_size = contact_settings_.state_size;
  AlignedVector z(contact_settings_.predictor.size(), 0.0);
  for (std::size_t k = 0; k < model_.contacts.size() && state_size > 0; ++k)
    model_.env.friction->initial_state(z.data() + k * state_size);
  return z;
}

void SystemAssembly::evaluate(const double* x, const double* v, const double* a, bool matrix, double alpha_m,
                              double beta_v, double beta_x) {
  beam_eval_.x = x;
  beam_eval_.v = v;
  beam_eval_.external_damping = model_.external_damping;  // (the model's: a caller may change it)
  beam_eval_.at_rest = damping_reference_.empty() && std::all_of(v, v + size(), [](double z) { return z == 0.0; }) &&
                       std::all_of(a, a + size(), [](double z) { return z == 0.0; });
  beam_eval_.mass_in_matrix = !beam_eval_.at_rest || (matrix && (alpha_m != 0.0 || beta_v != 0.0));
  element_input_.x = x;
  element_input_.v = v;
  element_input_.jacobian = matrix;
  element_input_.beta_v = beta_v;
  element_input_.beta_x = beta_x;
  // One parallel region; the loops inside are work-shared with a barrier after each, so
  // the connections and contacts start when every beam has its frame, and the assembly
  // when every element has written its slots.
#pragma omp parallel num_threads(threads_) if (threads_ > 1)
  {
    evaluate_beams();
    evaluate_connections(element_input_);
    evaluate_contacts(element_input_);
    assemble(a, matrix, alpha_m, beta_v, beta_x);
  }
}

double SystemAssembly::kinetic_energy(const double* v) const {
  double e = 0.0;  // fixed order
  for (const BeamElement& b : beams_) b.add_kinetic_energy(v + b.offset(), e);
  return e;
}

double SystemAssembly::strain_energy(const double* x) const {
  double e = 0.0;
  for (int i = 0; i < model_.beam_count(); ++i) e += model_.beams[i].strain_energy(x + model_.offsets[i]);
  return e;
}

double SystemAssembly::force_residual(const double* v) const {
  double r = 0.0;
  for (int i = 0; i < model_.beam_count(); ++i) {
    const int o = model_.offsets[i];
    Eigen::VectorXd damp = Eigen::VectorXd::Zero(model_.beams[i].size());
    // (at rest: v = 0, no mass matrix)
    if (!beam_eval_.at_rest) beams_[i].add_external_damping(beam_eval_, v, 1.0, damp);
    if (i > 0) {
      const double f = Eigen::Vector3d(forces_[o] + damp[0], forces_[o + 1] + damp[1], forces_[o + 2] + damp[2]).norm();
      const double mo =
          Eigen::Vector3d(forces_[o + 3] + damp[3], forces_[o + 4] + damp[4], forces_[o + 5] + damp[5]).norm();
      r = std::max({r, f, mo / model_.beams[i].length()});
    }
  }
  return r;
}

}  // namespace tdsim::multibody
