#include "comms/comms_relay.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace forehand::comms {
namespace {

constexpr double kForgetFactor = 20;  // MOOS: vessels silent for 20 x stale_time are dropped

[[noreturn]] void reject(const std::string& field, double value, const std::string& allowed) {
  std::ostringstream msg;
  msg << "CommsParams." << field << " = " << value << " is invalid: allowed " << allowed;
  throw std::invalid_argument(msg.str());
}

void validate_factors(const char* field, const std::map<std::string, double>& factors, double lo, double hi) {
  for (const auto& [name, value] : factors) {
    if (name.empty()) throw std::invalid_argument(std::string("CommsParams.") + field + " has an empty vessel name");
    if (!(value >= lo && value <= hi)) {
      std::ostringstream allowed;
      allowed << "[" << lo << ", " << hi << "]";
      reject(std::string(field) + "[" + name + "]", value, allowed.str());
    }
  }
}

double factor(const std::map<std::string, double>& factors, const std::string& name) {
  const auto it = factors.find(name);
  return it == factors.end() ? 1.0 : it->second;
}

double range(const Report& a, const Report& b) { return geom::distance(fleet::position(a), fleet::position(b)); }

}  // namespace

void validate(const CommsParams& p) {
  if (std::isnan(p.comms_range)) reject("comms_range", p.comms_range, "a number (< 0 for no limit)");
  if (!(p.critical_range >= 0 && std::isfinite(p.critical_range))) {
    reject("critical_range", p.critical_range, ">= 0 (finite)");
  }
  if (!std::isfinite(p.stale_time)) reject("stale_time", p.stale_time, "a finite number (< 0 for never stale)");
  if (!std::isfinite(p.min_rpt_interval)) {
    reject("min_rpt_interval", p.min_rpt_interval, "a finite number (<= 0 for off)");
  }
  validate_factors("stealth", p.stealth, 0.1, 1.0);
  validate_factors("earange", p.earange, 1.0, 10.0);
}

bool within_comms(const CommsParams& p, const Report& from, const Report& to) {
  if (p.groups && !fleet::same_group(from.group, to.group)) return false;
  if (p.comms_range < 0) return true;
  return range(from, to) <= p.comms_range * factor(p.stealth, from.name) * factor(p.earange, to.name);
}

CommsRelay::CommsRelay(CommsParams params, Search search) : params_(std::move(params)), search_(search) {
  validate(params_);
}

void CommsRelay::set_params(CommsParams params) {
  validate(params);
  params_ = std::move(params);
}

bool CommsRelay::add(const Report& r, double now) {
  fleet::validate(r);
  if (!std::isfinite(now)) throw std::invalid_argument("CommsRelay::add: receipt time `now` must be finite");
  const auto it = vessels_.find(r.name);
  if (it != vessels_.end() && r.t <= it->second.report.t) return false;
  vessels_[r.name] = Entry{r, now, true};
  return true;
}

bool CommsRelay::is_stale(const Entry& e, double now) const {
  return params_.stale_time >= 0 && now - e.received > params_.stale_time;
}

bool CommsRelay::is_forgotten(const Entry& e, double now) const {
  return params_.stale_time > 0 && now - e.received > kForgetFactor * params_.stale_time;
}

void CommsRelay::forget_silent(double now) {
  for (auto it = vessels_.begin(); it != vessels_.end();) {
    if (is_forgotten(it->second, now)) {
      const std::string& gone = it->first;
      std::erase_if(last_relay_, [&](const auto& kv) { return kv.first.first == gone || kv.first.second == gone; });
      it = vessels_.erase(it);
    } else {
      ++it;
    }
  }
}

std::vector<size_t> CommsRelay::receivers_in_reach(const Vessel& from, const std::vector<Vessel*>& vessels,
                                                   const geom::UniformGrid* grid) const {
  std::vector<size_t> out;
  const auto everyone = [&] {
    out.resize(vessels.size());
    for (size_t i = 0; i < out.size(); ++i) out[i] = i;
    return out;
  };
  if (!grid) return everyone();
  double max_earange = 1;
  for (const auto& [name, value] : params_.earange) max_earange = std::max(max_earange, value);
  const double reach = std::max(params_.critical_range, params_.comms_range * factor(params_.stealth, from.first) * max_earange);
  // The exact tests compare rounded ranges with these bounds; the pad keeps a vessel that passes
  // them by a rounding error (relative to the coordinates' size, too) inside the searched box.
  const geom::Vec2 p = fleet::position(from.second.report);
  const double r = reach * (1 + 1e-9) + 1e-6 + 1e-12 * (std::abs(p.x()) + std::abs(p.y()));
  const auto cells = grid->cells(p.x() - r, p.y() - r, p.x() + r, p.y() + r);
  if (cells.count() > static_cast<double>(vessels.size())) return everyone();  // cheaper than the cells
  grid->for_each(cells, [&](size_t id) { out.push_back(id); });
  std::sort(out.begin(), out.end());
  return out;  // one cell per vessel, so no duplicates
}

std::vector<std::pair<std::string, Report>> CommsRelay::relays(double now) {
  forget_silent(now);
  std::vector<Vessel*> vessels;  // name order, so ascending indices are name order
  vessels.reserve(vessels_.size());
  for (auto& v : vessels_) vessels.push_back(&v);
  std::optional<geom::UniformGrid> grid;
  const bool any_fresh = std::any_of(vessels.begin(), vessels.end(), [](const Vessel* v) { return v->second.fresh; });
  if (search_ == Search::grid && params_.comms_range >= 0 && any_fresh) {
    grid.emplace(std::max({1.0, params_.critical_range, params_.comms_range}));
    for (size_t i = 0; i < vessels.size(); ++i) {
      const geom::Vec2 p = fleet::position(vessels[i]->second.report);
      grid->insert(i, grid->cells(p.x(), p.y(), p.x(), p.y()));
    }
  }

  std::vector<std::pair<std::string, Report>> out;
  for (Vessel* sender : vessels) {
    auto& [from_name, from] = *sender;
    if (!from.fresh) continue;
    from.fresh = false;
    for (const size_t i : receivers_in_reach(*sender, vessels, grid ? &*grid : nullptr)) {
      const auto& [to_name, to] = *vessels[i];
      if (to_name == from_name || is_stale(to, now)) continue;
      const bool critical = range(from.report, to.report) <= params_.critical_range;
      if (!critical) {
        if (!within_comms(params_, from.report, to.report)) continue;
        if (params_.min_rpt_interval > 0) {
          const auto last = last_relay_.find({from_name, to_name});
          if (last != last_relay_.end() && now - last->second < params_.min_rpt_interval) continue;
        }
      }
      last_relay_[{from_name, to_name}] = now;
      out.emplace_back(to_name, from.report);
    }
  }
  return out;
}

std::vector<std::string> CommsRelay::stale(double now) const {
  std::vector<std::string> out;
  for (const auto& [name, e] : vessels_) {
    if (is_stale(e, now) && !is_forgotten(e, now)) out.push_back(name);
  }
  return out;
}

}  // namespace forehand::comms
