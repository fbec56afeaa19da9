// The interface of the elements that act between beams or on one beam's node: the
// connections (connection_element.h) and the wellbore contacts (contact_element.h), in
// the manner of MBDyn's elements. An element evaluates itself at the state of the system
// (its generalised forces Q on the coordinates it couples and, when asked, its Jacobian
// beta_v dQ/dv + beta_x dQ/dx), keeping the results in its own slots; the assembly then
// adds them into the rows and blocks of the beams it couples, beam by beam, in a fixed
// order (system_assembly.h). The beams' own forces and their mass are the beam elements'
// (beam_element.h), which own the beams' rows.
//
// Evaluation and assembly are split so that the elements can be evaluated in parallel
// (each writes only its own slots) and the sums of every beam's row still run in one
// order whatever the number of threads.
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "beam_element.h"
#include "dual.h"

namespace tdsim::multibody {

// What an element reads: the state of the whole system and the beam elements evaluated
// at it (their frames: the connections and contacts are evaluated after the beams).
struct ElementInput {
  const double* x = nullptr;  // positions, all coordinates
  const double* v = nullptr;  // velocities
  const std::vector<BeamElement>* beams = nullptr;
  bool jacobian = false;  // also beta_v dQ/dv + beta_x dQ/dx
  double beta_v = 0.0, beta_x = 0.0;
};

class ForceElement {
 public:
  virtual ~ForceElement() = default;

  virtual void evaluate(const ElementInput& in) = 0;
  // Adds the element's generalised forces on beam `beam` (one it couples) to Q, that
  // beam's coordinates.
  virtual void add_forces(int beam, Eigen::Ref<Eigen::VectorXd> Q) const = 0;
  // The Newton matrix carries -dQ: subtracts the element's Jacobian block (beam, beam)
  // from that beam's diagonal block D.
  virtual void subtract_diagonal_jacobian(int beam, Eigen::MatrixXd& D) const = 0;
  // For an element that couples beam and beam + 1: subtracts its blocks (beam, beam + 1)
  // from upper and (beam + 1, beam) from lower. Nothing for a one-beam element.
  virtual void subtract_coupling_jacobian(int beam, Eigen::MatrixXd& upper, Eigen::MatrixXd& lower) const = 0;
};

// The Newton matrix needs only the combination beta_v dQ/dv + beta_x dQ/dx: seeding
// coordinate i with the derivative beta_x and its velocity with beta_v in the same slot
// gives that combination directly, exactly, with half the derivatives of seeding them
// apart (positions and velocities of one step move together: dx = beta_x da, dv = beta_v da).
template <int N>
void seed(Dual<N>* x_out, Dual<N>* v_out, const double* x, const double* v, int count, int first_index, double beta_x,
          double beta_v) {
  for (int i = 0; i < count; ++i) {
    x_out[i] = Dual<N>(x[i]);
    x_out[i].d[first_index + i] = beta_x;
    v_out[i] = Dual<N>(v[i]);
    v_out[i].d[first_index + i] = beta_v;
  }
}

}  // namespace tdsim::multibody
