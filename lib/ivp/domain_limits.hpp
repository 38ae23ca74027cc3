#pragma once
// How big a decision domain may be. The helm and the density sweep evaluate every cell each
// iteration, so a typo such as `speed_step: 1e-7` would otherwise never finish an iteration
// (and past 2^31 points overflow the int counts of Axis and Domain).

#include "ivp/domain.hpp"

namespace forehand::ivp {

/// Most points on one axis (Axis::from_step refuses more).
inline constexpr int kMaxAxisPoints = 100'000;
/// Most cells of a course x speed grid: about 100 x the helm's default 360 x 26.
inline constexpr long long kMaxDomainCells = 1'000'000;

/// The domain of two axes; throws std::invalid_argument when it has more than kMaxDomainCells cells.
Domain domain_of(const Axis& course, const Axis& speed);

}  // namespace forehand::ivp
