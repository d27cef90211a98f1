#include "sim/robot_motion.hpp"

namespace courier {

RobotMotion::RobotMotion(const Grid& grid, Cell start, double speed, MotionModel motion,
                         NavigatorOptions navigator)
    : grid_(&grid),
      speed_(speed),
      motion_(motion),
      navigator_options_(navigator),
      position_(start),
      goal_(start) {}

void RobotMotion::begin_leg(const std::vector<Cell>& planned, Cell goal) {
  goal_ = goal;
  path_ = planned;
  path_index_ = 0;
  if (path_.empty() || path_.front() != position_) path_.assign(1, position_);
  navigator_.reset();
}

std::optional<RobotMotion::Step> RobotMotion::next_step() {
  if (path_index_ + 1 < path_.size()) return Step{path_[++path_index_], 1.0 / speed_, true};
  if (!navigator_) navigator_.emplace(*grid_, position_, goal_, navigator_options_);
  const std::optional<Cell> step = navigator_->next();
  if (!step) return std::nullopt;
  return Step{*step, motion_.unplanned_time(1, navigator_->wall_following() ? 1 : 0, speed_),
              false};
}

DecisionPoint::Travel RobotMotion::travel_left(const LegMetric& metric) const {
  DecisionPoint::Travel rest;
  if (path_index_ + 1 < path_.size()) {
    rest.planned_cells = static_cast<int>(path_.size() - 1 - path_index_);
    rest.unplanned_distance = metric(path_.back(), goal_);
  } else {
    rest.unplanned_distance = metric(position_, goal_);
  }
  return rest;
}

}  // namespace courier
