// The standard COLREGS encounter suite (tests/scenarios/support/colregs_suite.*): every geometry
// with non-cooperative targets and with every vessel avoiding, judged per case on what a
// mariner checks first. Prints the table the README shows (FOREHAND_SUITE_TABLE=FILE also writes
// it as Markdown). FOREHAND_SUITE_DUMP=<case name> prints that case's ownship track once a second
// (position, heading, the helm's desired heading, speed, range to each target), for looking into
// a failure.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "geom/angles.hpp"
#include "colregs/evaluation.hpp"
#include "colregs/params.hpp"
#include "scenarios/support/colregs_suite.hpp"

namespace forehand::scenario {
namespace {

constexpr double kMinUtilCpa = 10;      // the thesis's min_util_cpa_dist
constexpr double kCaptureRadius = 10;   // the suite's waypoint capture radius
constexpr double kMaxOverhead = 0.15;   // path overhead allowed over the straight line
constexpr double kDuration = kSuiteDuration;

struct CaseResult {
  std::string name, variant, situation;
  double min_cpa = std::numeric_limits<double>::infinity();
  std::string first_side = "none";  // starboard | port | speed | none
  double first_t = -1, first_deg = 0;
  bool goal = false;
  double goal_t = -1, overhead = 0;
  bool overtook = true;
  int thrash = 0;
  double first_range = 0;            // m to that target at the manoeuvre's start
  std::string situations;            // per target, the evaluator's situation at its alert
  double score = 0;                  // the evaluator's mean score over ownship's encounters
  bool pass = false;
  std::string why;
};

// Thrashing: the helm's decision swinging more than 90 deg one way and then more than 90 deg
// back within 10 s. Counts such reversals (a reversal is counted once, at its middle sample).
int count_thrash(const std::vector<Sample>& s) {
  int n = 0;
  for (size_t b = 0; b < s.size(); ++b) {
    bool found = false;
    for (size_t a = b; a-- > 0 && s[b].t - s[a].t <= 10 && !found;) {
      const double out = geom::angle180(s[b].desired_heading - s[a].desired_heading);
      if (std::fabs(out) <= 90) continue;
      for (size_t c = b + 1; c < s.size() && s[c].t - s[a].t <= 10 && !found; ++c) {
        const double back = geom::angle180(s[c].desired_heading - s[b].desired_heading);
        found = std::fabs(back) > 90 && (back > 0) != (out > 0);
      }
    }
    if (found) {
      ++n;
      while (b + 1 < s.size() && s[b + 1].t - s[b].t < 10) ++b;  // one count per reversal
    }
  }
  return n;
}

constexpr double kAlertRange = 60;  // the thesis's pwt_outer_dist: where avoidance may begin
constexpr double kRiskCpa = 30;     // the thesis's max_util_cpa_dist: a closer CPA is a risk

// The evaluator's settings for the suite: the thesis's AvdColregs ranges (alert at pwt_outer_dist,
// "all clear" at max_util_cpa_dist), the suite's collision range (min_util_cpa_dist is its
// failure line), and the stand-on vessel's act range (inextremis_range, resolved).
colregs::EvalParams suite_eval_params() {
  colregs::EvalParams p;
  p.alert_range = kAlertRange;
  p.safe_cpa = kRiskCpa;
  p.collision_range = kMinUtilCpa;
  colregs::ColregsParams avd;
  avd.max_util_cpa_dist = AvoidParams{}.max_util_cpa_dist;
  avd.pwt_outer_dist = AvoidParams{}.pwt_outer_dist;
  p.in_extremis_range = avd.standon_act_range();
  p.encounter_ownships = {"own"};
  return p;
}

// Every vessel's track up to time `until` (ownship's goal: there the helm stops driving).
colregs::Tracks eval_tracks(const std::vector<EncounterVessel>& vessels, const EncounterResult& r, double until) {
  colregs::Tracks out;
  for (size_t i = 0; i < vessels.size(); ++i) {
    auto& t = out[vessels[i].name];
    for (const auto& smp : r.tracks[i]) {
      if (smp.t < until) t.push_back({smp.t, smp.pos.x(), smp.pos.y(), smp.heading, smp.speed});
    }
  }
  return out;
}

// Whether the stand-on encounter e's first manoeuvre serves another encounter where the rules
// ask ownship to act when it starts: one in which ownship gives way (from its alert to its CPA), or
// one in which it stands on and the other vessel is within the in-extremis range (Rule 17(b)). One
// manoeuvre for two obligations; the evaluator judges each encounter alone.
bool serves_another(const colregs::EvalReport& rep, const colregs::Encounter& e, const colregs::EvalParams& p,
                    const std::vector<EncounterVessel>& vessels, const EncounterResult& r) {
  if (!e.manoeuvre) return false;
  const double t = e.manoeuvre->t;
  const auto range_at = [&](const std::string& contact) {
    for (size_t i = 1; i < vessels.size(); ++i) {
      if (vessels[i].name != contact) continue;
      for (size_t k = 0; k < r.tracks[0].size() && k < r.tracks[i].size(); ++k) {
        if (r.tracks[0][k].t >= t) return (r.tracks[0][k].pos - r.tracks[i][k].pos).norm();
      }
    }
    return std::numeric_limits<double>::infinity();
  };
  for (const auto& o : rep.encounters) {
    if (&o == &e || o.ownship != e.ownship || t < o.t_alert) continue;
    if (o.role == colregs::Role::giveway && t <= o.t_cpa) return true;
    if (o.role == colregs::Role::standon && t <= o.t_end && range_at(o.contact) <= p.in_extremis_range) return true;
  }
  return false;
}

CaseResult judge(const SuiteCase& c, bool targets_avoid, const std::vector<EncounterVessel>& vessels,
                 const EncounterResult& r) {
  CaseResult out;
  out.name = c.name;
  out.variant = targets_avoid ? "all avoid" : "targets hold";
  out.situation = c.situation;
  const auto& own = r.tracks[0];
  std::vector<std::string> why;
  // Closest approach of ownship to every target (and, when they all avoid, of every pair).
  for (size_t i = 0; i < r.tracks.size(); ++i) {
    for (size_t j = i + 1; j < r.tracks.size(); ++j) {
      if (i > 0 && !targets_avoid) continue;  // non-cooperative targets may meet each other
      const size_t n = std::min(r.tracks[i].size(), r.tracks[j].size());
      for (size_t k = 0; k < n; ++k) out.min_cpa = std::min(out.min_cpa, (r.tracks[i][k].pos - r.tracks[j][k].pos).norm());
    }
  }
  // Goal, path overhead, and overtaking completed (ahead of every target it overtook).
  double path = 0;
  for (size_t k = 1; k < own.size(); ++k) {
    path += (own[k].pos - own[k - 1].pos).norm();
    if ((own[k].pos - geom::Vec2(0, kSuiteGoalY)).norm() > kCaptureRadius) continue;
    out.goal = true;
    out.goal_t = own[k].t;
    const double straight = (geom::Vec2(0, kSuiteGoalY) - own.front().pos).norm() - kCaptureRadius;
    out.overhead = path / straight - 1;
    for (size_t i = 0; i < c.targets.size(); ++i) {
      const auto& t = r.tracks[i + 1];
      if (c.targets[i].overtaken_by_ownship && k < t.size() && t[k].pos.y() > own[k].pos.y() - 10) out.overtook = false;
    }
    break;
  }
  for (const auto& t : c.targets) {
    if (t.overtaken_by_ownship && !out.goal) out.overtook = false;
  }
  // Manoeuvring is judged up to the goal (there the waypoint completes and the helm stops).
  std::vector<Sample> under_way;
  for (const auto& smp : own) {
    if (out.goal && smp.t >= out.goal_t) break;
    under_way.push_back(smp);
  }
  out.thrash = count_thrash(under_way);
  // Through the evaluator (lib/colregs/evaluation.hpp): per target, the situation at its alert,
  // ownship's first manoeuvre and the rule flags.
  const colregs::EvalReport rep = colregs::evaluate(eval_tracks(vessels, r, out.goal ? out.goal_t : kDuration),
                                                    suite_eval_params());
  out.score = rep.totals.mean_score;
  const colregs::Encounter* shown = nullptr;  // the first encounter that wants starboard, else the first
  for (const auto& e : rep.encounters) {
    out.situations += (out.situations.empty() ? "" : ", ") + e.contact + " " + std::string(colregs::to_string(e.situation));
    if (e.starboard_first && !*e.starboard_first) why.push_back("first alteration to port for " + e.contact);
    // A manoeuvre before the act range breaks Rule 17(a)(i). With several targets, one already
    // under way at this target's alert (for another target's obligation) is not this encounter's:
    // the evaluator judges from where ownship is steady again (manoeuvring_at_alert); and one that
    // is another encounter's own first manoeuvre where the rules ask for it there is excused.
    if (e.stand_on_kept && !*e.stand_on_kept && !serves_another(rep, e, suite_eval_params(), vessels, r)) {
      why.push_back("stand-on acted early for " + e.contact);
    }
    if (e.round_turn) why.push_back("round turn with " + e.contact);
    if (!shown || (e.starboard_first && !shown->starboard_first)) shown = &e;
  }
  if (shown && shown->manoeuvre) {
    const auto& m = *shown->manoeuvre;
    out.first_side = std::string(colregs::to_string(m.side));
    out.first_t = m.t;
    out.first_deg = m.course_change;
    out.first_range = m.range;
  }

  if (out.min_cpa < kMinUtilCpa) why.push_back("CPA below min_util_cpa_dist");
  if (!out.goal) why.push_back("goal not reached");
  if (out.goal && out.overhead >= kMaxOverhead) why.push_back("path overhead too large");
  if (!out.overtook) why.push_back("overtaking not completed");
  if (out.thrash > 0) why.push_back("decision thrashing");
  out.pass = why.empty();
  for (const auto& w : why) out.why += (out.why.empty() ? "" : "; ") + w;
  return out;
}

std::string row(const CaseResult& r) {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os << "| " << r.name << " | " << r.variant << " | " << r.situations << " | ";
  os.precision(1);
  os << r.min_cpa << " | ";
  if (r.first_t >= 0) {
    os.precision(0);
    os << r.first_side << " " << std::showpos << r.first_deg << std::noshowpos << " deg at " << r.first_range << " m";
  } else {
    os << "none";
  }
  os << " | ";
  if (r.goal) {
    os.precision(1);
    os << 100 * r.overhead << " %";
  } else {
    os << "not reached";
  }
  os << " | " << (r.overtook ? "yes" : "NO") << " | " << r.thrash << " | ";
  os.precision(2);
  os << r.score << " | ";
  if (r.pass) {
    os << "pass";
  } else {
    os << r.why;
  }
  os << " |";
  return os.str();
}

std::vector<CaseResult>& results() {
  static std::vector<CaseResult> all;
  return all;
}

class ColregsSuite : public ::testing::TestWithParam<std::tuple<int, bool>> {};

TEST_P(ColregsSuite, RuleTrueSafeAndEfficient) {
  const auto [index, targets_avoid] = GetParam();
  const SuiteCase& c = suite_cases()[static_cast<size_t>(index)];
  const std::vector<EncounterVessel> vessels = suite_vessels(c, targets_avoid);
  const EncounterResult r = run_encounter(vessels, kDuration);
  const CaseResult res = judge(c, targets_avoid, vessels, r);
  if (const char* dump = std::getenv("FOREHAND_SUITE_DUMP"); dump && c.name == dump) {
    for (size_t k = 0; k < r.tracks[0].size(); k += 4) {
      const auto& o = r.tracks[0][k];
      std::printf("t=%5.1f own (%6.1f,%6.1f) hdg %5.1f des %5.1f spd %.2f", o.t, o.pos.x(), o.pos.y(), o.heading,
                  o.desired_heading, o.speed);
      for (size_t i = 1; i < r.tracks.size(); ++i) {
        if (k < r.tracks[i].size()) std::printf(" | r%zu %.1f", i, (r.tracks[i][k].pos - o.pos).norm());
      }
      std::printf("\n");
    }
  }
  results().push_back(res);
  std::printf("%s\n", row(res).c_str());
  EXPECT_TRUE(res.pass) << c.name << " (" << res.variant << "): " << res.why;
  for (const auto& a : r.allstops) EXPECT_NE(a.rfind("BehaviorError", 0), 0u) << c.name << ": all-stop " << a;
}

INSTANTIATE_TEST_SUITE_P(Cases, ColregsSuite,
                         ::testing::Combine(::testing::Range(0, static_cast<int>(suite_cases().size())),
                                            ::testing::Bool()),
                         [](const auto& p) {
                           return suite_file_stem(suite_cases()[static_cast<size_t>(std::get<0>(p.param))],
                                                  std::get<1>(p.param));
                         });

TEST(ColregsSuiteMissions, FilesInMissionsColregsAreTheSuite) {
  // The suite's missions are files a user can run; they must be exactly what the suite runs.
  // FOREHAND_WRITE_SUITE_MISSIONS=1 rewrites them after a change to the suite.
  const std::string dir = std::string(FOREHAND_SOURCE_DIR) + "/missions/colregs/";
  const bool write = std::getenv("FOREHAND_WRITE_SUITE_MISSIONS") != nullptr;
  for (const auto& c : suite_cases()) {
    for (bool avoid : {false, true}) {
      const std::string path = dir + suite_file_stem(c, avoid) + ".yaml";
      const std::string want = suite_mission(c, avoid);
      if (write) std::ofstream(path) << want;
      std::ifstream f(path);
      ASSERT_TRUE(f) << path << " is missing (FOREHAND_WRITE_SUITE_MISSIONS=1 writes it)";
      std::stringstream got;
      got << f.rdbuf();
      EXPECT_EQ(got.str(), want) << path << " differs from the suite (FOREHAND_WRITE_SUITE_MISSIONS=1 rewrites it)";
    }
  }
}

TEST(ColregsSuiteGeometry, EveryCaseIsACollisionCourseUnaltered) {
  // The control: with nobody avoiding, ownship comes within min_util_cpa_dist of a target in
  // every case.
  for (const auto& c : suite_cases()) {
    auto vessels = suite_vessels(c, false);
    vessels[0].avoids = false;
    const EncounterResult r = run_encounter(vessels, kDuration);
    double cpa = std::numeric_limits<double>::infinity();
    for (size_t i = 1; i < r.tracks.size(); ++i) {
      const size_t n = std::min(r.tracks[0].size(), r.tracks[i].size());
      for (size_t k = 0; k < n; ++k) cpa = std::min(cpa, (r.tracks[0][k].pos - r.tracks[i][k].pos).norm());
    }
    EXPECT_LT(cpa, kMinUtilCpa) << c.name;
  }
}

// Writes the table of every case run in this process when FOREHAND_SUITE_TABLE names a file
// (an environment's TearDown runs after all tests, parameterised ones included).
class SuiteTableWriter : public ::testing::Environment {
 public:
  void TearDown() override {
    const char* path = std::getenv("FOREHAND_SUITE_TABLE");
    if (!path || results().empty()) return;
    std::ofstream f(path);
    f << "| case | targets | situations at alert | min CPA m | first manoeuvre | path overhead | overtook | "
         "thrash | score | result |\n"
      << "|---|---|---|---:|---|---:|---|---:|---:|---|\n";
    int pass = 0;
    for (const auto& r : results()) {
      f << row(r) << "\n";
      pass += r.pass ? 1 : 0;
    }
    f << "\n" << pass << " of " << results().size() << " cases pass.\n";
  }
};
[[maybe_unused]] ::testing::Environment* const kSuiteTable = ::testing::AddGlobalTestEnvironment(new SuiteTableWriter);

}  // namespace
}  // namespace forehand::scenario
