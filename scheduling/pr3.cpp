#include "scheduling/pr3.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <vector>

#include "scheduling/detail/timeline.hpp"
#include "scheduling/sched1.hpp"

namespace courier::scheduling {
namespace {

// The suffix l_i..l_k as Pr-II sees it: after m exchanges its expected
// length is G(m), and Pr-I of its k - i equal legs takes alpha_c G(m), c the
// class of its legs' length G(m) / (k - i).
struct Suffix {
  std::vector<double> alpha;  // per class: PrI(k - i unit legs) / (k - i), improved order
  double d_s;                 // given length of the suffix
  double d_star;              // D*(n_i)
  double lambda;              // lambda(n_i), per exchange
  double length(std::uint64_t m) const {
    return d_star + std::exp(-lambda * static_cast<double>(m)) * (d_s - d_star);
  }
};

// The suffix after prefix i, or nothing when it is not an option.
std::optional<Suffix> suffix_at(const LengthProfiles& profiles, std::span<const double> legs,
                                const TourProfile& tour, std::size_t i) {
  const std::size_t k = legs.size();
  const std::size_t rest = k - i;
  const std::size_t n = rest + 1;
  if (rest < 2 || !tour.calibrated_for(n))
    return std::nullopt;  // nothing to reorder, or uncalibrated
  Suffix s{};
  for (double d : legs.subspan(i)) s.d_s += d;
  s.d_star = tour.optimal_length_for(n, k + 1);
  if (!(s.d_s > s.d_star)) return std::nullopt;  // nothing to improve
  for (const PathProfile& profile : profiles.profiles)
    s.alpha.push_back(detail::sched1_outcome(profile, std::vector<double>(rest, 1.0)).completion /
                      static_cast<double>(rest));
  s.lambda = tour.lambda_for(n);
  return s;
}

constexpr std::uint64_t kMostExchanges = std::uint64_t{1} << 52;

// The exchanges m >= 1 whose expected suffix leg G(m) / rest lies in class c
// ([first, last]), or nothing. G falls with m: G(m) <= B from about
// ln((D_S - D*) / (B - D*)) / lambda on, corrected to the exact m.
std::optional<std::array<std::uint64_t, 2>> exchanges_in_class(const Suffix& s, std::size_t rest,
                                                               const LengthProfiles& profiles,
                                                               std::size_t c) {
  const double r = static_cast<double>(rest);
  auto leg = [&](std::uint64_t m) { return s.length(m) / r; };
  // The least m >= 1 with leg(m) <= bound; past kMostExchanges when none.
  auto first_at_most = [&](double bound) -> std::uint64_t {
    if (leg(1) <= bound) return 1;
    if (bound * r <= s.d_star) return kMostExchanges + 1;
    const double x = std::log((s.d_s - s.d_star) / (bound * r - s.d_star)) / s.lambda;
    std::uint64_t m = x >= static_cast<double>(kMostExchanges)
                          ? kMostExchanges
                          : std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::ceil(x)));
    while (m > 1 && leg(m - 1) <= bound) --m;
    while (m <= kMostExchanges && leg(m) > bound) ++m;
    return m;
  };
  const std::uint64_t first =
      profiles.bounded_above(c) ? first_at_most(profiles.bounds[c]) : std::uint64_t{1};
  const std::uint64_t last =
      c == 0 ? kMostExchanges : first_at_most(profiles.lower(c)) - 1;  // leg(m) > lower
  if (first > last || first > kMostExchanges) return std::nullopt;
  return std::array<std::uint64_t, 2>{first, last};
}

// F_i(w) = max(E_i, Delta_i + w) for the prefix's optimal deliberation with
// window w, on the builder's timeline (robot and processor as early as
// possible); no prefix: the robot waits w at l_0. Each prefix leg follows
// its class's profile (one class: the one profile's DP).
std::vector<double> prefix_deliberation(const LengthProfiles& given, std::span<const double> prefix,
                                        double window) {
  if (given.classes() == 1)
    return detail::sched1_deliberation(given.profiles.front(), prefix, window);
  std::vector<PathProfile> own;
  for (const double d : prefix) own.push_back(given.of(d));
  return detail::sched1_deliberation(own, prefix, window);
}

