#include "contact_element.h"

namespace tdsim::multibody {

ContactElement::ContactElement(const ContactSite& site, int index, ContactSettings& settings)
    : site_(&site),
      index_(index),
      settings_(&settings),
      md_guess_(site.md),
      q_(size(), 0.0),
      jacobian_(Eigen::MatrixXd::Zero(size(), size())),
      friction_q_(size(), 0.0) {}

void ContactElement::add_forces(int, Eigen::Ref<Eigen::VectorXd> Q) const {
  for (int k = 0; k < size(); ++k) Q[k] += q_[k];
}

void ContactElement::subtract_diagonal_jacobian(int, Eigen::MatrixXd& D) const {
  if (site_->node == 1)
    D.topLeftCorner(6, 6) -= jacobian_;
  else
    D.topLeftCorner(12, 12) -= jacobian_;
}

}  // namespace tdsim::multibody
