#include "scheduling/tour_profile.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "scheduling/scheduling_error.hpp"

namespace courier::scheduling {
namespace {

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

void check_common(double optimal_length, double exchange_time) {
  if (!(std::isfinite(optimal_length) && optimal_length >= 0))
    throw SchedulingError(
        SchedulingError::Code::bad_argument,
        "optimal_length: must be a finite number >= 0, got " + num(optimal_length));
  if (!(std::isfinite(exchange_time) && exchange_time > 0))
    throw SchedulingError(SchedulingError::Code::bad_argument,
                          "exchange_time: must be a finite number > 0, got " + num(exchange_time));
}

void check_lambda(double lambda, const std::string& field) {
  if (!(std::isfinite(lambda) && lambda > 0))
    throw SchedulingError(SchedulingError::Code::bad_argument,
                          field + ": must be a finite number > 0, got " + num(lambda));
}

}  // namespace

TourProfile::TourProfile(double optimal_length, double lambda, double exchange_time)
    : optimal_length_(optimal_length), lambda_(lambda), exchange_time_(exchange_time) {
  check_common(optimal_length, exchange_time);
  check_lambda(lambda, "lambda");
}

TourProfile::TourProfile(double optimal_length, std::vector<LambdaPoint> lambda_table,
                         double exchange_time)
    : optimal_length_(optimal_length),
      table_(std::move(lambda_table)),
      exchange_time_(exchange_time) {
  check_common(optimal_length, exchange_time);
  if (table_.empty())
    throw SchedulingError(SchedulingError::Code::bad_argument, "lambda: the table is empty");
  for (std::size_t i = 0; i < table_.size(); ++i) {
    const std::string at = "lambda[" + std::to_string(i) + "]";
    check_lambda(table_[i].lambda, at + ".lambda");
    if (i > 0 && table_[i].n <= table_[i - 1].n)
      throw SchedulingError(SchedulingError::Code::bad_argument,
                            at + ".n: must be greater than the previous n (" +
                                std::to_string(table_[i - 1].n) + "), got " +
                                std::to_string(table_[i].n));
  }
}

TourProfile TourProfile::with_optimal_lengths(std::vector<OptimalLengthPoint> table) const {
  if (table.empty())
    throw SchedulingError(SchedulingError::Code::bad_argument,
                          "optimal_length: the table is empty");
  for (std::size_t i = 0; i < table.size(); ++i) {
    const std::string at = "optimal_length[" + std::to_string(i) + "]";
    if (!(std::isfinite(table[i].length) && table[i].length >= 0))
      throw SchedulingError(
          SchedulingError::Code::bad_argument,
          at + ".length: must be a finite number >= 0, got " + num(table[i].length));
    if (i > 0 && table[i].n <= table[i - 1].n)
      throw SchedulingError(SchedulingError::Code::bad_argument,
                            at + ".n: must be greater than the previous n (" +
                                std::to_string(table[i - 1].n) + "), got " +
                                std::to_string(table[i].n));
  }
  TourProfile copy = *this;
  copy.optimal_table_ = std::move(table);
  return copy;
}

bool TourProfile::calibrated_for(std::size_t n) const {
  const bool lambda = table_.empty() || (n >= table_.front().n && n <= table_.back().n);
  const bool optimal =
      optimal_table_.empty() || (n >= optimal_table_.front().n && n <= optimal_table_.back().n);
  return lambda && optimal;
}

double TourProfile::optimal_length_for(std::size_t n, std::size_t whole) const {
  if (n == whole) return optimal_length_;
  if (optimal_table_.empty())
    return optimal_length_ * std::sqrt(static_cast<double>(n) / static_cast<double>(whole));
  const auto& t = optimal_table_;
  if (n < t.front().n || n > t.back().n)
    throw SchedulingError(SchedulingError::Code::uncalibrated,
                          "no optimal_length for n = " + std::to_string(n) + ": calibrated for " +
                              std::to_string(t.front().n) + ".." + std::to_string(t.back().n));
  std::size_t i = 0;
  while (t[i].n < n) ++i;
  if (t[i].n == n) return t[i].length;
  const double f = static_cast<double>(n - t[i - 1].n) / static_cast<double>(t[i].n - t[i - 1].n);
  return t[i - 1].length + f * (t[i].length - t[i - 1].length);
}

double TourProfile::lambda_for(std::size_t n) const {
  if (table_.empty()) return lambda_;
  if (n < table_.front().n || n > table_.back().n)
    throw SchedulingError(SchedulingError::Code::uncalibrated,
                          "no lambda for n = " + std::to_string(n) + ": calibrated for " +
                              std::to_string(table_.front().n) + ".." +
                              std::to_string(table_.back().n));
  std::size_t i = 0;
  while (table_[i].n < n) ++i;
  if (table_[i].n == n) return table_[i].lambda;
  const LambdaPoint& lo = table_[i - 1];
  const LambdaPoint& hi = table_[i];
  const double f = static_cast<double>(n - lo.n) / static_cast<double>(hi.n - lo.n);
  return lo.lambda + f * (hi.lambda - lo.lambda);
}

double TourProfile::expected_length(double initial_length, std::size_t n, double t) const {
  return optimal_length_ +
         std::exp(-lambda_for(n) * t / exchange_time_) * (initial_length - optimal_length_);
}

}  // namespace courier::scheduling
