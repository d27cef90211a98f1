// TourProfile: expected tour length after t seconds of tour improvement.
//
// What: Boddy & Dean section 4.2: 2-opt exchanges, each taking t0 seconds,
// improve a tour of initial length D_S toward the expected optimum D* as
//     g(t) = D* + exp(-lambda t / t0) (D_S - D*),
// convex and falling in t (when D_S > D*). lambda depends on the number of
// locations n the improvement works on (paper: 0.29 at n = 24): either one
// value for every n, or a table calibrated at some n, interpolated linearly
// between them.
// Trap: never extrapolate. Outside the table lambda_for(n) throws
// "no lambda for n = 40: calibrated for 10..30".
// Validated on construction (std::invalid_argument naming the field):
// optimal_length >= 0, lambda > 0, exchange_time > 0, all finite; table n
// strictly increasing.
#pragma once

#include <cstddef>
#include <vector>

namespace courier::scheduling {

struct LambdaPoint {
  std::size_t n;  // number of locations
  double lambda;
};

class TourProfile {
 public:
  // One lambda for every n.
  TourProfile(double optimal_length, double lambda, double exchange_time);
  // lambda(n) interpolated linearly between calibrated points.
  TourProfile(double optimal_length, std::vector<LambdaPoint> lambda_table, double exchange_time);

  double optimal_length() const { return optimal_length_; }
  double exchange_time() const { return exchange_time_; }
  const std::vector<LambdaPoint>& lambda_table() const { return table_; }  // empty: constant
  // Whether lambda(n) was calibrated (always, with one lambda for every n).
  bool calibrated_for(std::size_t n) const;
  // Throws std::invalid_argument outside the calibrated range (!calibrated_for(n)).
  double lambda_for(std::size_t n) const;

  // g(t) for a tour of n locations and initial length initial_length.
  double expected_length(double initial_length, std::size_t n, double t) const;

 private:
  double optimal_length_;
  double lambda_ = 0;  // used when table_ is empty
  std::vector<LambdaPoint> table_;
  double exchange_time_;
};

}  // namespace courier::scheduling
