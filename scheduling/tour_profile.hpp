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
// D* of part of the tour (Pr-III improves the suffix l_i..l_k, n_i = k - i + 1
// locations): optimal_length_for(n, whole). With a calibrated table D*(n)
// (with_optimal_lengths; the default tour model of grid scenarios has one)
// it is D*(n); otherwise optimal_length() is the whole tour's D* and a part
// of n of its `whole` locations gets optimal_length() sqrt(n / whole): for n
// random locations in an area A, D* ~ kappa sqrt(n A) (Beardwood, Halton and
// Hammersley), kappa taken constant (scheduling/README.md, "Pr-III").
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

struct OptimalLengthPoint {
  std::size_t n;  // number of locations
  double length;  // D*(n)
};

class TourProfile {
 public:
  // One lambda for every n.
  TourProfile(double optimal_length, double lambda, double exchange_time);
  // lambda(n) interpolated linearly between calibrated points.
  TourProfile(double optimal_length, std::vector<LambdaPoint> lambda_table, double exchange_time);

  // A copy with D*(n) calibrated per number of locations, interpolated
  // linearly between the points and never extrapolated. Validated as the
  // lambda table is (std::invalid_argument naming "optimal_length[i]").
  TourProfile with_optimal_lengths(std::vector<OptimalLengthPoint> table) const;

  double optimal_length() const { return optimal_length_; }
  double exchange_time() const { return exchange_time_; }
  const std::vector<LambdaPoint>& lambda_table() const { return table_; }  // empty: constant
  const std::vector<OptimalLengthPoint>& optimal_lengths() const { return optimal_table_; }
  // Whether lambda(n) (and D*(n), with a table of them) was calibrated
  // (always, with one lambda for every n and no D* table).
  bool calibrated_for(std::size_t n) const;
  // D* of a tour over n of the whole tour's `whole` locations (see above):
  // optimal_length() when n == whole. Throws std::invalid_argument outside a
  // D* table's range.
  double optimal_length_for(std::size_t n, std::size_t whole) const;
  // Throws std::invalid_argument outside the lambda table's range.
  double lambda_for(std::size_t n) const;

  // g(t) for a tour of n locations and initial length initial_length.
  double expected_length(double initial_length, std::size_t n, double t) const;

 private:
  double optimal_length_;
  double lambda_ = 0;  // used when table_ is empty
  std::vector<LambdaPoint> table_;
  std::vector<OptimalLengthPoint> optimal_table_;  // empty: sqrt(n / whole) scaling
  double exchange_time_;
};

}  // namespace courier::scheduling