double prefix_value(const LengthProfiles& given, std::span<const double> prefix, double window) {
  if (prefix.empty()) return window;
  const std::vector<double> delta = prefix_deliberation(given, prefix, window);
  double arrival = 0, planning = 0;
  for (std::size_t l = 0; l < prefix.size(); ++l) {
    planning += delta[l];
    arrival = std::max(arrival, planning) + given.of(prefix[l]).travel_time(prefix[l], delta[l]);
  }
  return std::max(arrival, planning + window);
}

// Beyond this many exchanges value(i, m) only grows: once m t0 covers the
// prefix's unplanned travel W0, F_i(m t0) = m t0 (F(w) >= w, and no planning
// reaches it), and m t0 + alpha G(m) grows past Pr-II's optimum
// t* = ln(alpha lambda (D_S - D*) / t0) / lambda exchanges.
std::uint64_t exchange_bound(const Suffix& s, double alpha, double unplanned, double t0) {
  const double pr2 = std::log(alpha * s.lambda * (s.d_s - s.d_star) / t0) / s.lambda;
  const double bound = std::max({unplanned / t0, pr2, 0.0});
  return static_cast<std::uint64_t>(std::ceil(std::min(bound, 0x1p52))) + 1;
}

// The least m in [1, hi] where the monotone predicate holds (false ... false
// true ... true; it holds at hi), searched outward from `guess` by doubling
// steps, then by bisection: O(log |answer - guess|) evaluations.
template <typename Predicate>
std::uint64_t first_true(Predicate holds, std::uint64_t guess, std::uint64_t hi) {
  guess = std::clamp<std::uint64_t>(guess, 1, hi);
  std::uint64_t lo = 0, up = hi;  // holds(up); lo == 0 or !holds(lo)
  std::uint64_t step = 1;
  if (holds(guess)) {
    up = guess;
    while (up > 1) {
      const std::uint64_t c = up > step ? up - step : 1;
      if (!holds(c)) {
        lo = c;
        break;
      }
      up = c;
      step *= 2;
    }
  } else {
    lo = guess;
    while (lo < hi) {
      const std::uint64_t c = hi - lo > step ? lo + step : hi;
      if (holds(c)) {
        up = c;
        break;
      }
      lo = c;
      step *= 2;
    }
  }
  while (up - lo > 1) {
    const std::uint64_t mid = lo + (up - lo) / 2;
    (holds(mid) ? up : lo) = mid;
  }
  return up;
}

// i = k: Sched-1 of the whole given tour, each leg on its class's profile.
Schedule whole_given_tour(const LengthProfiles& given, std::span<const double> legs) {
  if (given.classes() == 1) return sched1(given.profiles.front(), legs);
  std::vector<PathProfile> own;
  for (const double d : legs) own.push_back(given.of(d));
  return sched1(own, legs);
}

}  // namespace

