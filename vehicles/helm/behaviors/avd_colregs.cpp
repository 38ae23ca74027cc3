#include "vehicles/helm/behaviors/avd_colregs.hpp"
#include "vehicles/helm/behaviors/registry.hpp"

#include <cmath>
#include <sstream>

namespace forehand::vehicles {

namespace {

std::vector<std::string> split_commas(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string g;
  while (std::getline(ss, g, ',')) {
    const auto b = g.find_first_not_of(' ');
    const auto e = g.find_last_not_of(' ');
    if (b != std::string::npos) out.push_back(g.substr(b, e - b + 1));
  }
  return out;
}

BehaviorCommon instance_common(const AvdColregsConfig& c, const std::string& contact) {
  BehaviorCommon common = c.common;
  common.name = c.common.name + contact;
  return common;
}

}  // namespace

contacts::AlertSpec AvdColregsConfig::alert() const {
  contacts::AlertSpec a;
  a.id = common.name;
  a.alert_range = alert_range < 0 ? params.pwt_outer_dist : alert_range;
  a.cpa_range = cpa_range < 0 ? params.completed_dist : cpa_range;
  a.cpa_range = std::max(a.cpa_range, a.alert_range);  // kept ordered as in MOOS (spec 7.2)
  a.match_groups = split_commas(match_group);
  a.ignore_groups = split_commas(ignore_group);
  return a;
}

void AvdColregsConfig::finish() {
  params.pwt = common.pwt;
  params.pwt_grade = colregs::parse_pwt_grade(pwt_grade);
  params.validate();
  if (alert().alert_range <= 0) throw std::invalid_argument("alert_range must be > 0 (or pwt_outer_dist > 0)");
}

AvdColregsBehavior::AvdColregsBehavior(const AvdColregsConfig& config, std::string contact)
    : Behavior(instance_common(config, contact)), contact_(std::move(contact)), avd_(config.params) {}

std::optional<ivp::Function> AvdColregsBehavior::run(const HelmContext& ctx) {
  error_.clear();
  last_ = {};
  if (completed_) return std::nullopt;
  const auto cn = ctx.contacts ? ctx.contacts->view(contact_, ctx.now) : std::nullopt;
  if (!cn) {
    // Spec 5.9: a spawned behavior whose contact left the ledger completes.
    completed_ = completed_now_ = true;
    why_ = "contact " + contact_ + " dropped (no report within contact_max_age)";
    return std::nullopt;
  }
  const cpa::Track os{ctx.pos, ctx.heading, ctx.speed};
  own_ = ctx.pos;
  target_ = cn->now.pos;
  std::optional<colregs::Steering> steering;
  if (std::isfinite(ctx.desired_heading) && std::isfinite(ctx.desired_speed)) {
    steering = colregs::Steering{ctx.desired_heading, ctx.desired_speed};
  }
  last_ = avd_.step(*ctx.domain, os, cn->now, ctx.now, steering);
  switch (last_.outcome) {
    case colregs::StepOutcome::objective:
      why_.clear();
      return std::move(last_.values);
    case colregs::StepOutcome::no_objective:
      why_ = "no objective";  // status() prints the relevance; no formatting on the hot path
      return std::nullopt;
    case colregs::StepOutcome::no_safe_option:
      error_ = "no safe option with " + contact_ + ": " + last_.message;
      why_ = error_;
      return std::nullopt;
    case colregs::StepOutcome::completed:
      completed_ = completed_now_ = true;
      why_ = "completed: " + last_.message;
      return std::nullopt;
  }
  return std::nullopt;
}

std::vector<Visual> AvdColregsBehavior::visuals() const {
  const bool on = !completed_ && last_.mode != colregs::Mode::none;
  // Erased, it carries no points, so it does not change (and get re-sent) while idle.
  return {Visual{"target", "vector", on, on ? std::vector<geom::Vec2>{own_, target_} : std::vector<geom::Vec2>{}}};
}

bool AvdColregsBehavior::just_completed() {
  const bool c = completed_now_;
  completed_now_ = false;
  return c;
}

void AvdColregsBehavior::status(std::vector<std::string>& lines) const {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(1);
  os << name() << " [avd_colregs] contact=" << contact_ << " mode=" << colregs::to_string(last_.mode);
  if (last_.submode != colregs::Submode::none) os << ":" << colregs::to_string(last_.submode);
  os << " range=" << last_.range << " relevance=" << last_.relevance << " pwt=" << last_.pwt;
  if (avd_.classifier().has_ref()) os << " ref=" << avd_.classifier().ref_heading();
  if (!why_.empty()) os << "  " << why_;
  lines.push_back(os.str());
}

const BehaviorKind& avd_colregs_kind() {
  static const BehaviorKind k{
      "avd_colregs", "BHV_AvdColregsV19", "COLREGS avoidance, spawned per alerted contact",
      [](const BehaviorEntry& e, HelmBehaviors& out) {
        AvdColregsConfig c = e.read(AvdColregsConfig{});
        c.finish();
        out.templates.push_back(c);
      },
      [](std::ostream& os, int indent) {
        AvdColregsConfig av;
        av.common.type = "avd_colregs";
        av.common.name = "avdcol_";
        av.common.pwt = 300;
        av.common.mode = "SURVEYING";
        av.params.completed_dist = 70;
        av.params.max_util_cpa_dist = 30;
        av.params.min_util_cpa_dist = 10;
        av.params.pwt_inner_dist = 20;
        av.params.pwt_outer_dist = 60;
        print_entry(os, indent, "COLREGS avoidance: a template, spawned as avdcol_<contact> for each alerted contact", av);
      }};
  return k;
}

}  // namespace forehand::vehicles
