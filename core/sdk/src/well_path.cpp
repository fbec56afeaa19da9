// Minimum-curvature well path: station positions, and the circular arc of every survey
// interval evaluated exactly at any md (see well_path.h).
#include "tdsim/well_path.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <utility>

#include "tdsim/errors.h"

namespace tdsim {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// sin(x)/x, exact to double precision for every x (the series below 1e-4 has an error of
// x^4/120 < 1e-18 relative).
double sinc(double x) {
  if (std::abs(x) < 1e-4) return 1.0 - x * x / 6.0;
  return std::sin(x) / x;
}

// The minimum-curvature ratio factor 2/dl tan(dl/2) = tan(h)/h with h = dl/2. tan(h)/h has
// no cancellation, only the 0/0 at dl = 0: below 1e-4 the series 1 + h^2/3 + 2 h^4/15
// (next term 17 h^6/315 < 1e-25) takes over.
double ratio_factor(double dogleg) {
  const double h = 0.5 * dogleg;
  if (h < 1e-4) {
    const double h2 = h * h;
    return 1.0 + h2 / 3.0 + 2.0 * h2 * h2 / 15.0;
  }
  return std::tan(h) / h;
}

// Dogleg between unit vectors: atan2(|t1 x t2|, t1 . t2) keeps full relative accuracy at
// small angles (acos of the dot product loses half the digits there) and near pi.
double angle_between(const Vec3& t1, const Vec3& t2) { return std::atan2(norm(cross(t1, t2)), dot(t1, t2)); }

// Inclination in [0, pi] and azimuth in [0, 2 pi) of a unit vector; the azimuth of a
// vertical vector is 0 (the horizontal part below 1e-14 is round-off of an interpolation
// that starts or ends vertical, not a direction).
void inclination_azimuth(const Vec3& t, double& inclination, double& azimuth) {
  const double horizontal = std::sqrt(t[0] * t[0] + t[1] * t[1]);
  inclination = std::atan2(horizontal, t[2]);
  if (horizontal < 1e-14) {
    azimuth = 0.0;
    return;
  }
  azimuth = std::atan2(t[1], t[0]);
  if (azimuth < 0.0) azimuth += kTwoPi;
  if (azimuth >= kTwoPi) azimuth = 0.0;  // -tiny + 2 pi rounds to 2 pi
}

}  // namespace

Vec3 tangent_of(double inclination, double azimuth) {
  const double s = std::sin(inclination);
  return {s * std::cos(azimuth), s * std::sin(azimuth), std::cos(inclination)};
}

WellPath::WellPath(std::vector<SurveyStation> stations, Vec3 origin) : stations_(std::move(stations)) {
  const std::size_t n = stations_.size();
  tangents_.reserve(n);
  positions_.reserve(n);
  doglegs_.reserve(n > 0 ? n - 1 : 0);
  for (std::size_t i = 0; i < n; ++i) {
    const SurveyStation& st = stations_[i];
    if (!std::isfinite(st.md) || !std::isfinite(st.inclination) || !std::isfinite(st.azimuth)) {
      std::ostringstream msg;
      msg << "well.survey[" << i << "]: md, inclination and azimuth must be finite";
      throw InputError(msg.str());
    }
    if (i > 0 && !(st.md > stations_[i - 1].md)) {
      std::ostringstream msg;
      msg << "well.survey[" << i << "].md: must be greater than the previous station's md (" << stations_[i - 1].md
          << " m)";
      throw InputError(msg.str());
    }
    tangents_.push_back(tangent_of(st.inclination, st.azimuth));
  }
  if (n == 0) return;
  positions_.push_back(origin);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Vec3& t1 = tangents_[i];
    const Vec3& t2 = tangents_[i + 1];
    const double dl = angle_between(t1, t2);
    // A reversal has no unique shortest arc (every plane through t1 holds one).
    if (dl > std::numbers::pi - 1e-6) {
      std::ostringstream msg;
      msg << "well.survey[" << i + 1 << "]: the direction reverses between md " << stations_[i].md << " m and "
          << stations_[i + 1].md << " m: the minimum-curvature arc is undefined";
      throw InputError(msg.str());
    }
    doglegs_.push_back(dl);
    const double half_length = 0.5 * (stations_[i + 1].md - stations_[i].md);
    positions_.push_back(positions_[i] + (half_length * ratio_factor(dl)) * (t1 + t2));
  }
}

