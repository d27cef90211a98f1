// Sched-1 (Pr-I) against an independent reference: GLPK's exact simplex on
// the LP of docs/model.md, one variable per profile segment.
#include <doctest/doctest.h>
#include <glpk.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "random_instances.hpp"
#include "scheduling/feasibility.hpp"
#include "scheduling/sched1.hpp"

namespace courier::scheduling {
namespace {

using testing::Draw;

// The LP of docs/model.md: minimise E_k subject to
//   E_i = B_i + d_i y_0 - sum_j s_j delta_ij,  0 <= delta_ij <= d_i (x_j - x_{j-1}),
//   B_1 >= 0, B_i >= E_{i-1}, delta_1 + ... + delta_i <= B_i,
// with leg i's segments from profiles[i] (heterogeneous legs).
double glpk_optimum(const std::vector<PathProfile>& profiles, const std::vector<double>& legs) {
  const int k = static_cast<int>(legs.size());
  glp_prob* lp = glp_create_prob();
  glp_set_obj_dir(lp, GLP_MIN);
  // Columns: B_i (1..k), E_i (k+1..2k), then leg i's delta_ij from first[i] + j.
  std::vector<int> first(legs.size() + 1, 2 * k + 1);
  for (std::size_t i = 0; i < legs.size(); ++i)
    first[i + 1] = first[i] + static_cast<int>(profiles[i].segments());
  glp_add_cols(lp, first.back() - 1);
  auto B = [&](int i) { return 1 + i; };
  auto E = [&](int i) { return 1 + k + i; };
  auto D = [&](int i, int j) { return first[static_cast<std::size_t>(i)] + j; };
  auto m = [&](int i) {
    return static_cast<int>(profiles[static_cast<std::size_t>(i)].segments());
  };
  for (int i = 0; i < k; ++i) {
    glp_set_col_bnds(lp, B(i), GLP_LO, 0, 0);
    glp_set_col_bnds(lp, E(i), GLP_FR, 0, 0);
    for (int j = 0; j < m(i); ++j) {
      const double hi = legs[static_cast<std::size_t>(i)] *
                        profiles[static_cast<std::size_t>(i)].width(static_cast<std::size_t>(j));
      glp_set_col_bnds(lp, D(i, j), hi > 0 ? GLP_DB : GLP_FX, 0, hi);
    }
  }
  glp_set_obj_coef(lp, E(k - 1), 1.0);
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0};
  int row = 0;
  auto add_row = [&](int type, double rhs, const std::vector<std::pair<int, double>>& terms) {
    row = glp_add_rows(lp, 1);
    glp_set_row_bnds(lp, row, type, rhs, rhs);
    for (auto [col, coef] : terms) ia.push_back(row), ja.push_back(col), ar.push_back(coef);
  };
  for (int i = 0; i < k; ++i) {
    const PathProfile& profile = profiles[static_cast<std::size_t>(i)];
    std::vector<std::pair<int, double>> t{{E(i), 1.0}, {B(i), -1.0}};
    for (int j = 0; j < m(i); ++j)
      t.push_back({D(i, j), profile.slope(static_cast<std::size_t>(j))});
    add_row(GLP_FX, profile.unplanned_travel(legs[static_cast<std::size_t>(i)]), t);
    if (i > 0) add_row(GLP_LO, 0.0, {{B(i), 1.0}, {E(i - 1), -1.0}});
    std::vector<std::pair<int, double>> u{{B(i), 1.0}};
    for (int l = 0; l <= i; ++l)
      for (int j = 0; j < m(l); ++j) u.push_back({D(l, j), -1.0});
    add_row(GLP_LO, 0.0, u);
  }
  glp_load_matrix(lp, static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  // Trap: glp_exact disagreed by 1e-9 relative on a one-leg instance whose
  // optimum is known in closed form (plan fully, wait, go); the double
  // simplex with tight tolerances matched it to 1e-15, so we use that.
  parm.tol_bnd = 1e-10;
  parm.tol_dj = 1e-10;
  REQUIRE(glp_simplex(lp, &parm) == 0);
  REQUIRE(glp_get_status(lp) == GLP_OPT);
  const double value = glp_get_obj_val(lp);
  glp_delete_prob(lp);
  return value;
}

double glpk_optimum(const PathProfile& profile, const std::vector<double>& legs) {
  return glpk_optimum(std::vector<PathProfile>(legs.size(), profile), legs);
}

void expect_optimal(const Schedule& s, const PathProfile& profile,
                    const std::vector<double>& legs) {
  const auto problem = check_feasible(s, profile);
  INFO(problem.value_or(""));
  REQUIRE_FALSE(problem.has_value());
  const double want = glpk_optimum(profile, legs);
  CHECK(std::abs(s.predicted_completion - want) <= 1e-9 * want);
}

int instances(int n) { return testing::sanitized() ? n / 10 : n; }

}  // namespace

TEST_CASE(
    "docs/model.md's worked example: legs 10, 4, 7 complete at 26 with every leg fully planned") {
  const PathProfile profile = PathProfile::paper(1.0, 3.0, 0.5, 1.0);
  const std::vector<double> legs{10, 4, 7};
  for (const Schedule& s : {sched1(profile, legs), detail::sched1_convex(profile, legs)}) {
    REQUIRE_FALSE(check_feasible(s, profile).has_value());
    CHECK(s.predicted_completion == doctest::Approx(26.0).epsilon(1e-12));
    const double deliberation[] = {5, 2, 3.5}, begin[] = {5, 15, 19}, end[] = {15, 19, 26};
    for (std::size_t i = 0; i < 3; ++i) {
      CHECK(s.legs[i].deliberation == doctest::Approx(deliberation[i]).epsilon(1e-12));
      CHECK(s.legs[i].begin == doctest::Approx(begin[i]).epsilon(1e-12));
      CHECK(s.legs[i].end == doctest::Approx(end[i]).epsilon(1e-12));
    }
  }
}

TEST_CASE(
    "Sched-1 on the paper's profile equals the LP optimum on random instances, c from 0.01 to "
    "300") {
  Draw draw(0x5c4ed1);
  for (int n = 0; n < instances(1000); ++n) {
    const PathProfile profile = testing::random_paper_profile(draw);
    const std::vector<double> legs = testing::random_legs(draw, 50);
    INFO("instance " << n);
    expect_optimal(sched1(profile, legs), profile, legs);
  }
}

TEST_CASE("Sched-1 equals the LP optimum when c == 1 exactly") {
  Draw draw(0xc1);
  // (b - a) / (tau_pt v) = 1 exactly in binary floating point.
  const PathProfile profiles[] = {PathProfile::paper(1, 3, 2, 1), PathProfile::paper(1, 3, 0.5, 4),
                                  PathProfile::paper(1, 2, 0.25, 4)};
  for (const PathProfile& profile : profiles) {
    REQUIRE(profile.slope(0) == 1.0);
    for (int n = 0; n < instances(300); ++n) {
      const std::vector<double> legs = testing::random_legs(draw, 50);
      INFO("instance " << n);
      expect_optimal(sched1(profile, legs), profile, legs);
      expect_optimal(detail::sched1_convex(profile, legs), profile, legs);
    }
  }
}

TEST_CASE("Sched-1 on random convex profiles equals the LP optimum") {
  Draw draw(0xc0417e);
  for (int n = 0; n < instances(1000); ++n) {
    const PathProfile profile = testing::random_convex_profile(draw);
    const std::vector<double> legs = testing::random_legs(draw, 50);
    INFO("instance " << n << " segments " << profile.segments());
    expect_optimal(sched1(profile, legs), profile, legs);
  }
}

TEST_CASE("the convex algorithm agrees with the O(k) one on the paper's profile") {
  Draw draw(0x2a);
  for (int n = 0; n < instances(1000); ++n) {
    const PathProfile profile = testing::random_paper_profile(draw);
    const std::vector<double> legs = testing::random_legs(draw, 60);
    const Schedule fast = detail::sched1_two_point(profile, legs);
    const Schedule general = detail::sched1_convex(profile, legs);
    REQUIRE_FALSE(check_feasible(general, profile).has_value());
    CHECK(general.predicted_completion ==
          doctest::Approx(fast.predicted_completion).epsilon(1e-10));
  }
}

TEST_CASE("Sched-1 with a profile per leg equals the LP optimum on heterogeneous legs") {
  Draw draw(0x4e7e);
  for (int n = 0; n < instances(600); ++n) {
    const std::vector<double> legs = testing::random_legs(draw, 40);
    std::vector<PathProfile> profiles;
    // A few profiles shared out at random (classes of leg length, say), now
    // and then a leg planning cannot shorten or one already partly planned.
    std::vector<PathProfile> kinds;
    for (int j = draw.integer(1, 4); j > 0; --j)
      kinds.push_back(testing::random_convex_profile(draw));
    for (std::size_t i = 0; i < legs.size(); ++i) {
      const PathProfile& kind =
          kinds[static_cast<std::size_t>(draw.integer(0, static_cast<int>(kinds.size()) - 1))];
      const double u = draw.uniform();
      if (u < 0.1)
        profiles.push_back(PathProfile::piecewise({{0.0, draw.uniform(0.2, 3.0)}}));
      else if (u < 0.25)
        profiles.push_back(kind.after(draw.uniform(0, 1.2) * kind.breakpoints().back().x));
      else
        profiles.push_back(kind);
    }
    INFO("instance " << n << ", " << legs.size() << " legs");
    const Schedule s = sched1(profiles, legs);
    const double want = glpk_optimum(profiles, legs);
    CHECK(std::abs(s.predicted_completion - want) <= 1e-9 * std::max(1.0, want));
    // The timeline is the profiles' own: every leg ends T_i(d_i, delta_i) after it begins.
    for (std::size_t i = 0; i < legs.size(); ++i)
      CHECK(
          s.legs[i].end - s.legs[i].begin ==
          doctest::Approx(profiles[i].travel_time(legs[i], s.legs[i].deliberation)).epsilon(1e-9));
  }
}

TEST_CASE("Sched-1 with one profile repeated per leg is Sched-1") {
  Draw draw(0x5a3e);
  for (int n = 0; n < instances(300); ++n) {
    const PathProfile profile = testing::random_convex_profile(draw);
    const std::vector<double> legs = testing::random_legs(draw, 40);
    const std::vector<PathProfile> same(legs.size(), profile);
    CHECK(sched1(same, legs).predicted_completion ==
          doctest::Approx(sched1(profile, legs).predicted_completion).epsilon(1e-10));
  }
  const std::vector<double> two{3, 4};
  const std::vector<PathProfile> one{PathProfile::paper(1, 2, 1, 1)};
  CHECK_THROWS_AS(sched1(one, two), std::invalid_argument);
}

}  // namespace courier::scheduling
