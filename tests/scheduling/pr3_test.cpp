// Pr-III: the split of prefix planning and tour improvement is exact (GLPK's
// simplex on the prefix's LP with the improvement window), the choice of
// prefix and whole number of exchanges is the least of its model (every
// prefix and every number of exchanges evaluated independently), every
// schedule is feasible, and it is never worse than Pr-I or Pr-II.
#include <doctest/doctest.h>
#include <glpk.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "random_instances.hpp"
#include "scheduling/feasibility.hpp"
#include "scheduling/pr3.hpp"
#include "scheduling/sched1.hpp"
#include "scheduling/sched2.hpp"

namespace courier::scheduling {
namespace {

using testing::Draw;

int instances(int n) { return testing::sanitized() ? n / 10 : n; }

PathProfile random_profile(Draw& draw) {
  return draw.uniform() < 0.5 ? testing::random_paper_profile(draw)
                              : testing::random_convex_profile(draw);
}

struct Instance {
  PathProfile improved;  // the suffix's legs, in 2-opt's order
  PathProfile given;     // the prefix's legs, in the given order
  std::vector<double> legs;
  TourProfile tour;
};

double unplanned(const PathProfile& p, const std::vector<double>& legs) {
  double w = 0;
  for (double d : legs) w += p.unplanned_travel(d);
  return w;
}

// t0 from 0.01 s to 10 s, or (`slow`) a few exchanges per prefix's travel.
Instance random_instance(Draw& draw, int max_legs, bool slow) {
  PathProfile improved = random_profile(draw);
  PathProfile given = draw.uniform() < 0.3 ? improved : random_profile(draw);
  std::vector<double> legs = testing::random_legs(draw, max_legs);
  double d_s = 0;
  for (double d : legs) d_s += d;
  const double t0 =
      slow ? std::max(1e-3, unplanned(given, legs)) / draw.uniform(2, 30) : draw.decades(-2, 1);
  const double lambda = draw.uniform(slow ? 0.2 : 0.05, 0.8);
  TourProfile tour(d_s * draw.uniform(0.3, 1.0), lambda, t0);
  return {std::move(improved), std::move(given), std::move(legs), std::move(tour)};
}

// The prefix's LP (docs/model.md's Pr-I LP) with the improvement window w:
// minimise Z subject to Z >= E_i, Z >= delta_1 + ... + delta_i + w and
//   E_l = B_l + d_l y_0 - sum_j s_j delta_lj,  0 <= delta_lj <= d_l w_j,
//   B_1 >= 0, B_l >= E_{l-1}, delta_1 + ... + delta_l <= B_l.
// F_i(w) = max(E_i, Delta_i + w) at the optimum; no legs: w.
double lp_prefix(const PathProfile& profile, const std::vector<double>& legs, double window) {
  const int k = static_cast<int>(legs.size());
  if (k == 0) return window;
  const int m = static_cast<int>(profile.segments());
  glp_prob* lp = glp_create_prob();
  glp_set_obj_dir(lp, GLP_MIN);
  // Columns: B (1..k), E (k+1..2k), delta (2k + l*m + j + 1), Z (last).
  glp_add_cols(lp, 2 * k + k * m + 1);
  auto B = [&](int l) { return 1 + l; };
  auto E = [&](int l) { return 1 + k + l; };
  auto D = [&](int l, int j) { return 1 + 2 * k + l * m + j; };
  const int Z = 2 * k + k * m + 1;
  for (int l = 0; l < k; ++l) {
    glp_set_col_bnds(lp, B(l), GLP_LO, 0, 0);
    glp_set_col_bnds(lp, E(l), GLP_FR, 0, 0);
    for (int j = 0; j < m; ++j) {
      const double hi =
          legs[static_cast<std::size_t>(l)] * profile.width(static_cast<std::size_t>(j));
      glp_set_col_bnds(lp, D(l, j), hi > 0 ? GLP_DB : GLP_FX, 0, hi);
    }
  }
  glp_set_col_bnds(lp, Z, GLP_FR, 0, 0);
  glp_set_obj_coef(lp, Z, 1.0);
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0};
  auto add_row = [&](int type, double rhs, const std::vector<std::pair<int, double>>& terms) {
    const int row = glp_add_rows(lp, 1);
    glp_set_row_bnds(lp, row, type, rhs, rhs);
    for (auto [col, coef] : terms) ia.push_back(row), ja.push_back(col), ar.push_back(coef);
  };
  std::vector<std::pair<int, double>> all_planning{{Z, 1.0}};
  for (int l = 0; l < k; ++l) {
    std::vector<std::pair<int, double>> t{{E(l), 1.0}, {B(l), -1.0}};
    for (int j = 0; j < m; ++j) t.push_back({D(l, j), profile.slope(static_cast<std::size_t>(j))});
    add_row(GLP_FX, profile.unplanned_travel(legs[static_cast<std::size_t>(l)]), t);
    if (l > 0) add_row(GLP_LO, 0.0, {{B(l), 1.0}, {E(l - 1), -1.0}});
    std::vector<std::pair<int, double>> u{{B(l), 1.0}};
    for (int p = 0; p <= l; ++p)
      for (int j = 0; j < m; ++j) u.push_back({D(p, j), -1.0});
    add_row(GLP_LO, 0.0, u);
    for (int j = 0; j < m; ++j) all_planning.push_back({D(l, j), -1.0});
  }
  add_row(GLP_LO, 0.0, {{Z, 1.0}, {E(k - 1), -1.0}});
  add_row(GLP_LO, window, all_planning);
  glp_load_matrix(lp, static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  parm.tol_bnd = 1e-10;  // tight tolerances, as in sched1_test
  parm.tol_dj = 1e-10;
  REQUIRE(glp_simplex(lp, &parm) == 0);
  REQUIRE(glp_get_status(lp) == GLP_OPT);
  const double value = glp_get_obj_val(lp);
  glp_delete_prob(lp);
  return value;
}

// The DP's F_i(w): its deliberation placed on the timeline.
double dp_prefix(const PathProfile& profile, const std::vector<double>& legs, double window) {
  const std::vector<double> delta = detail::sched1_deliberation(profile, legs, window);
  double arrival = 0, planning = 0;
  for (std::size_t l = 0; l < legs.size(); ++l) {
    CHECK(delta[l] >= 0);
    CHECK(delta[l] <= profile.max_useful_deliberation(legs[l]) * (1 + 1e-12));
    planning += delta[l];
    arrival = std::max(arrival, planning) + profile.travel_time(legs[l], delta[l]);
  }
  return std::max(arrival, planning + window);
}

// The model of pr3.hpp for prefix i and m exchanges, from first principles:
// F by GLPK, alpha by GLPK on unit legs, the suffix's D* scaled as
// sqrt(n_i / (k + 1)) (the tour profiles here have no D* table).
struct Model {
  const Instance& in;
  std::size_t i;
  double alpha = 0, d_s = 0, d_star = 0;
  bool option = false;

