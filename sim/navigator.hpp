// Navigator: the obstacle-avoidance fallback, what the robot does where it
// has no planned path. One cell per call, so the kernel can move the robot
// one cell per event.
//
// Algorithm: greedy steps toward the goal plus Bug-family wall following
// (Lumelsky & Stepanov, "Path-planning strategies for a point mobile
// automaton moving amidst unknown obstacles of arbitrary shape",
// Algorithmica 1987), leaving at the first boundary cell strictly closer to
// the goal than the hit point (as in Bug1's analysis and DistBug, Kamon &
// Rivlin 1997) and a doubling, alternating-hand search along the contour (the
// cow-path strategy of Baeza-Yates, Culberson & Rawlins, 1993).
//
//   greedy   step to a free 4-neighbour that lowers the Manhattan distance
//            to the goal (the axis with the larger remaining difference
//            first). If none is free, the cell is a hit point H.
//   wall     follow the blocked cluster met at H, keeping it on one hand
//            (left hand: try left, ahead, right, back). Leave as soon as
//            the robot stands on a cell strictly closer to the goal than H.
//            The follower walks at most `first_budget` cells along the
//            contour on one side, then retraces (the other hand's rule
//            walks the same cells backwards exactly) and searches the other
//            side twice as far, and so on. Optionally the first contact
//            with the map edge ends a side's search early, once per hit.
//
// Worked example (left hand, `#` blocked, x right, y down):
//     ..Ged     S walks north to H, where north is blocked. Wall on the
//     .###c     left: a, b, c, d (distances to G 3, 4, 3, 2, none below
//     ..Hab     H's 2), then e (1): leave, greedy west to G. 7 moves, d = 3.
//     ..S..
//
// Guarantee: arrives whenever the goal is reachable, and reports failure
// (failed()) otherwise, after a bounded number of steps. Why: greedy steps
// only approach the goal and each leave cell is strictly closer than its hit
// point, so hit points get strictly closer (at most d(start) of them). The
// follower, moving 4-connected, keeps one 8-connected blocked cluster K
// (with the outside of the map if K touches the edge) on its hand and
// visits every free cell 4-adjacent to K on the robot's side of K. If the
// goal is reachable, the last cell of K on a monotone path from H's blocked
// neighbour to the goal is followed by such a free cell, strictly closer
// than H. So each contour holds a leave cell, or else the goal is
// unreachable: a full circuit (the first contour move out of H repeated)
// without a leave cell means failure.
// Trap: blocked cells touching only at a corner are one wall (the robot
// cannot pass between them), and a hit point may legitimately be passed
// more than once in one circuit; circuits are detected by (cell, move), not
// by cell.
// Measured (64 x 64, p = 0.2, 20,000 random reachable pairs): all arrive,
// mean path 1.34 d, p99 3.2 d; Moving AI rooms 2.6-3.1 d (2.3-2.6 x BFS),
// maze512-32-9 53 d (9.1 x BFS, max 66 x BFS). Without the budget or the
// edge rule, rooms and border-touching clusters cost up to 50-150 d.
// Uses only the 4 neighbours' blocked state (the map edge reads as blocked)
// and its memory of the current hit point.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "sim/grid.hpp"

namespace courier {

enum class Hand : std::uint8_t { left, right };

// The rule that produced a move.
enum class NavigatorMode : std::uint8_t { greedy, left_hand, right_hand };

struct NavigatorOptions {
  Hand first_hand = Hand::left;  // hand of each hit's first search
  // Cells walked along the contour on the first side before turning back;
  // each later side goes twice as far as the one before. 0: no budget, one
  // side until a leave cell, the edge (see below) or a full circuit.
  std::size_t first_budget = 64;
  // End a side's search at its first contact with the map edge (once per
  // hit point): clusters touching the edge otherwise send the robot round
  // the whole border.
  bool reverse_at_map_edge = true;
};

class Navigator {
 public:
  // Preconditions: `from` is a free cell of `grid`; `grid` outlives this.
  Navigator(const Grid& grid, Cell from, Cell goal, NavigatorOptions options = {});

  // The next cell to move to (4-adjacent to position(), free), or nothing
  // once arrived or failed. Each call moves the robot there.
  std::optional<Cell> next();

  Cell position() const { return position_; }
  Cell goal() const { return goal_; }
  bool arrived() const { return position_ == goal_; }
  bool failed() const { return failed_; }

  std::size_t steps() const { return steps_; }
  // Cells moved while wall following (the motion model may price them).
  std::size_t wall_steps() const { return wall_steps_; }
  // Mode of the last move (greedy before the first).
  NavigatorMode mode() const { return mode_; }
  bool wall_following() const { return mode_ != NavigatorMode::greedy; }
  // Hit points met so far; their distances to the goal strictly decrease.
  std::size_t hits() const { return hits_; }

 private:
  int greedy_direction() const;  // index into kMoves, or -1 if none is free
  void begin_hit();
  int wall_direction();  // -1: failed
  void move(int direction, bool wall);

  const Grid* grid_;
  Cell position_;
  Cell goal_;
  NavigatorOptions options_;
  bool failed_ = false;
  std::size_t steps_ = 0;
  std::size_t wall_steps_ = 0;
  std::size_t hits_ = 0;
  NavigatorMode mode_ = NavigatorMode::greedy;
  bool following_ = false;  // the next move is a wall-following move

  // The current hit: H, its distance, and where the robot is on H's contour.
  Cell hit_;
  int hit_distance_ = 0;
  int heading_ = 0;           // direction of the last move (initially, H's)
  Hand hand_ = Hand::left;    // the side being searched, by its hand
  std::ptrdiff_t along_ = 0;  // cells from H along the contour, + on the first side
  std::size_t reach_ = 0;     // how far this side's search goes (0: no limit)
  bool edge_used_ = false;
  std::array<int, 2> first_move_{-1, -1};  // first move out of H, per hand
};

// A whole run, for tests and calibration.
struct NavigatorRun {
  std::vector<Cell> path;  // from the start, every cell entered
  std::size_t steps = 0;
  std::size_t wall_steps = 0;
  bool arrived = false;
  bool failed = false;  // detected unreachable (else: step_limit was hit)
};

NavigatorRun navigate(const Grid& grid, Cell from, Cell goal, NavigatorOptions options,
                      std::size_t step_limit);

}  // namespace courier
