#include "stats/two_sample.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "stats/descriptive.hpp"
#include "stats/student_t.hpp"

namespace forehand::stats {

std::optional<Welch> welch_t_test(std::span<const double> a, std::span<const double> b, double level) {
  if (a.size() < 2 || b.size() < 2) return std::nullopt;
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
  const double va = *sample_variance(a) / na, vb = *sample_variance(b) / nb;  // squared standard errors
  Welch w;
  w.diff = *mean(b) - *mean(a);
  const double se2 = va + vb;
  if (se2 == 0) {
    w.df = na + nb - 2;
    w.t = w.diff == 0 ? 0.0 : std::copysign(std::numeric_limits<double>::infinity(), w.diff);
    w.p = w.diff == 0 ? 1.0 : 0.0;
    w.ci_lo = w.ci_hi = w.diff;
    return w;
  }
  const double se = std::sqrt(se2);
  w.t = w.diff / se;
  w.df = se2 * se2 / (va * va / (na - 1) + vb * vb / (nb - 1));
  w.p = student_t_two_sided_p(w.t, w.df);
  const double half = student_t_quantile(0.5 + level / 2, w.df) * se;
  w.ci_lo = w.diff - half;
  w.ci_hi = w.diff + half;
  return w;
}

std::optional<MannWhitney> mann_whitney_u(std::span<const double> a, std::span<const double> b) {
  if (a.empty() || b.empty()) return std::nullopt;
  struct Item {
    double v;
    bool in_a;
  };
  std::vector<Item> all;
  for (double v : a) all.push_back({v, true});
  for (double v : b) all.push_back({v, false});
  std::sort(all.begin(), all.end(), [](const Item& x, const Item& y) { return x.v < y.v; });
  const double n = static_cast<double>(all.size());
  double rank_sum_a = 0, tie_term = 0;
  for (size_t i = 0; i < all.size();) {
    size_t j = i;
    while (j < all.size() && all[j].v == all[i].v) ++j;
    const double mean_rank = (static_cast<double>(i + 1) + static_cast<double>(j)) / 2;  // ranks i+1..j
    for (size_t k = i; k < j; ++k)
      if (all[k].in_a) rank_sum_a += mean_rank;
    const double t = static_cast<double>(j - i);
    tie_term += t * t * t - t;
    i = j;
  }
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
  MannWhitney r;
  r.u_a = rank_sum_a - na * (na + 1) / 2;
  const double var = na * nb / 12 * ((n + 1) - (n > 1 ? tie_term / (n * (n - 1)) : 0.0));
  if (!(var > 1e-12)) return r;  // every value tied (or one value in all): no evidence either way
  r.z = std::max(0.0, std::fabs(r.u_a - na * nb / 2) - 0.5) / std::sqrt(var);
  r.p = std::erfc(r.z / std::sqrt(2.0));
  return r;
}

}  // namespace forehand::stats
