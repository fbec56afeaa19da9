// Evaluation of the whole string: residual of the equations of motion and the Newton
// matrix M + beta_v C + beta_x K on the fixed block-tridiagonal pattern.
//
// The system is a list of elements: a beam element per beam (beam_element.h: its frame,
// mass, inertia and own forces), a connection element between each pair of neighbours
// and a contact element at every contact node (force_element.h). Fork-join: the beams are
// evaluated in one parallel loop (their frames first: the other elements need them), then
// the connections and the contacts in two more, each element writing only its own slots;
// a fourth parallel loop assembles every beam's residual and matrix blocks from its own
// element and the elements that touch it, in a fixed order (the connection above, the
// connection below, then the beam's contacts in the model's order); with compressed
// values on, a fifth copies the blocks into them. No sum ever depends on the number of
// threads, so neither do the results.
//
// The matrix goes to the solver through BlockTridiagonalMatrix (block_tridiagonal_matrix.h):
// the block-tridiagonal solver factors its blocks; a compressed-column LinearSolver
// factors values(), which the evaluations write only while set_compressed_values(true).
#pragma once

#include <array>
#include <vector>

#include <Eigen/Dense>

#include "aligned_vector.h"
#include "beam_element.h"
#include "block_tridiagonal_matrix.h"
#include "connection_element.h"
#include "contact_element.h"
#include "element_outputs.h"
#include "system_model.h"

namespace tdsim::multibody {

class SystemAssembly {
 public:
  SystemAssembly(const MultibodyModel& model, int threads);
  // The elements point into the assembly (their shared settings, the beam elements).
  SystemAssembly(const SystemAssembly&) = delete;
  SystemAssembly& operator=(const SystemAssembly&) = delete;

  int size() const { return model_.size(); }
  int threads() const { return threads_; }
  const MultibodyModel& model() const { return model_; }

  // Evaluates at positions x, velocities v and accelerations a the residual
  // R = M a + k(x, v) - Q(x, v) (zero on the held coordinates) and, with matrix, the
  // Newton matrix alpha_m M + beta_v C + beta_x K (C = -dQ/dv, K = -dQ/dx of the stiff
  // forces; identity on the held coordinates). Without matrix the element forces are
  // evaluated on doubles only.
  void evaluate(const double* x, const double* v, const double* a, bool matrix, double alpha_m, double beta_v,
                double beta_x);

  const AlignedVector& residual() const { return residual_; }

  // The Newton matrix of the last matrix evaluation, block by block: what the
  // block-tridiagonal solver factors (block_tridiagonal_matrix.h).
  const BlockTridiagonalMatrix& matrix() const { return matrix_; }
  // Its blocks (i, i), (i, i+1) and (i+1, i). The couplings are nonzero only on the 6
  // frame coordinates of beam i + 1 (columns of upper_block, rows of lower_block).
  const Eigen::MatrixXd& diagonal_block(int i) const { return matrix_.diagonal(i); }
  const Eigen::MatrixXd& upper_block(int i) const { return matrix_.upper(i); }
  const Eigen::MatrixXd& lower_block(int i) const { return matrix_.lower(i); }
  // The same matrix in compressed columns, for a compressed-column LinearSolver: pattern
  // col_ptr / row_index (rows sorted within each column), values written by every matrix
  // evaluation while set_compressed_values(true) (the default). The block-tridiagonal
  // solver reads the blocks, so with it set_compressed_values(false): values() is then
  // empty and the evaluations skip the copy (7.5 MB per evaluation on erd-10km, a third
  // of the assembly); its rare fallback writes the values from matrix() itself.
  const std::vector<int>& col_ptr() const { return matrix_.col_ptr(); }
  const std::vector<int>& row_index() const { return matrix_.row_index(); }
  const AlignedVector& values() const { return values_; }
  void set_compressed_values(bool each_evaluation);

  // Generalised forces Q of the last evaluation (all applied and internal forces).
  const AlignedVector& forces() const { return forces_; }
  // (from the last evaluation's mass matrix: not after a static one)
  double kinetic_energy(const double* v) const;
  double strain_energy(const double* x) const;
  // The force needed at the held top (6: force, then generalised moment on the angles).
  const std::array<double, 6>& top_reaction() const { return top_reaction_; }
  // Max over the free beams of |force| and |moment| / beam length of Q + c_ext M v: the
  // out-of-balance static force (all forces but inertia and the artificial external
  // damping; the other damping forces vanish at rest), N.
  double force_residual(const double* v) const;

