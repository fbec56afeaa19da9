// A Newton step taken so that every beam's node 2 moves along the straight line of the
// linearised step instead of the arc its frame's rotation swings it on.
//
// x + alpha dx moves node 2 (r + A(angles) (w[0..2] + L e_z)) on an arc when the frame
// tilts by theta: its second-order shortening L theta^2 / 2 is micrometres, but the
// connection below node 2 is stiff (EA / l_c, ~1e9 N/m) and feels it as kilonewtons of
// force no Newton step predicted (on erd-10km a 5 mrad tilt of a 4.7 m beam: 2e5 N). Here
// node 2's offset from the new frame origin is the old offset plus its linear change, and
// node 2's elastic displacement w[0..2] is solved from it: to first order the same step,
// without the arc.
#pragma once

#include <vector>

#include "system_model.h"

namespace tdsim::multibody {

// out = x + alpha dx, then w[0..2] of every beam corrected as above (out may not alias x).
void consistent_update(const MultibodyModel& model, const std::vector<double>& x, const std::vector<double>& dx,
                       double alpha, std::vector<double>& out);

}  // namespace tdsim::multibody
