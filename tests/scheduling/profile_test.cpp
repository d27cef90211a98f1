// Performance profiles: evaluation, and validation that names the bad field.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "random_instances.hpp"
#include "scheduling/path_profile.hpp"
#include "scheduling/tour_profile.hpp"

namespace courier::scheduling {
namespace {

std::string message_of(auto&& make) {
  try {
    make();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no exception)";
}

bool mentions(const std::string& message, const std::string& field) {
  return message.find(field) != std::string::npos;
}

}  // namespace

TEST_CASE("the paper's profile is b d/v unplanned, a d/v at delta* = tau_pt d, slope c between") {
  const PathProfile p = PathProfile::paper(1.0, 3.0, 0.5, 2.0);  // c = 2 / (0.5 * 2) = 2
  REQUIRE(p.segments() == 1);
  CHECK(p.slope(0) == 2.0);
  CHECK(p.travel_time(10, 0) == doctest::Approx(15.0));
  CHECK(p.max_useful_deliberation(10) == 5.0);
  CHECK(p.travel_time(10, 5) == doctest::Approx(5.0));
  CHECK(p.travel_time(10, 2) == doctest::Approx(15.0 - 2 * 2));
  CHECK(p.travel_time(10, 50) == doctest::Approx(5.0));  // constant past delta*
  REQUIRE(p.paper_parameters().has_value());
  CHECK(p.paper_parameters()->tau_pt == 0.5);
}

TEST_CASE("the paper's profile is the two-point case (0, b/v), (tau_pt, a/v) of the general form") {
  const PathProfile paper = PathProfile::paper(1.07, 3.0, 1.1, 1.5);
  const PathProfile general = PathProfile::piecewise({{0, 3.0 / 1.5}, {1.1, 1.07 / 1.5}});
  for (double delta : {0.0, 0.3, 7.0, 11.0, 20.0})
    CHECK(paper.travel_time(10, delta) == doctest::Approx(general.travel_time(10, delta)));
}

TEST_CASE(
    "a general profile interpolates per cell, T(d, delta) = d y(delta/d), and scales with d") {
  const PathProfile p =
      PathProfile::piecewise({{0, 2.34}, {0.5, 1.96}, {1, 1.71}, {3, 1.39}, {17, 1.05}});
  CHECK(p.segments() == 4);
  CHECK(p.per_cell_travel(0.25) == doctest::Approx(2.15));
  CHECK(p.per_cell_travel(2.0) == doctest::Approx(1.55));
  CHECK(p.per_cell_travel(100) == 1.05);
  CHECK(p.travel_time(20, 10) == doctest::Approx(20 * 1.96));
  testing::Draw draw(7);
  for (int n = 0; n < 100; ++n) {
    const double d = draw.uniform(1, 50), delta = draw.uniform(0, 400), g = draw.uniform(0.1, 9);
    CHECK(p.travel_time(g * d, g * delta) == doctest::Approx(g * p.travel_time(d, delta)));
  }
}

TEST_CASE("a == b is a profile where planning never helps") {
  const PathProfile p = PathProfile::paper(2.0, 2.0, 0.5, 1.0);
  CHECK(p.segments() == 0);
  CHECK(p.max_useful_deliberation(10) == 0);
  CHECK(p.travel_time(10, 3) == 20.0);
}

TEST_CASE("invalid paper parameters are rejected naming the field") {
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(mentions(message_of([] { PathProfile::paper(1, 3, 0.5, 0); }), "speed"));
  CHECK(mentions(message_of([] { PathProfile::paper(1, 3, 0.5, -1); }), "speed"));
  CHECK(mentions(message_of([] { PathProfile::paper(0, 3, 0.5, 1); }), "a:"));
  CHECK(mentions(message_of([] { PathProfile::paper(2, 1, 0.5, 1); }), "b:"));
  CHECK(mentions(message_of([] { PathProfile::paper(1, 3, 0, 1); }), "tau_pt"));
  CHECK(mentions(message_of([=] { PathProfile::paper(1, inf, 0.5, 1); }), "b:"));
  CHECK(mentions(message_of([] { PathProfile::paper(1, 3, std::nan(""), 1); }), "tau_pt"));
}

TEST_CASE("invalid breakpoint lists are rejected naming the index") {
  using B = std::vector<Breakpoint>;
  CHECK(mentions(message_of([] { PathProfile::piecewise(B{}); }), "breakpoints"));
  CHECK(mentions(message_of([] {
                   PathProfile::piecewise(B{{0.5, 2}, {1, 1}});
                 }),
                 "breakpoints[0]"));
  CHECK(mentions(message_of([] {
                   PathProfile::piecewise(B{{0, 3}, {1, 2}, {1, 1}});
                 }),
                 "breakpoints[2]: x"));
  CHECK(mentions(message_of([] {
                   PathProfile::piecewise(B{{0, 3}, {1, 2}, {2, 2}});
                 }),
                 "breakpoints[2]: y"));
  CHECK(mentions(message_of([] {
                   PathProfile::piecewise(B{{0, 3}, {1, 2.5}, {2, 1}});
                 }),
                 "breakpoints[2]: not convex"));
  CHECK(mentions(message_of([] {
                   PathProfile::piecewise(B{{0, 3}, {1, -1}});
                 }),
                 "breakpoints[1]: y"));
  CHECK(mentions(message_of([] {
                   PathProfile::piecewise(B{{0, 3}, {std::nan(""), 1}});
                 }),
                 "breakpoints[1]: x"));
  // Collinear points are fine: equal slopes are convex.
  CHECK(PathProfile::piecewise(B{{0, 3}, {1, 2}, {2, 1}}).segments() == 2);
}

TEST_CASE("tour improvement: g(0) = D_S, g falls toward D* as e^{-lambda t/t0}") {
  const TourProfile tour(15.0, 0.29, 0.2);
  CHECK(tour.expected_length(40, 24, 0) == 40.0);
  CHECK(tour.expected_length(40, 24, 0.2) == doctest::Approx(15 + 25 * std::exp(-0.29)));
  CHECK(tour.expected_length(40, 24, 1e4) == doctest::Approx(15.0));
}

TEST_CASE("lambda(n) interpolates its table and refuses to extrapolate") {
  const TourProfile tour(10.0, {{10, 0.5}, {20, 0.3}, {30, 0.2}}, 1.0);
  CHECK(tour.lambda_for(10) == 0.5);
  CHECK(tour.lambda_for(15) == doctest::Approx(0.4));
  CHECK(tour.lambda_for(27) == doctest::Approx(0.23));
  CHECK(message_of([&] { tour.lambda_for(40); }) == "no lambda for n = 40: calibrated for 10..30");
  CHECK(message_of([&] { tour.lambda_for(9); }) == "no lambda for n = 9: calibrated for 10..30");
}

TEST_CASE("D* of part of the tour: a calibrated table D*(n), else sqrt(n / whole) of the whole's") {
  const TourProfile plain(100.0, 0.3, 1.0);
  CHECK(plain.optimal_length_for(13, 13) == 100.0);
  CHECK(plain.optimal_length_for(4, 16) == doctest::Approx(50.0));  // sqrt(4 / 16)
  CHECK(plain.calibrated_for(2));
  const TourProfile table = plain.with_optimal_lengths({{4, 30.0}, {8, 50.0}, {16, 90.0}});
  CHECK(table.optimal_length_for(16, 16) == 100.0);  // the whole tour's own D*
  CHECK(table.optimal_length_for(8, 16) == 50.0);
  CHECK(table.optimal_length_for(6, 16) == doctest::Approx(40.0));
  CHECK(table.optimal_length_for(12, 16) == doctest::Approx(70.0));
  CHECK(table.calibrated_for(4));
  CHECK_FALSE(table.calibrated_for(3));
  CHECK_FALSE(table.calibrated_for(17));
  CHECK(message_of([&] { table.optimal_length_for(3, 16); }) ==
        "no optimal_length for n = 3: calibrated for 4..16");
  CHECK(table.lambda_for(3) == 0.3);  // lambda itself has no range
  CHECK(mentions(message_of([&] { plain.with_optimal_lengths({}); }), "optimal_length"));
  CHECK(mentions(message_of([&] {
                   plain.with_optimal_lengths({{4, 1.0}, {4, 2.0}});
                 }),
                 "optimal_length[1].n"));
  CHECK(mentions(message_of([&] {
                   plain.with_optimal_lengths({{4, -1.0}});
                 }),
                 "optimal_length[0].length"));
}

TEST_CASE("invalid tour profiles are rejected naming the field") {
  CHECK(mentions(message_of([] { TourProfile(-1, 0.3, 1); }), "optimal_length"));
  CHECK(mentions(message_of([] { TourProfile(1, 0, 1); }), "lambda"));
  CHECK(mentions(message_of([] { TourProfile(1, 0.3, 0); }), "exchange_time"));
  CHECK(mentions(message_of([] { TourProfile(1, std::vector<LambdaPoint>{}, 1); }), "lambda"));
  CHECK(mentions(message_of([] { TourProfile(1, {{10, 0.3}, {10, 0.2}}, 1); }), "lambda[1].n"));
  CHECK(mentions(message_of([] {
                   TourProfile(1, {{10, 0.3}, {12, -0.2}}, 1);
                 }),
                 "lambda[1].lambda"));
}

}  // namespace courier::scheduling
