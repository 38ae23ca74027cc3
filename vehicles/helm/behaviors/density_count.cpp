#include "vehicles/helm/behaviors/density_count.hpp"
#include "vehicles/helm/behaviors/registry.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "ivp/zaic_vector.hpp"

namespace forehand::vehicles {

const char* to_string(DensityCountBehavior::Phase p) {
  switch (p) {
    case DensityCountBehavior::Phase::idle: return "idle";
    case DensityCountBehavior::Phase::no_lane_ahead: return "lane not on the way to the goal";
    case DensityCountBehavior::Phase::preplanned: return "pre-planned phase";
    case DensityCountBehavior::Phase::planned: return "planned phase";
    case DensityCountBehavior::Phase::past_transition: return "past the transition point";
    case DensityCountBehavior::Phase::in_lane: return "in the lane";
  }
  return "?";
}

std::optional<ivp::Grid> sweep_objective(const fhmsg::density_sweep_t* s, double age, double max_age,
                                         const ivp::Domain& d, std::string& why) {
  char buf[160];
  if (s == nullptr) {
    why = "no DENSITY_SWEEP received (is the density app's sweep_period > 0?)";
    return std::nullopt;
  }
  if (!(age <= max_age)) {
    std::snprintf(buf, sizeof buf, "DENSITY_SWEEP stale (%.1f s old, max %.1f s)", age, max_age);
    why = buf;
    return std::nullopt;
  }
  const auto same = [](double a, double b) { return std::fabs(a - b) <= 1e-6; };
  if (s->n_course != d.course.n || s->n_speed != d.speed.n || !same(s->course_min, d.course.low) ||
      !same(s->speed_min, d.speed.low) || (d.course.n > 1 && !same(s->course_step, d.course.delta())) ||
      (d.speed.n > 1 && !same(s->speed_step, d.speed.delta()))) {
    std::snprintf(buf, sizeof buf, "DENSITY_SWEEP domain %d courses from %g step %g x %d speeds from %g step %g is not the helm's",
                  s->n_course, s->course_min, s->course_step, s->n_speed, s->speed_min, s->speed_step);
    why = buf;
    return std::nullopt;
  }
  const size_t cells = static_cast<size_t>(d.size());
  if (s->num_cells != d.size() || s->utility.size() != cells) {
    why = "DENSITY_SWEEP has the wrong number of cells";
    return std::nullopt;
  }
  ivp::Grid g(d.course.n, d.speed.n);
  for (int i = 0; i < d.course.n; ++i) {
    for (int j = 0; j < d.speed.n; ++j) {
      const double u = s->utility[static_cast<size_t>(i * d.speed.n + j)];
      if (!std::isfinite(u)) {
        why = "DENSITY_SWEEP has a non-finite utility";
        return std::nullopt;
      }
      g(i, j) = u;
    }
  }
  why.clear();
  return g;
}

DensityCountBehavior::DensityCountBehavior(DensityCountConfig config)
    : Behavior(config.common), config_(std::move(config)), lane_([&] {
        try {
          return density::ConvexPolygon(config_.polygon);
        } catch (const std::invalid_argument& e) {
          throw std::invalid_argument(std::string("polygon: ") + e.what());
        }
      }()) {}

std::optional<ivp::Function> DensityCountBehavior::run(const HelmContext& ctx) {
  pos_ = ctx.pos;
  have_points_ = false;
  dist_.reset();
  const fhmsg::density_t* d = ctx.density;
  if (d == nullptr) {
    phase_ = Phase::idle;
    why_ = "no DENSITY received";
    return std::nullopt;
  }
  if (!(ctx.density_age <= config_.max_density_age)) {
    phase_ = Phase::idle;
    char buf[96];
    std::snprintf(buf, sizeof buf, "DENSITY stale (%.1f s old, max %.1f s)", ctx.density_age, config_.max_density_age);
    why_ = buf;
    return std::nullopt;
  }
  why_.clear();

  const geom::Vec2 goal{d->goal_x, d->goal_y};
  if (!goal_ || (goal - *goal_).norm() > 1e-6) {
    goal_ = goal;  // a new leg: its own activation and transition points
    past_activation_ = past_transition_ = false;
  }
  if (lane_.contains(ctx.pos)) {
    phase_ = Phase::in_lane;
    past_activation_ = past_transition_ = true;
    return std::nullopt;
  }
  if (!past_transition_) {
    const double to_goal = (goal - ctx.pos).norm();
    const std::optional<double> hit = to_goal > 0 ? lane_.ray_distance(ctx.pos, (goal - ctx.pos) / to_goal) : std::nullopt;
    if (!hit || *hit > to_goal) {
      phase_ = Phase::no_lane_ahead;
      return std::nullopt;
    }
    dist_ = *hit;
    const geom::Vec2 dir = (goal - ctx.pos) / to_goal;
    if (*hit <= config_.transition_distance) {
      past_transition_ = true;
    } else {
      if (*hit < activation_distance()) past_activation_ = true;
      apoint_ = ctx.pos + (*hit - activation_distance()) * dir;
      tpoint_ = ctx.pos + (*hit - config_.transition_distance) * dir;
      have_points_ = true;
    }
  }
  if (past_transition_) {
    phase_ = Phase::past_transition;
    return std::nullopt;
  }
  if (!past_activation_) {
    phase_ = Phase::preplanned;
    return std::nullopt;
  }

  const size_t n = static_cast<size_t>(std::max(0, d->num_speeds));
  if (n == 0 || d->speeds.size() < n || d->utility.size() < n) {
    phase_ = Phase::idle;
    why_ = "DENSITY has no speeds";
    return std::nullopt;
  }
  ivp::Line speed_values;
  try {
    speed_values = ivp::zaic_vector(ctx.domain->speed, std::span<const double>(d->speeds.data(), n),
                                    std::span<const double>(d->utility.data(), n));
  } catch (const std::invalid_argument& e) {
    phase_ = Phase::idle;
    why_ = std::string("DENSITY table unusable: ") + e.what();
    return std::nullopt;
  }
  phase_ = Phase::planned;
  from_sweep_ = false;
  if (config_.use_sweep) {
    if (auto g = sweep_objective(ctx.density_sweep, ctx.density_sweep_age, config_.max_sweep_age, *ctx.domain, sweep_note_)) {
      Eigen::Index bi = 0, bj = 0;
      best_utility_ = g->maxCoeff(&bi, &bj);
      best_course_ = ctx.domain->course.value(static_cast<int>(bi));
      best_speed_ = ctx.domain->speed.value(static_cast<int>(bj));
      from_sweep_ = true;
      return g;
    }
  }
  Eigen::Index best = 0;
  best_utility_ = speed_values.maxCoeff(&best);
  best_speed_ = ctx.domain->speed.value(static_cast<int>(best));
  return ivp::speed_only(*ctx.domain, speed_values);
}

void DensityCountBehavior::status(std::vector<std::string>& lines) const {
  char buf[256];
  std::string s = name() + ": " + to_string(phase_);
  if (!why_.empty()) s += ": " + why_;
  if (dist_) {
    std::snprintf(buf, sizeof buf, "; %.1f m to the lane (activation at %.1f, transition at %.1f)", *dist_,
                  activation_distance(), config_.transition_distance);
    s += buf;
  }
  if (phase_ == Phase::planned && from_sweep_) {
    std::snprintf(buf, sizeof buf, "; from DENSITY_SWEEP: best course %.0f speed %.2f m/s (utility %.0f)", best_course_,
                  best_speed_, best_utility_);
    s += buf;
  } else if (phase_ == Phase::planned) {
    std::snprintf(buf, sizeof buf, "; best speed %.2f m/s (utility %.0f)", best_speed_, best_utility_);
    s += buf;
    if (config_.use_sweep) s += "; speed only: " + sweep_note_;
  }
  lines.push_back(s);
}

std::vector<Visual> DensityCountBehavior::visuals() const {
  // An erased shape carries no points, so it does not change (and get re-sent) as ownship moves.
  const auto shape = [](const char* label, const char* kind, bool on, std::vector<geom::Vec2> pts) {
    return Visual{label, kind, on, on ? std::move(pts) : std::vector<geom::Vec2>{}};
  };
  const bool before_t = have_points_ && !past_transition_;
  std::vector<Visual> out{shape("lane", "polygon", true, lane_.vertices()),
                          shape("activation_point", "point", have_points_ && !past_activation_, {apoint_}),
                          shape("transition_point", "point", before_t, {tpoint_}),
                          shape("to_transition", "vector", before_t, {pos_, tpoint_})};
  // The phase as a marker at the lane's first corner: one shape per phase, only the current one
  // shown, so a viewer that keeps the last shape per label shows the phase without parsing text.
  const auto& corners = lane_.vertices();
  for (Phase p : {Phase::idle, Phase::no_lane_ahead, Phase::preplanned, Phase::planned, Phase::past_transition, Phase::in_lane}) {
    out.push_back(shape((std::string("phase: ") + to_string(p)).c_str(), "marker", p == phase_ && !corners.empty(),
                        corners.empty() ? std::vector<geom::Vec2>{} : std::vector<geom::Vec2>{corners.front()}));
  }
  return out;
}

const BehaviorKind& density_count_kind() {
  static const BehaviorKind k{
      "density_count", "BHV_DensityCount (the thesis)", "plans ownship's speed ahead of a traffic lane",
      [](const BehaviorEntry& e, HelmBehaviors& out) {
        out.fixed.push_back(std::make_unique<DensityCountBehavior>(e.read(DensityCountConfig{})));
      },
      [](std::ostream& os, int indent) {
        DensityCountConfig dc;
        dc.common.type = "density_count";
        dc.common.name = "density_count";
        dc.common.pwt = 200;
        dc.polygon = {{60, 90}, {110, 90}, {110, -270}, {60, -270}};
        dc.transition_distance = 70;
        dc.transition_period = 120;
        print_entry(os, indent, "the planned phase before a traffic lane (needs the density app's DENSITY)", dc);
      }};
  return k;
}

}  // namespace forehand::vehicles
