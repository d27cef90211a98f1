#include "sim/navigator.hpp"

#include <cassert>
#include <cstdlib>
#include <limits>

namespace courier {

namespace {

// Directions are indices into kMoves (east, south, west, north): turning
// right (clockwise on a map drawn with y down) adds 1.
constexpr int turn(int direction, int quarter_turns) { return (direction + quarter_turns) % 4; }
constexpr int kRight = 1;
constexpr int kBack = 2;
constexpr int kLeft = 3;

int hand_turn(Hand hand) { return hand == Hand::left ? kLeft : kRight; }
Hand other(Hand hand) { return hand == Hand::left ? Hand::right : Hand::left; }
std::size_t side_index(Hand hand) { return hand == Hand::left ? 0 : 1; }

// The wall-following rule: hand side first, then ahead, the other side, back.
// Example (left hand, heading east, `#` blocked):
//     . # .        north is blocked, so the robot goes east;
//     . R .        had east been blocked too, south; then west (back).
//     . . .
int follow(const Grid& grid, Cell at, int heading, Hand hand) {
  const int h = hand_turn(hand);
  for (const int t : {h, 0, kBack + h, kBack}) {  // kBack + h: the opposite hand, mod 4
    const int d = turn(heading, t);
    if (grid.free(at + kMoves[static_cast<std::size_t>(d)])) return d;
  }
  return -1;
}

}  // namespace

Navigator::Navigator(const Grid& grid, Cell from, Cell goal, NavigatorOptions options)
    : grid_(&grid), position_(from), goal_(goal), options_(options) {
  assert(grid.free(from));
}

std::optional<Cell> Navigator::next() {
  if (arrived() || failed_) return std::nullopt;
  if (!following_) {
    const int d = greedy_direction();
    if (d >= 0) {
      move(d, false);
      return position_;
    }
    begin_hit();
  }
  const int d = wall_direction();
  if (d < 0) {
    failed_ = true;
    return std::nullopt;
  }
  move(d, true);
  return position_;
}

// The goal-ward moves, the axis with the larger remaining difference first
// (ties: x); the first free one, or -1.
int Navigator::greedy_direction() const {
  const int dx = goal_.x - position_.x;
  const int dy = goal_.y - position_.y;
  const int along_x = dx > 0 ? 0 : 2;
  const int along_y = dy > 0 ? 1 : 3;
  const bool x_first = std::abs(dx) >= std::abs(dy);
  for (const int d : {x_first ? along_x : along_y, x_first ? along_y : along_x}) {
    const bool useful = (d % 2 == 0) ? dx != 0 : dy != 0;
    if (useful && grid_->free(position_ + kMoves[static_cast<std::size_t>(d)])) return d;
  }
  return -1;
}

// A hit: remember H and its distance, and face so that the blocked
// goal-ward neighbour is on the first hand.
void Navigator::begin_hit() {
  const int dx = goal_.x - position_.x;
  const int dy = goal_.y - position_.y;
  const int blocked = std::abs(dx) >= std::abs(dy) ? (dx > 0 ? 0 : 2) : (dy > 0 ? 1 : 3);
  ++hits_;
  hit_ = position_;
  hit_distance_ = manhattan(position_, goal_);
  hand_ = options_.first_hand;
  heading_ = turn(blocked, kBack + hand_turn(hand_));  // hand side = blocked
  along_ = 0;
  reach_ = options_.first_budget;
  edge_used_ = false;
  first_move_ = {-1, -1};
  following_ = true;
}

// One move along H's contour, searching the current side (hand_) outward
// from H, or retracing toward H after a turn back. -1: the contour has been
// walked round without a leave cell, so the goal is unreachable.
int Navigator::wall_direction() {
  const std::ptrdiff_t sign = hand_ == options_.first_hand ? 1 : -1;
  const bool outward = along_ == 0 || (along_ > 0) == (sign > 0);
  if (outward) {
    const std::size_t side = side_index(hand_);
    const int d = follow(*grid_, position_, heading_, hand_);
    if (d < 0) return -1;  // an enclosed single cell
    if (along_ == 0 && first_move_[side] < 0) {
      first_move_[side] = d;
    } else if (along_ != 0 && position_ == hit_ && d == first_move_[side]) {
      return -1;  // a full circuit
    }
    const auto distance = static_cast<std::size_t>(std::abs(along_));
    const bool budget_spent = reach_ != 0 && distance >= reach_;
    const bool at_edge =
        options_.reverse_at_map_edge && !edge_used_ && along_ != 0 &&
        !grid_->in_bounds(position_ +
                          kMoves[static_cast<std::size_t>(turn(heading_, hand_turn(hand_)))]);
    if (!budget_spent && !at_edge) {
      along_ += sign;
      return d;
    }
    // Turn back: the other hand's rule retraces these cells exactly, back to
    // H, and then searches the other side, twice as far.
    if (at_edge) edge_used_ = true;
    hand_ = other(hand_);
    if (reach_ != 0) {
      reach_ = reach_ > std::numeric_limits<std::size_t>::max() / 2
                   ? std::numeric_limits<std::size_t>::max()
                   : 2 * reach_;
    }
    along_ -= sign;
    return turn(heading_, kBack);
  }
  along_ += sign;
  return follow(*grid_, position_, heading_, hand_);
}

void Navigator::move(int direction, bool wall) {
  position_ = position_ + kMoves[static_cast<std::size_t>(direction)];
  heading_ = direction;
  ++steps_;
  if (wall) {
    ++wall_steps_;
    mode_ = hand_ == Hand::left ? NavigatorMode::left_hand : NavigatorMode::right_hand;
    if (manhattan(position_, goal_) < hit_distance_) following_ = false;  // leave
  } else {
    mode_ = NavigatorMode::greedy;
  }
}

NavigatorRun navigate(const Grid& grid, Cell from, Cell goal, NavigatorOptions options,
                      std::size_t step_limit) {
  Navigator navigator(grid, from, goal, options);
  NavigatorRun run;
  run.path.push_back(from);
  while (run.path.size() <= step_limit) {
    const std::optional<Cell> cell = navigator.next();
    if (!cell) break;
    run.path.push_back(*cell);
  }
  run.steps = navigator.steps();
  run.wall_steps = navigator.wall_steps();
  run.arrived = navigator.arrived();
  run.failed = navigator.failed();
  return run;
}

}  // namespace courier
