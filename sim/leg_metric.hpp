// LegMetric: the distance by which the schedulers and the tour planners judge
// a pair of cells before any path between them is planned.
//
// Manhattan on a world without landmarks (every standard world, and a map
// with `planning: {landmarks: 0}`): the paper's model. With a landmark table
// (landmarks.hpp), the landmark bound max(Manhattan, max_i |D_i(a) - D_i(b)|),
// which on a map with detours is far closer to the true shortest distance
// (a maze: true / Manhattan 4.1 on average). Both are lower bounds on the
// true distance, and both are known offline: the map is known before any
// delivery is.
//
// A value type: copies share the table.
#pragma once

#include <memory>
#include <utility>

#include "sim/grid.hpp"
#include "sim/landmarks.hpp"

namespace courier {

class LegMetric {
 public:
  LegMetric() = default;  // Manhattan
  explicit LegMetric(std::shared_ptr<const Landmarks> landmarks)
      : landmarks_(std::move(landmarks)) {}

  int operator()(Cell a, Cell b) const {
    return landmarks_ && landmarks_->count() > 0 ? landmarks_->lower_bound(a, b) : manhattan(a, b);
  }
  // Whether it is the landmark bound (else Manhattan).
  bool uses_landmarks() const { return landmarks_ && landmarks_->count() > 0; }
  const std::shared_ptr<const Landmarks>& landmarks() const { return landmarks_; }

 private:
  std::shared_ptr<const Landmarks> landmarks_;
};

}  // namespace courier
