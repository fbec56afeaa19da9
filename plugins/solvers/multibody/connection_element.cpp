#include "connection_element.h"

namespace tdsim::multibody {

ConnectionElement::ConnectionElement(const ConnectionParameters& parameters, int j) : p_(&parameters), a_(j) {}

void ConnectionElement::add_forces(int beam, Eigen::Ref<Eigen::VectorXd> Q) const {
  if (beam == a_)
    for (int k = 0; k < 12; ++k) Q[k] += loads_.qa[k];
  else
    for (int k = 0; k < 6; ++k) Q[k] += loads_.qb[k];
}

void ConnectionElement::subtract_diagonal_jacobian(int beam, Eigen::MatrixXd& D) const {
  if (beam == a_)
    D.topLeftCorner(12, 12) -= jacobian_.block<12, 12>(0, 0);
  else
    D.topLeftCorner(6, 6) -= jacobian_.block<6, 6>(12, 12);
}

void ConnectionElement::subtract_coupling_jacobian(int beam, Eigen::MatrixXd& upper, Eigen::MatrixXd& lower) const {
  if (beam != a_) return;
  upper.topLeftCorner(12, 6) -= jacobian_.block<12, 6>(0, 12);
  lower.topLeftCorner(6, 12) -= jacobian_.block<6, 12>(12, 0);
}

}  // namespace tdsim::multibody
