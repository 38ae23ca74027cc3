#pragma once
// The helm's behavior interface. A behavior runs while its mode condition holds and returns an
// objective over the helm's course x speed grid, or nothing when it has nothing to say.

#include <fhmsg/density_sweep_t.hpp>
#include <fhmsg/density_t.hpp>

#include <algorithm>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "contacts/contact_ledger.hpp"
#include "geom/angles.hpp"
#include "ivp/objective.hpp"
#include "mission/fields.hpp"

namespace forehand::vehicles {

/// What every behavior sees of its vessel in one helm iteration.
struct HelmContext {
  double now = 0;         // mission seconds
  geom::Vec2 pos{0, 0};   // ownship position, metres
  double heading = 0;     // compass degrees
  double speed = 0;       // m/s
  /// The helm's previous decision (the course and speed being steered; NaN before the first).
  /// Differs from heading/speed while the vessel is still turning or changing speed.
  double desired_heading = std::numeric_limits<double>::quiet_NaN();
  double desired_speed = std::numeric_limits<double>::quiet_NaN();
  geom::Vec2 home{0, 0};  // the vessel's start position
  const ivp::Domain* domain = nullptr;
  /// The latest DENSITY for this vessel (nullptr before the first) and its age, mission seconds.
  const fhmsg::density_t* density = nullptr;
  double density_age = std::numeric_limits<double>::infinity();
  /// The latest DENSITY_SWEEP for this vessel (nullptr before the first; the density app sends
  /// none unless its sweep is on) and its age, mission seconds.
  const fhmsg::density_sweep_t* density_sweep = nullptr;
  double density_sweep_age = std::numeric_limits<double>::infinity();
  /// Other vessels as the helm tracks them (relayed NODE_REPORTs); nullptr when not tracked.
  const contacts::ContactLedger* contacts = nullptr;
};

/// A shape for viewers (published on VISUAL).
struct Visual {
  std::string label;       // e.g. "survey", "next_point"
  std::string kind;        // polygon | seglist | point | vector
  bool active = true;
  std::vector<geom::Vec2> points;
  bool operator==(const Visual&) const = default;
};

/// Parameters every behavior has (MOOS IvPBehavior names).
struct BehaviorCommon {
  std::string type;
  std::string name;
  double pwt = 100;          // priority weight
  std::string mode;          // the helm mode it runs in, e.g. SURVEYING (matches a ':' field of the mode)
  std::string on_complete;   // helm command applied when the behavior completes: RETURN, STATION, ALLSTOP or ""
  double duration = -1;      // mission seconds it runs before it completes (MOOS duration); < 0 = no limit
};

/// The `type:` names of every behavior kind (registry.cpp).
std::vector<std::string> behavior_types();

template <class V>
void visit(V& v, BehaviorCommon& c) {
  using mission::Limits;
  v("type", c.type, "behavior type", mission::Choices{behavior_types()});
  v("name", c.name, "behavior name (unique within the helm)");
  v("pwt", c.pwt, "priority weight", Limits::at_least(0));
  v("mode", c.mode, "helm mode the behavior runs in (SURVEYING, RETURNING, STATION-KEEPING, or any ':' field)");
  v("on_complete", c.on_complete, "command the helm applies when the behavior completes",
    mission::Choices{{"", "RETURN", "STATION", "ALLSTOP"}});
  v("duration", c.duration, "mission seconds of running before the behavior completes (-1: no limit; the clock starts at its first run)",
    Limits::at_least(-1));
}

class Behavior {
 public:
  explicit Behavior(BehaviorCommon common) : common_(std::move(common)) {}
  virtual ~Behavior() = default;

  /// One iteration while the mode condition holds; nullopt = nothing to contribute.
  virtual std::optional<ivp::Function> run(const HelmContext& ctx) = 0;
  /// The mode condition turned false after running.
  virtual void on_idle() {}
  /// True once, in the iteration where the behavior completed.
  virtual bool just_completed() { return false; }
  virtual void status(std::vector<std::string>& lines) const = 0;
  /// Priority weight of this iteration's objective: pwt, or less for a behavior whose relevance
  /// varies (AvdColregs: relevance x pwt).
  virtual double priority() const { return common_.pwt; }
  /// Hard limits that go with this iteration's objective (the helm's solver honours them across
  /// behaviors, ivp::Constraint); moved out, so call once after run().
  virtual std::vector<ivp::Constraint> take_constraints() { return {}; }
  /// The point this behavior is taking the vessel to, while it runs (the waypoint's next point);
  /// the helm publishes the first running behavior's on HELM_GOAL for apps that plan ahead.
  virtual std::optional<geom::Vec2> goal() const { return std::nullopt; }
  /// Shapes to show; the helm publishes those that changed.
  virtual std::vector<Visual> visuals() const { return {}; }
  virtual int waypoints_reached() const { return 0; }
  virtual int laps() const { return 0; }
  /// True when the helm should drop the behavior (a completed spawned avoidance).
  virtual bool retired() const { return false; }
  /// Non-empty when the behavior cannot produce a safe objective: the helm then stops the vessel.
  const std::string& error() const { return error_; }

  /// The `duration` clock (MOOS duration, idle time counting): true from the iteration at or after
  /// `duration` mission seconds since the first run; the helm then completes the behavior once.
  bool out_of_time(double now) {
    if (common_.duration < 0) return false;
    if (first_run_ < 0) first_run_ = now;
    return now - first_run_ >= common_.duration;
  }
  /// True once: the iteration the duration ran out (the helm applies on_complete then).
  bool take_timeout() {
    if (timed_out_) return false;
    timed_out_ = true;
    return true;
  }
  /// Seconds left of the duration (infinite without one).
  double time_left(double now) const {
    if (common_.duration < 0) return std::numeric_limits<double>::infinity();
    return first_run_ < 0 ? common_.duration : std::max(0.0, common_.duration - (now - first_run_));
  }

  const BehaviorCommon& common() const { return common_; }
  const std::string& name() const { return common_.name; }

  /// A live update (POKE): this behavior, built from the updated entry, replaces `old` (same type
  /// and name). It takes over the duration clock and whatever carry_state keeps, as MOOS's
  /// setParam on the running behavior would.
  void continue_from(const Behavior& old) {
    first_run_ = old.first_run_;
    timed_out_ = old.timed_out_;
    carry_state(old);
  }

 protected:
  /// What a behavior keeps of its predecessor across a live update; `old` is of the same class.
  virtual void carry_state(const Behavior& old) { (void)old; }

  std::string error_;

 private:
  BehaviorCommon common_;
  double first_run_ = -1;
  bool timed_out_ = false;
};

}  // namespace forehand::vehicles
