// A Newton step taken so that the stiff elements see only what the linearisation
// predicted of them: every beam's node 2 moves along the straight line of the linearised
// step instead of the arc its frame's rotation swings it on, and a node pressed on the
// wall slides around the wall instead of along its tangent.
//
// - x + alpha dx moves node 2 (r + A(angles) (w[0..2] + L e_z)) on an arc when the frame
//   tilts by theta: its second-order shortening L theta^2 / 2 is micrometres, but the
//   connection below node 2 is stiff (EA / l_c, ~1e9 N/m) and feels it as kilonewtons of
//   force no Newton step predicted (on erd-10km a 5 mrad tilt of a 4.7 m beam: 2e5 N).
//   Here node 2's offset from its frame origin is the old offset plus its linear change,
//   and its elastic displacement w[0..2] is solved from that.
// - A node in contact moving by s around the hole on the tangent line penetrates the wall
//   by s^2 / D (0.5 mm for 1 cm in an 8.5 in hole: 50 kN at 1e8 N/m). Here its distance
//   from the centreline changes by the linear amount only and the rest of its motion
//   turns it about the centreline; node 2 of the beam above follows it by the same shift,
//   so that the connection between them sees none of it.
// - A frame that spins by phi about its own axis turns the rotation vector v of the
//   connection below it (in node 2's coordinates) exactly by R_z(-phi); the linear step
//   does so to first order only and lengthens v by phi^2 / 2 |v|. The whole string's torsion
//   is soft (GJ / L: 60 N*m/rad on 20 km), so Newton spins the lower string by tenths of a
//   radian to radians, and the stiff connections, bent with the string, felt that second
//   order as kN*m (erd-20km rotary drilling: 1208 N of a step's second-order remainder,
//   37 N with the exact turn). Here the spin's part of v's change is that exact turn, and
//   the bit's node-2 rotation (no connection below) turns with its frame the same way.
// To first order this is the step x + alpha dx.
#pragma once

#include "aligned_vector.h"
#include <vector>

#include "system_assembly.h"
#include "system_model.h"

namespace tdsim::multibody {

// A node touching the wall at the base state of the step: node index (0 = top, i = frame
// origin of beam i, beam_count = the bit) and its nearest md on the centreline.
struct WallContact {
  int node = 0;
  double md = 0.0;
};

// The nodes touching the wall in the last evaluation of sys.
std::vector<WallContact> wall_contacts(const SystemAssembly& sys);

// The step from x along dx, for any fraction alpha of it: what does not depend on alpha
// (the frames at x and x +- h dx, the linear changes of node 2's offsets and of the
// connections' rotations, the wall at the contacts) is computed once, so that a line
// search's shorter trials cost only their own part (they were half of the update's time).
// x and dx must outlive it.
class ConsistentStep {
 public:
  ConsistentStep(const MultibodyModel& model, const std::vector<WallContact>& contacts, const AlignedVector& x,
                 const AlignedVector& dx, int threads = 1);
  // out = x + alpha dx, then corrected as above (out may not alias x); the same result on
  // any number of threads.
  void apply(double alpha, AlignedVector& out) const;

 private:
  struct WallNode {  // a contact's node and the wall at it, at x
    int node = 0;
    double md = 0.0;  // its nearest md on the centreline
    V3<double> centre{}, tangent{}, old_position{}, before{};
    double r = 0.0;  // |before|: the distance from the centreline normal to it
  };
  const MultibodyModel& m_;
  const AlignedVector& x_;
  const AlignedVector& dx_;
  int threads_;
  std::vector<WallNode> wall_;
  // Per beam: node 2's offset from the frame origin at x and its rate along dx; the
  // rotation of the connection below and its rate.
  std::vector<V3<double>> node2_offset_, node2_rate_, connection_rotation_, connection_rate_;
};

// ConsistentStep(model, contacts, x, dx, threads).apply(alpha, out).
void consistent_update(const MultibodyModel& model, const std::vector<WallContact>& contacts, const AlignedVector& x,
                       const AlignedVector& dx, double alpha, AlignedVector& out, int threads = 1);

}  // namespace tdsim::multibody
