// ClosedLoopModel: everything a closed-loop scheduler (pr1-cl, pr2-cl,
// pr3-cl, pr1-dp, pr1-voc) prices a decision with, built once per run from
// the resolved scenario's plain values (a profile, its classes of leg
// length, the calibration's measured legs) and asked at every decision.
//
// What it answers:
//   - what a leg still incomplete after w seconds can expect from more
//     planning (incomplete_profile.hpp; without measured legs, or too few
//     of them, its own profile shifted by w),
//   - the profile each leg not begun yet is priced with: its class's, or,
//     when the loop prices by expected use, that profile in the planning
//     legs of its class are expected to use (expected_use.hpp), and the
//     allotment under which a leg is expected to use a given amount,
//   - the outlook a monitor decides the search under way by
//     (search_outlook.hpp),
//   - the remaining Pr-I at a state (run_state.hpp), with all of the above.
//
// Why one object: the closed loop's pricing was nested closures, which
// nothing could print or test as a whole; describe() prints it.
#pragma once

#include <cstddef>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scheduling/incomplete_profile.hpp"
#include "scheduling/leg_spread.hpp"
#include "scheduling/path_profile.hpp"
#include "scheduling/run_state.hpp"
#include "scheduling/search_outlook.hpp"

namespace courier::scheduling {

class ClosedLoopModel {
 public:
  struct Inputs {
    PathProfile profile;  // the pooled profile of the legs' order, rescaled to the run
    // Profiles conditioned on leg length: increasing upper bounds of d and
    // bounds.size() + 1 profiles; both empty: none (every leg `profile`).
    std::vector<double> class_bounds = {};
    std::vector<PathProfile> class_profiles = {};
    // The calibration's measured legs the statistics are computed from;
    // null: none (the closed loop falls back to its profiles).
    std::shared_ptr<const LegSpread> spread = nullptr;
    double expansion_cost = 0;  // seconds per expansion (the spread's budgets)
    double speed = 1;           // cells per second along a planned path
    // Price the legs not begun yet by the planning they are expected to use
    // (a closed loop in the given order, which gets back what a complete plan
    // leaves of its allotment); needs a spread.
    bool expected_use = false;
  };

  explicit ClosedLoopModel(Inputs inputs);

  const PathProfile& profile() const { return in_.profile; }
  double speed() const { return in_.speed; }
  // Open legs are priced with a profile each (classes or expected use).
  bool has_open_profiles() const { return !table_.empty() || !in_.class_profiles.empty(); }
  // The profile a leg of d cells not begun yet is priced with (the model's
  // own: valid as long as it).
  const PathProfile& open_profile(double d) const;
  // Open legs are priced by expected use: decisions give them
  // allotment_for_use's allotment.
  bool prices_by_use() const { return !table_.empty(); }
  // The allotment under which a leg of d cells is expected to use `use`
  // seconds (expected_use.hpp's inverse); `use` itself without measured legs.
  double allotment_for_use(double d, double use) const;
  // The profile, from now on, of a leg of d cells still incomplete after
  // `work` seconds. The measured legs' is computed once per (d, work): a
  // forecast's draws reach the same monitoring points again and again.
  PathProfile incomplete(double d, double work) const;
  // The outlook of a search on a leg of d cells; null without measured
  // legs or monitoring points (the leg is then planned as pr1-cl would).
  // Computed once per d (every decision on the leg asks), and valid as long
  // as the model.
  const SearchOutlook* outlook(double d) const;
  // The robot's travel along `planned_cells` of a planned path and then
  // `unplanned_distance` cells on no plan.
  double travel(int planned_cells, int unplanned_distance) const;

  // The remaining Pr-I at `now`: the robot busy for `robot_busy` seconds,
  // the `open` legs to plan, the first with `work_done` seconds of planning
  // (clamped to its useful planning), a Pr-III `window`.
  RunState state(double now, double robot_busy, std::vector<double> open, double work_done,
                 double window = 0) const;

  // Several lines for people: the profile, the classes, the measured legs
  // and how open legs are priced.
  std::string describe() const;

 private:
  const PathProfile& class_profile(double d) const;
  // incomplete_profile's answer for (d, work), memoised; needs a spread.
  const std::optional<PathProfile>& measured_incomplete(double d, double work) const;

  Inputs in_;
  // [own class][spread class]: the expected-use profiles; empty unless expected_use.
  std::vector<std::vector<PathProfile>> table_;
  // [spread class]: its legs' complete costs, sorted; empty unless expected_use.
  std::vector<std::vector<double>> sorted_needs_;
  // What decisions asked for so far: the outlooks by d (null: none), the
  // measured legs' incomplete profiles by (d, work) (none: too few legs),
  // and the legs they average by (class, how many are left). Map nodes are
  // stable, so the references handed out stay valid.
  struct Memo {
    std::mutex mutex;
    std::map<double, std::unique_ptr<const SearchOutlook>> outlooks;
    std::map<std::pair<double, double>, std::optional<PathProfile>> incomplete;
    std::map<std::pair<std::size_t, std::size_t>, IncompleteLegs> incomplete_legs;
  };
  std::shared_ptr<Memo> memo_ = std::make_shared<Memo>();
};

}  // namespace courier::scheduling
