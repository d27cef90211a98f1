// RobotMotion: the robot's travel along one leg, cell by cell: first the
// planned prefix at speed v, then the fallback Navigator at the motion
// model's unplanned speed. The Execution schedules each step as a kernel
// event and checks the invariants (no jump, no blocked cell); this only
// says where the next step goes and how long it takes.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "sim/decision_point.hpp"
#include "sim/grid.hpp"
#include "sim/leg_metric.hpp"
#include "sim/motion_model.hpp"
#include "sim/navigator.hpp"

namespace courier {

class RobotMotion {
 public:
  // `grid` outlives this.
  RobotMotion(const Grid& grid, Cell start, double speed, MotionModel motion,
              NavigatorOptions navigator);

  Cell position() const { return position_; }
  void move_to(Cell cell) { position_ = cell; }

  // Begins the leg to `goal` along `planned` if that path starts where the
  // robot stands; otherwise the whole leg is the navigator's.
  void begin_leg(const std::vector<Cell>& planned, Cell goal);
  void end_leg() { path_.clear(); }
  // The planned path of the leg under way (empty when none).
  const std::vector<Cell>& path() const { return path_; }

  struct Step {
    Cell to;
    double seconds = 0;
    bool along_plan = false;
  };
  // The next cell towards the goal and the time to reach it; nothing when
  // the navigator is stuck. Precondition: a leg is under way, not yet at its goal.
  std::optional<Step> next_step();

  // The rest of the leg under way, from where the robot stands; its
  // unplanned part measured by `metric` (the execution's).
  DecisionPoint::Travel travel_left(const LegMetric& metric) const;

 private:
  const Grid* grid_;
  double speed_;
  MotionModel motion_;
  NavigatorOptions navigator_options_;
  Cell position_;
  Cell goal_;
  std::vector<Cell> path_;  // planned prefix of the current leg
  std::size_t path_index_ = 0;
  std::optional<Navigator> navigator_;
};

}  // namespace courier
