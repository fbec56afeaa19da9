#include "beam_element.h"

namespace tdsim::multibody {

BeamElement::BeamElement(const FlexibleBeam& beam, int offset)
    : beam_(&beam), offset_(offset), own_(Eigen::VectorXd::Zero(beam.size())) {}

void BeamElement::set_node2_loads(const V3<double>& force, const V3<double>& moment) {
  node2_force_ = &force;
  node2_moment_ = &moment;
}

}  // namespace tdsim::multibody