  Model(const Instance& instance, std::size_t prefix) : in(instance), i(prefix) {
    const std::size_t k = in.legs.size(), rest = k - i;
    for (std::size_t l = i; l < k; ++l) d_s += in.legs[l];
    d_star = in.tour.optimal_length() *
             std::sqrt(static_cast<double>(rest + 1) / static_cast<double>(k + 1));
    option = rest >= 2 && d_s > d_star;
    if (option)
      alpha = lp_prefix(in.improved, std::vector<double>(rest, 1.0), 0) / static_cast<double>(rest);
  }
  std::vector<double> prefix() const {
    return {in.legs.begin(), in.legs.begin() + static_cast<long>(i)};
  }
  double length(std::uint64_t m) const {
    return d_star + std::exp(-in.tour.lambda_for(in.legs.size() - i + 1) * static_cast<double>(m)) *
                        (d_s - d_star);
  }
  double value(std::uint64_t m) const {
    return lp_prefix(in.given, prefix(), static_cast<double>(m) * in.tour.exchange_time()) +
           alpha * length(m);
  }
};

// Pr-II counted in whole exchanges: min over m >= 1 of m t0 + alpha G(m),
// scanned until it has grown for good (it is m t0 + a convex function).
double pr2_whole(const Instance& in) {
  const Model model(in, 0);
  if (!model.option) return INFINITY;
  double best = INFINITY;
  for (std::uint64_t m = 1;; ++m) {
    const double v =
        static_cast<double>(m) * in.tour.exchange_time() + model.alpha * model.length(m);
    best = std::min(best, v);
    if (v > best && static_cast<double>(m) * in.tour.exchange_time() > best) break;
  }
  return best;
}

}  // namespace

TEST_CASE("Sched-1's DP with an improvement window equals the LP optimum of the prefix") {
  Draw draw(0x71);
  for (int n = 0; n < instances(600); ++n) {
    const PathProfile p = random_profile(draw);
    const std::vector<double> legs = testing::random_legs(draw, 15);
    const double w = draw.uniform() < 0.1 ? 0.0 : draw.uniform(0, 1.5) * unplanned(p, legs);
    INFO("instance " << n << " segments " << p.segments() << " window " << w);
    const double want = lp_prefix(p, legs, w);
    CHECK(std::abs(dp_prefix(p, legs, w) - want) <= 1e-9 * std::max(1.0, want));
  }
}

TEST_CASE("where the robot waits for the improvement anyway, the prefix is not planned") {
  // A second of prefix planning there costs exactly a second: it shortens
  // the prefix by s and the idle time by 1 + s. With the window past the
  // prefix's unplanned travel the robot always waits, so no planning is best.
  Draw draw(0x72);
  for (int n = 0; n < instances(300); ++n) {
    const PathProfile p = random_profile(draw);
    const std::vector<double> legs = testing::random_legs(draw, 15);
    const double w = unplanned(p, legs) * draw.uniform(1.0, 3.0);
    for (double delta : detail::sched1_deliberation(p, legs, w)) CHECK(delta == 0.0);
    CHECK(dp_prefix(p, legs, w) == doctest::Approx(w).epsilon(1e-12));
  }
}

TEST_CASE("Pr-III's choice is the least of its model, every prefix and exchange count evaluated") {
  Draw draw(0x44);
  for (int n = 0; n < instances(120); ++n) {
    const Instance in = random_instance(draw, 6, true);
    const std::size_t k = in.legs.size();
    INFO("instance " << n << " legs " << k << " t0 " << in.tour.exchange_time());
    double want = lp_prefix(in.given, in.legs, 0);  // i = k: Pr-I of the given tour
    for (std::size_t i = 0; i < k; ++i) {
      const Model model(in, i);
      if (!model.option) continue;
      // Beyond m t0 >= the prefix's unplanned travel and Pr-II's optimum
      // every further exchange only adds (F(w) = w there): scan to it.
      const double t0 = in.tour.exchange_time();
      const std::vector<double> prefix = model.prefix();
      const double lambda = in.tour.lambda_for(k - i + 1);
      const double t_star =
          std::max(0.0, std::log(model.alpha * lambda * (model.d_s - model.d_star) / t0) / lambda);
      const auto last = static_cast<std::uint64_t>(
          std::ceil(std::max(unplanned(in.given, prefix) / t0, t_star)) + 2);
      for (std::uint64_t m = 1; m <= last; ++m) want = std::min(want, model.value(m));
    }
    const detail::Pr3Choice choice = detail::pr3_choice(in.improved, in.given, in.legs, in.tour);
    CHECK(choice.value == doctest::Approx(want).epsilon(1e-9));
    const Schedule s = pr3(in.improved, in.given, in.legs, in.tour);
    CHECK(s.predicted_completion <= choice.value * (1 + 1e-12));
    CHECK(s.prefix == choice.prefix);
  }
}

TEST_CASE("Pr-III by class of leg length is the least of its model, each class's alpha") {
  // The suffix's equal legs follow the profile of their length's class, so
  // value(i, m) jumps where G(m) / (k - i) crosses a bound: every m is
  // scanned until m t0 alone passes the best (value >= m t0).
  Draw draw(0x45);
  int classes_differ = 0;
  for (int n = 0; n < instances(120); ++n) {
    const Instance in = random_instance(draw, 6, true);
    const std::size_t k = in.legs.size();
    double d_s = 0;
    for (double d : in.legs) d_s += d;
    LengthProfiles improved{{}, {in.improved}};
    const int extra = static_cast<int>(draw.uniform() * 3);
    for (int c = 0; c < extra; ++c) {
      improved.bounds.push_back(d_s / static_cast<double>(k) * draw.uniform(0.2, 1.0));
      improved.profiles.push_back(random_profile(draw));
    }
    std::sort(improved.bounds.begin(), improved.bounds.end());
    const LengthProfiles given{{}, {in.given}};
    INFO("instance " << n << " legs " << k << " classes " << improved.classes());
    const double t0 = in.tour.exchange_time();
    double want = lp_prefix(in.given, in.legs, 0);  // i = k: Pr-I of the given tour
    for (std::size_t i = 0; i < k; ++i) {
      const Model model(in, i);
      if (!model.option) continue;
      const std::size_t rest = k - i;
      const std::vector<double> prefix = model.prefix();
      for (std::uint64_t m = 1; static_cast<double>(m) * t0 <= want; ++m) {
        const PathProfile& p = improved.of(model.length(m) / static_cast<double>(rest));
        const double alpha =
            lp_prefix(p, std::vector<double>(rest, 1.0), 0) / static_cast<double>(rest);
        want = std::min(want, lp_prefix(in.given, prefix, static_cast<double>(m) * t0) +
                                  alpha * model.length(m));
      }
    }
    const detail::Pr3Choice choice = detail::pr3_choice(improved, given, in.legs, in.tour);
    CHECK(choice.value == doctest::Approx(want).epsilon(1e-9));
    const Schedule s = pr3(improved, given, in.legs, in.tour);
    CHECK(s.predicted_completion <= choice.value * (1 + 1e-12));
    CHECK(s.prefix == choice.prefix);
    if (s.prefix < k) {
      const PathProfile& suffix = improved.of(s.legs.back().distance);
      REQUIRE_FALSE(check_feasible(s, suffix, in.given).has_value());
      if (improved.class_of(s.legs.back().distance) > 0) ++classes_differ;
    }
  }
  CHECK(classes_differ > 0);  // the sample plans suffixes on other classes than the first
}

TEST_CASE(
    "Pr-III is feasible and never worse in expectation than Pr-I or Pr-II (whole exchanges)") {
  Draw draw(0x33);
  int strictly_better = 0, with_prefix = 0;
  for (int n = 0; n < instances(500); ++n) {
    const Instance in = random_instance(draw, 25, draw.uniform() < 0.5);
    INFO("instance " << n);
    const Schedule s = pr3(in.improved, in.given, in.legs, in.tour);
    const auto problem = check_feasible(s, in.improved, in.given);
    INFO(problem.value_or(""));
    REQUIRE_FALSE(problem.has_value());
    // Whole exchanges, as the execution runs them.
    const double exchanges = s.tour_improvement / in.tour.exchange_time();
    CHECK(std::abs(exchanges - std::round(exchanges)) <= 1e-9 * std::max(1.0, exchanges));
    const double one = sched1(in.given, in.legs).predicted_completion;
    const double two = pr2_whole(in);
    CHECK(s.predicted_completion <= one * (1 + 1e-12));
    CHECK(s.predicted_completion <= two * (1 + 1e-12));
    if (s.predicted_completion < std::min(one, two) * (1 - 1e-6)) ++strictly_better;
    if (s.prefix > 0 && s.prefix < in.legs.size()) ++with_prefix;
  }
  CHECK(strictly_better > 0);  // interleaving does pay on some instances
  CHECK(with_prefix > 0);
}

TEST_CASE("Pr-III plans its prefix with the given-order profile and the rest with the improved") {
  // Planning pays little (c = 0.5) on the given order's long legs; the
  // processor idles while the robot drives them, and 40 s exchanges are too
  // slow to wait for at l_0.
  const PathProfile improved = PathProfile::paper(1.1, 3.2, 4, 1);
  const PathProfile given = PathProfile::paper(1, 3, 4, 1);
  const std::vector<double> legs{30, 40, 40, 35, 50, 45, 30, 44};
  const TourProfile tour(120.0, 0.29, 40.0);
  const Schedule s = pr3(improved, given, legs, tour);
  REQUIRE_FALSE(check_feasible(s, improved, given).has_value());
  REQUIRE(s.prefix > 0);
  CHECK(s.prefix < legs.size());
  // The prefix legs are driven on the given profile's curve: one profile
  // alone does not describe the schedule.
  CHECK(check_feasible(s, improved).has_value());
  for (std::size_t i = 0; i < s.legs.size(); ++i) {
    CHECK(s.legs[i].expected == (i >= s.prefix));
    const PathProfile& p = i < s.prefix ? given : improved;
    CHECK(s.legs[i].end - s.legs[i].begin ==
          doctest::Approx(p.travel_time(s.legs[i].distance, s.legs[i].deliberation)));
  }
  CHECK(s.tour_improvement > 0);
  CHECK(s.predicted_completion < pr2_whole({improved, given, legs, tour}));
  CHECK(s.predicted_completion < sched2(improved, legs, tour).predicted_completion);
}

TEST_CASE("each suffix is priced with its own D*: a table D*(n), or sqrt(n_i / n) of the whole") {
  const PathProfile p = PathProfile::paper(1, 3, 4, 1);
  const std::vector<double> legs{30, 40, 40, 35, 50, 45, 30, 44};
  double d_s = 0;
  for (double d : legs) d_s += d;
  const TourProfile plain(0.5 * d_s, 0.29, 40.0);
  // D*(n) far below sqrt scaling for short suffixes: improving them pays more.
  std::vector<OptimalLengthPoint> table;
  for (std::size_t n = 3; n <= 9; ++n)
    table.push_back({n, n == 9 ? 0.5 * d_s : 0.2 * d_s * static_cast<double>(n) / 9});
  const TourProfile tabled = plain.with_optimal_lengths(table);
  for (const TourProfile& tour : {plain, tabled}) {
    const Schedule s = pr3(p, legs, tour);
    REQUIRE_FALSE(check_feasible(s, p).has_value());
    REQUIRE(s.prefix < legs.size());
    const std::size_t n = legs.size() - s.prefix + 1;
    double rest = 0, expected = 0;
    for (std::size_t i = s.prefix; i < legs.size(); ++i)
      rest += legs[i], expected += s.legs[i].distance;
    const double d_star = tour.optimal_lengths().empty()
                              ? 0.5 * d_s * std::sqrt(static_cast<double>(n) / 9)
                              : table[n - 3].length;
    const double m = std::round(s.tour_improvement / tour.exchange_time());
    CHECK(expected == doctest::Approx(d_star + std::exp(-0.29 * m) * (rest - d_star)));
  }
  CHECK(detail::pr3_choice(p, p, legs, tabled).value < detail::pr3_choice(p, p, legs, plain).value);
}

TEST_CASE("a suffix of one leg is not improved, and lambda(k + 1) must be calibrated") {
  const PathProfile p = PathProfile::paper(1, 3, 4, 1);
  const std::vector<double> one{50};
  const Schedule s = pr3(p, one, TourProfile(1.0, 0.29, 0.01));
  CHECK(s.prefix == 1);
  CHECK(s.tour_improvement == 0);
  CHECK(s.predicted_completion == doctest::Approx(sched1(p, one).predicted_completion));
  const std::vector<double> legs(12, 30.0);
  CHECK_THROWS_WITH_AS(pr3(p, legs, TourProfile(100.0, {{4, 0.5}, {10, 0.3}}, 0.1)),
                       "no lambda for n = 13: calibrated for 4..10", std::invalid_argument);
}

}  // namespace courier::scheduling
