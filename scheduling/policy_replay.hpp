// A closed loop's policy (closed_loop_policy.hpp) replayed on legs whose
// outcomes are known: what the run would do if each leg needed the planning
// and travelled as a measured leg did. The forecast of a closed loop's
// completion (tools/runs/closed_loop_forecast.hpp) replays it on drawn legs.
//
// The decisions come where the execution takes them (sim/execution.hpp),
// from the same policy object: a slice its allotment ends before the path is
// complete is a decision (a monitoring point: it costs the monitoring cost
// and may plan on); a slice's end is a decision for the legs after it, and
// the next slice starts at once; every arrival but the last is a decision
// that may resize the slice under way. A leg departs at the later of the
// robot's arrival and its planning's end, and travels its multiplier at
// the planning it got times the pooled travel there (a complete plan: at the
// last budget). At a decision the robot's remaining travel is the replayed
// one. Time is continuous: a decision to plan on by less than one expansion
// stops, as the execution's whole expansions do.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "scheduling/closed_loop_policy.hpp"
#include "scheduling/leg_spread.hpp"
#include "scheduling/path_profile.hpp"

namespace courier::scheduling {

// One leg of a replayed run: d cells, `need` seconds of planning to a
// complete path, its measured leg (travel multipliers, not null).
struct ReplayedLeg {
  double distance = 0;
  double need = 0;
  const LegSpread::Leg* measured = nullptr;
};

// How the run starts: the processor and the robot free from `start`; the
// first slice's allotments from the up-front plan, or with `decide_first` a
// decision at `start` replaces them (the end of Pr-II's tour improvement).
// Legs before `prefix` keep the given order.
struct ReplayStart {
  double start = 0;
  bool decide_first = false;
  std::size_t prefix = 0;
};

struct PolicyRun {
  double completion = 0;
  std::vector<double> begin, end;  // per leg
  std::size_t decisions = 0;
};

// `allotments`: one per leg. `pooled` is the profile the spread was measured
// against, `expansion_cost` seconds per expansion (the spread's budgets).
PolicyRun replay_policy(const ClosedLoopPolicy& policy, std::span<const ReplayedLeg> legs,
                        std::span<const double> allotments, const LegSpread& spread,
                        const PathProfile& pooled, double expansion_cost, ReplayStart start = {});

}  // namespace courier::scheduling