  // The elements' outputs of the last evaluation, by connection and by contact.
  using ConnectionLoadsView = ElementOutputs<ConnectionElement, ConnectionLoads<double>, &ConnectionElement::loads>;
  using ContactResultsView = ElementOutputs<ContactElement, ContactResult, &ContactElement::result>;
  ConnectionLoadsView connection_loads() const { return ConnectionLoadsView(connections_); }
  ContactResultsView contact_results() const { return ContactResultsView(contacts_); }
  // The artificial external damping acts on the velocities relative to these (default
  // zero): the first way of friction moves the whole string with the operation, and the
  // damping must not resist that motion, only the motion about it. With a reference the
  // damping acts on the frames only (the frame block of the mass matrix): a bent beam
  // turning in a curved hole keeps its shape in space by modal coordinates that turn
  // backwards in its frame, a motion the damping must not resist either (the structural
  // damping still damps the modes).
  void set_damping_reference(AlignedVector v) { damping_reference_ = std::move(v); }
  // Adds d[k] to the diagonal entry of coordinate k of the last matrix evaluation (blocks
  // and compressed values alike; the held coordinates keep their identity rows).
  void add_to_diagonal(const std::vector<double>& d);
  // With friction output on, each evaluation also keeps the friction's generalised
  // forces per contact (friction_forces), for the static descent's energy estimate.
  void set_friction_output(bool on) { contact_settings_.friction_output = on; }
  std::vector<std::vector<double>> friction_forces() const;
  // Work of the friction forces f (per contact, as friction_forces) along a step.
  double friction_work(const std::vector<std::vector<double>>& f, const AlignedVector& step) const;
  // Friction as a dead load in the matrix evaluations (ContactEnvironment::
  // friction_as_dead_load; the residual is the same): the stability analysis's stiffness.
  void set_friction_as_dead_load(bool on) { env_.friction_as_dead_load = on; }
  // Friction states (friction_state_update.h): state_size() per contact, contact-major.
  // Default (and after set_friction_states(nullptr, 0)): the steady state, as the
  // quasi-static algorithms need. With a predictor, each evaluation solves every contact's
  // states for z = predictor + beta g (beta = 0: the predictor's states as given) and
  // keeps them in friction_states(); the matrix carries their derivatives.
  int friction_state_size() const { return contact_settings_.state_size; }
  void set_friction_states(const double* predictor, double beta);
  bool friction_states_integrated() const { return contact_settings_.states_on; }
  const AlignedVector& friction_states() const { return contact_settings_.solved; }
  // The model's initial states of every contact.
  AlignedVector initial_friction_states() const;

  // Element Jacobians of the last matrix evaluation, beta_v dQ/dv + beta_x dQ/dx (tests:
  // beta_v = 0, beta_x = 1 gives dQ/dx, and the other way round dQ/dv).
  const Eigen::Matrix<double, 18, 18>& connection_jacobian(int j) const { return connections_[j].jacobian(); }
  const Eigen::MatrixXd& contact_jacobian(int k) const { return contacts_[k].jacobian(); }
  const AlignedVector& contact_q(int k) const { return contacts_[k].forces(); }

 private:
  void evaluate_beams();
  void evaluate_connections(const ElementInput& in);
  void evaluate_contacts(const ElementInput& in);
  void assemble(const double* a, bool matrix, double alpha_m, double beta_v, double beta_x);

  const MultibodyModel& model_;
  ContactEnvironment env_;  // the model's, with this assembly's friction_as_dead_load
  int threads_;
  std::vector<BeamElement> beams_;
  std::vector<ConnectionElement> connections_;
  std::vector<ContactElement> contacts_;
  ContactSettings contact_settings_;
  // Per beam, the force elements that touch it (the order of its sums) and those that
  // couple it to the next beam.
  std::vector<std::vector<const ForceElement*>> touching_, coupling_;
  BlockTridiagonalMatrix matrix_;
  AlignedVector values_;  // compressed columns of matrix_ (empty unless compressed_each_evaluation_)
  bool compressed_each_evaluation_ = true;
  AlignedVector residual_, forces_;
  std::array<double, 6> top_reaction_{};
  // The evaluation in progress (what the beam elements share): positions, velocities,
  // whether it is static (v = a = 0, no mass or damping term in the matrix), the damping.
  BeamEvaluation beam_eval_;
  ElementInput element_input_;
  AlignedVector damping_reference_;
};

}  // namespace tdsim::multibody