double WellPath::first_md() const { return stations_.empty() ? 0.0 : stations_.front().md; }

double WellPath::last_md() const { return stations_.empty() ? 0.0 : stations_.back().md; }

double WellPath::dogleg(std::size_t interval) const { return doglegs_.at(interval); }

std::size_t WellPath::interval_at(double md) const {
  const std::size_t n = stations_.size();
  if (n < 2) return 0;
  // First station with md > query; the interval starts one before it.
  const auto it = std::upper_bound(stations_.begin(), stations_.end(), md,
                                   [](double value, const SurveyStation& s) { return value < s.md; });
  const std::size_t after = static_cast<std::size_t>(it - stations_.begin());
  if (after == 0) return 0;
  return std::min(after - 1, n - 2);
}

WellPoint WellPath::at(double md) const { return point_at(md, true); }

WellPoint WellPath::point_at(double md, bool angles) const {
  WellPoint point;
  point.md = md;
  const std::size_t n = stations_.size();
  if (n == 0) {
    // A default path: vertical from the surface.
    point.position = {0.0, 0.0, md};
    point.tangent = {0.0, 0.0, 1.0};
    return point;
  }
  // Straight extensions beyond the ends (and a single-station path is a straight line).
  const bool before = md < stations_.front().md;
  if (before || n == 1 || md > stations_.back().md) {
    const std::size_t end = (before || n == 1) ? 0 : n - 1;
    point.tangent = tangents_[end];
    point.position = positions_[end] + (md - stations_[end].md) * point.tangent;
    if (angles) inclination_azimuth(point.tangent, point.inclination, point.azimuth);
    return point;
  }

  const std::size_t i = interval_at(md);
  const Vec3& u = tangents_[i];
  const double length = stations_[i + 1].md - stations_[i].md;
  const double s = md - stations_[i].md;
  const double dl = doglegs_[i];
  const double kappa = dl / length;

  // The arc lies in the plane of t1 and t2: t(s) = cos(k s) u + sin(k s) w with w the unit
  // vector of that plane normal to u on the side of t2 (the slerp of t1, t2 by the arc
  // fraction). w is the part of t2 - t1 normal to u: its error is eps/dl, but every term it
  // enters carries sin(k s) <= dl, so the result keeps full precision for any dogleg.
  Vec3 w{0.0, 0.0, 0.0};
  if (dl > 0.0) {
    const Vec3 d = tangents_[i + 1] - u;
    const Vec3 normal = d - dot(d, u) * u;
    const double normal_length = norm(normal);
    if (normal_length > 0.0) w = (1.0 / normal_length) * normal;
  }
  // With h = k s / 2: sin(k s) = 2 sin h cos h, 1 - cos(k s) = 2 sin^2 h, and the position
  // c(s) = c_i + sin(k s)/k u + (1 - cos(k s))/k w, written with sinc so that k -> 0 is exact.
  const double h = 0.5 * kappa * s;
  const double sh = std::sin(h);
  const double ch = std::cos(h);
  const double sin_ks = 2.0 * sh * ch;
  const double cos_ks = 1.0 - 2.0 * sh * sh;
  const double sinc_h = sinc(h);
  const double along = s * ch * sinc_h;   // sin(k s) / k
  const double across = s * sh * sinc_h;  // (1 - cos(k s)) / k
  point.position = positions_[i] + along * u + across * w;
  point.tangent = cos_ks * u + sin_ks * w;
  point.curvature_vector = kappa * ((-sin_ks) * u + cos_ks * w);
  point.curvature = kappa;
  if (angles) inclination_azimuth(point.tangent, point.inclination, point.azimuth);
  return point;
}

