#include "density/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace forehand::density {

void validate(const SweepParams& p) {
  if (!(p.range_limit > 0) || !std::isfinite(p.range_limit)) throw SweepParamError("range_limit", "must be > 0");
  if (!(p.distance > 0) || !std::isfinite(p.distance)) throw SweepParamError("distance", "must be > 0");
  if (!(p.max_time > 0) || !std::isfinite(p.max_time)) throw SweepParamError("max_time", "must be > 0");
  validate(p.utility);
}

Sweep sweep(const ivp::Domain& d, const geom::Vec2& own, std::span<const ContactState> contacts, const SweepParams& p) {
  validate(p);
  const int nc = d.course.n, ns = d.speed.n;
  Sweep out{Eigen::ArrayXXi::Zero(nc, ns), Eigen::ArrayXXd::Constant(nc, ns, std::numeric_limits<double>::infinity()),
            Eigen::ArrayXXi::Constant(nc, ns, -1), Eigen::ArrayXXd::Zero(nc, ns)};
  // The goal does not matter to exact_along: only the contacts relative to ownship.
  const Transit t(own, own, contacts);
  const int n = static_cast<int>(contacts.size());
  std::vector<double> buf(4 * t.size() + 1);
  double* proj = buf.data() + 2 * t.size();
  for (int ci = 0; ci < nc; ++ci) {
    project(t, geom::heading_vector(d.course.value(ci)), proj, proj + t.size());
    for (int si = 0; si < ns; ++si) {
      const double u = std::max(0.0, d.speed.value(si));
      const double duration = u > 0 ? std::min(p.distance / u, p.max_time) : p.max_time;
      const SpeedCount c = exact_projected(t, proj, proj + t.size(), u, duration, p.range_limit, buf.data());
      out.peak(ci, si) = c.peak;
      out.min_range(ci, si) = c.min_range;
      out.closest(ci, si) = c.closest;
      out.utility(ci, si) = utility(p.utility, c.peak, n);
    }
  }
  return out;
}

}  // namespace forehand::density