namespace detail {

Pr3Choice pr3_choice(const LengthProfiles& profiles, const LengthProfiles& given_order,
                     std::span<const double> legs, const TourProfile& tour) {
  validate_legs(legs);
  const std::size_t k = legs.size();
  const double t0 = tour.exchange_time();
  tour.lambda_for(k + 1);  // as for Pr-II: an uncalibrated lambda(k + 1) is an error

  // i = k: Pr-I of the whole given tour. Later options must be strictly better.
  const double whole = given_order.classes() == 1
                           ? sched1_outcome(given_order.profiles.front(), legs).completion
                           : whole_given_tour(given_order, legs).predicted_completion;
  Pr3Choice best{k, 0, whole};
  double unplanned = 0;     // W0 of the prefix legs 1..i
  std::uint64_t guess = 1;  // the previous prefix's best m
  for (std::size_t i = 0; i < k;
       unplanned += given_order.of(legs[i]).unplanned_travel(legs[i]), ++i) {
    const std::optional<Suffix> suffix = suffix_at(profiles, legs, tour, i);
    if (!suffix) continue;
    const Suffix& s = *suffix;
    const std::size_t rest = k - i;
    const std::span<const double> prefix = legs.first(i);
    // The suffix's legs follow the profile of their class; on the exchanges
    // where that class is c, value(m) = F_i(m t0) + alpha_c G(m).
    for (std::size_t c = 0; c < profiles.classes(); ++c) {
      const std::optional<std::array<std::uint64_t, 2>> range =
          exchanges_in_class(s, rest, profiles, c);
      if (!range) continue;
      std::map<std::uint64_t, double> known;  // the search asks for neighbours twice
      auto value = [&](std::uint64_t m) {
        const auto [at, fresh] = known.try_emplace(m, 0.0);
        if (fresh)
          at->second = prefix_value(given_order, prefix, static_cast<double>(m) * t0) +
                       s.alpha[c] * s.length(m);
        return at->second;
      };
      // value(m) is convex (F_i convex in w, G convex): the least m whose next
      // difference is not negative is the least minimiser, and held in the
      // class's exchanges it is the least there. Where G has converged and
      // the prefix's idle time covers the exchanges, value is flat up to
      // rounding: an exchange must gain more than that (ties: the fewest
      // exchanges). m moves little from one prefix to the next: search from
      // the last one.
      const std::uint64_t hi = exchange_bound(s, s.alpha[c], unplanned, t0);
      auto no_gain = [&](std::uint64_t x) {
        return x >= hi || value(x + 1) >= value(x) * (1 - 1e-12);
      };
      const std::uint64_t least = first_true(no_gain, guess, hi);
      if (c == 0) guess = least;
      const std::uint64_t m = std::clamp(least, (*range)[0], (*range)[1]);
      // Valued by the class its legs really fall in (rounding at a bound).
      const std::size_t in = profiles.class_of(s.length(m) / static_cast<double>(rest));
      const double v = in == c ? value(m)
                               : prefix_value(given_order, prefix, static_cast<double>(m) * t0) +
                                     s.alpha[in] * s.length(m);
      if (v < best.value) best = {i, m, v};
    }
  }
  return best;
}

Pr3Choice pr3_choice(const PathProfile& profile, const PathProfile& given_order,
                     std::span<const double> legs, const TourProfile& tour) {
  return pr3_choice(LengthProfiles{{}, {profile}}, LengthProfiles{{}, {given_order}}, legs, tour);
}

}  // namespace detail

Schedule pr3(const LengthProfiles& profiles, const LengthProfiles& given_order,
             std::span<const double> legs, const TourProfile& tour) {
  const detail::Pr3Choice choice = detail::pr3_choice(profiles, given_order, legs, tour);
  const std::size_t k = legs.size();
  const std::size_t i = choice.prefix;
  if (i == k) {
    Schedule all = whole_given_tour(given_order, legs);
    all.scheduler = SchedulerId::pr3;
    all.prefix = k;
    return all;
  }
  const double window = static_cast<double>(choice.exchanges) * tour.exchange_time();
  const std::span<const double> prefix = legs.first(i);
  const std::vector<double> delta =
      i > 0 ? prefix_deliberation(given_order, prefix, window) : std::vector<double>{};
  detail::TimelineBuilder builder(given_order.profiles.front(), SchedulerId::pr3, k);
  for (std::size_t l = 0; l < i; ++l) {
    builder.use_profile(given_order.of(legs[l]));
    builder.add_leg(legs[l], delta[l]);
  }
  const std::size_t rest = k - i;
  const double leg_length =
      suffix_at(profiles, legs, tour, i)->length(choice.exchanges) / static_cast<double>(rest);
  const PathProfile& profile = profiles.of(leg_length);
  builder.use_profile(profile);
  builder.add_tour_improvement(window);
  const Schedule per_unit = sched1(profile, std::vector<double>(rest, 1.0));
  for (const LegPlan& leg : per_unit.legs)
    builder.add_leg(leg_length, leg.deliberation * leg_length, true);
  return builder.finish(i);
}

Schedule pr3(const PathProfile& profile, const PathProfile& given_order,
             std::span<const double> legs, const TourProfile& tour) {
  return pr3(LengthProfiles{{}, {profile}}, LengthProfiles{{}, {given_order}}, legs, tour);
}

Schedule pr3(const PathProfile& profile, std::span<const double> legs, const TourProfile& tour) {
  return pr3(profile, profile, legs, tour);
}

}  // namespace courier::scheduling
