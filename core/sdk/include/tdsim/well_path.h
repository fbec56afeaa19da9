// The well's centreline: minimum-curvature survey interpolation.
//
// Coordinates: position = (north, east, tvd) in metres from the surface location, tvd
// down positive (CASE-FORMAT.md). Each survey interval is a circular arc (minimum
// curvature), so the centreline is tangent-continuous with piecewise-constant curvature:
// the same path the soft-string model integrates along and the smooth axis of the
// multibody contact cylinders.
#pragma once

#include <vector>

#include "tdsim/vec3.h"

namespace tdsim {

struct SurveyStation {
  double md = 0.0;           // m
  double inclination = 0.0;  // rad, 0 = vertical down
  double azimuth = 0.0;      // rad, from north towards east
};

struct WellPoint {
  double md = 0.0;
  Vec3 position{};           // north, east, tvd (m)
  Vec3 tangent{};            // unit, towards increasing md
  Vec3 curvature_vector{};   // d tangent / d md (1/m); |.| = curvature
  double inclination = 0.0;  // rad
  double azimuth = 0.0;      // rad in [0, 2 pi)
  double curvature = 0.0;    // 1/m
};

// The natural coordinate system of the paper's section 3.2.1 at a point of the centreline:
// z against the direction of increasing depth (z = -tangent), x = Z0 x z normalised (Z0
// the global vertical up axis; where the product vanishes x = X0 = north), y = z x x.
// With Z0 = (0, 0, -1) in (north, east, tvd), x = (-sin azi, cos azi, 0): horizontal, to
// the right of the heading. "Vanishes" is |Z0 x z| = sin(inc) <= 1e-9; there x is north
// made normal to z (north itself on a vertical tangent). (x, y, z) is right-handed.
struct NaturalFrame {
  Vec3 x{}, y{}, z{};
};

class WellPath {
 public:
  WellPath() = default;
  // stations: md strictly increasing (validated by the case loader; InputError here too,
  // as for non-finite values and an interval that reverses direction). origin: position of
  // the first station (north, east, tvd); the first md need not be 0.
  explicit WellPath(std::vector<SurveyStation> stations, Vec3 origin = {0.0, 0.0, 0.0});

  const std::vector<SurveyStation>& stations() const { return stations_; }
  // Position of every station, by minimum curvature.
  const std::vector<Vec3>& station_positions() const { return positions_; }
  double first_md() const;
  double last_md() const;
  // Dogleg angle (rad) of interval i (between stations i and i+1).
  double dogleg(std::size_t interval) const;

  // The centreline at any md; beyond the ends it continues along the end tangents. In an
  // interval the point is on the exact arc (tangent = slerp of the station tangents by
  // the arc fraction, curvature = dogleg / interval length); no allocation, O(log n).
  WellPoint at(double md) const;
  NaturalFrame natural_frame(double md) const;

  // The md of the point of the centreline nearest to p, found by Newton on md started
  // from md_guess (the nearest point barely moves between calls, so this converges in a
  // couple of iterations). Converges to 1e-10 m; the result is a local minimum of the
  // distance and is clamped to [first_md - m, last_md + m], m = 0.1 (last - first) + 100 m
  // (points beyond the ends project onto the straight extensions). Where Newton has no
  // clear slope (near a centre of curvature) it falls back to bracketing and bisection.
  double nearest_md(const Vec3& p, double md_guess) const;

  // Index of the interval containing md (clamped to the valid range).
  std::size_t interval_at(double md) const;

 private:
  // at(md), with the inclination and azimuth (two atan2) only if angles: nearest_md's
  // Newton steps need the position, tangent and curvature only.
  WellPoint point_at(double md, bool angles) const;

  std::vector<SurveyStation> stations_;
  std::vector<Vec3> positions_;
  std::vector<Vec3> tangents_;
  std::vector<double> doglegs_;
};

// Unit tangent of inclination/azimuth.
Vec3 tangent_of(double inclination, double azimuth);

}  // namespace tdsim