NaturalFrame WellPath::natural_frame(double md) const {
  NaturalFrame frame;
  const Vec3 t = at(md).tangent;
  frame.z = -1.0 * t;
  // Z0 = global vertical up = (0, 0, -1) in (north, east, tvd); Z0 x z = (-tE, tN, 0) =
  // sin(inc) (-sin azi, cos azi, 0): horizontal, to the right of the well's direction.
  const Vec3 z0{0.0, 0.0, -1.0};
  const Vec3 x = cross(z0, frame.z);
  const double x_length = norm(x);
  // Below sin(inc) = 1e-9 the product is too small to give a direction: the paper's X0 =
  // north, made normal to z (for a vertical z it is north itself).
  if (x_length > 1e-9) {
    frame.x = (1.0 / x_length) * x;
  } else {
    const Vec3 x0{1.0, 0.0, 0.0};
    const Vec3 projected = x0 - dot(x0, frame.z) * frame.z;
    frame.x = (1.0 / norm(projected)) * projected;
  }
  frame.y = cross(frame.z, frame.x);
  return frame;
}

double WellPath::nearest_md(const Vec3& p, double md_guess) const {
  // Search range: the path plus a margin on its straight extensions (points beyond the
  // ends project onto them); the answer is clamped to it.
  const double span = last_md() - first_md();
  const double margin = 0.1 * span + 100.0;
  const double lo = first_md() - margin;
  const double hi = last_md() + margin;
  constexpr double kTolerance = 1e-10;  // m of md

  // f(s) = (p - c(s)) . t(s) = -1/2 d|p - c|^2/ds: zero at the nearest point, decreasing
  // through it (f' = -1 + (p - c) . dt/ds < 0 at a minimum of the distance).
  auto evaluate = [&](double s, double& f, double& df) {
    const WellPoint wp = point_at(s, false);
    const Vec3 r = p - wp.position;
    f = dot(r, wp.tangent);
    df = -1.0 + dot(r, wp.curvature_vector);
  };

  double f = 0.0;
  double df = 0.0;
  const double start = std::clamp(std::isfinite(md_guess) ? md_guess : first_md(), lo, hi);

  // Plain Newton: from a good guess, two or three steps. It is trusted only while f' is
  // clearly negative (far from a centre of curvature, where the distance is flat).
  double s = start;
  for (int iteration = 0; iteration < 30; ++iteration) {
    evaluate(s, f, df);
    if (!(df < -1e-3)) break;
    const double next = std::clamp(s - f / df, lo, hi);
    if (std::abs(next - s) <= kTolerance) return next;
    s = next;
  }

  // Safeguarded fallback: walk from the guess downhill in distance (the sign of f) with
  // doubling steps until f changes sign, then Newton kept inside the bracket, bisecting
  // whenever Newton would leave it.
  s = start;
  evaluate(s, f, df);
  if (f == 0.0) return s;
  const double direction = f > 0.0 ? 1.0 : -1.0;
  double step = std::max(std::abs(f), 1e-3);
  double a = s;
  double b = s;
  for (;;) {
    const double next = std::clamp(a + direction * step, lo, hi);
    double fn = 0.0;
    double dfn = 0.0;
    evaluate(next, fn, dfn);
    if (fn * direction <= 0.0) {
      b = next;
      break;
    }
    if (next == lo || next == hi) return next;  // the distance keeps falling to the bound
    a = next;
    step *= 2.0;
  }
  // left: f >= 0, right: f < 0.
  double left = std::min(a, b);
  double right = std::max(a, b);
  s = 0.5 * (left + right);
  for (int iteration = 0; iteration < 200 && right - left > kTolerance; ++iteration) {
    evaluate(s, f, df);
    if (f > 0.0) {
      left = s;
    } else if (f < 0.0) {
      right = s;
    } else {
      return s;
    }
    double next = (df < 0.0) ? s - f / df : 0.5 * (left + right);
    if (!(next > left && next < right)) next = 0.5 * (left + right);
    if (std::abs(next - s) <= kTolerance) return next;
    s = next;
  }
  return 0.5 * (left + right);
}

}  // namespace tdsim
