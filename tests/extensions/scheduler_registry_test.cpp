// register_scheduler: a row added from outside the sources is known to
// every list and lookup, keeps its traits, gets a fresh id; bad rows are
// refused; registering and looking up from many threads at once is safe.
#include <doctest/doctest.h>

#include <algorithm>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "scheduling/allotment.hpp"
#include "scheduling/scheduler.hpp"

namespace courier::scheduling {
namespace {

const PathProfile kPaper = PathProfile::paper(1.0, 3.0, 0.5, 1.0);
const std::vector<double> kLegs{10, 4, 7};

// Half of what the profile can use on every leg.
Schedule half(const PathProfile& p, std::span<const double> legs,
              const std::optional<TourProfile>&) {
  std::vector<double> delta;
  for (double d : legs) delta.push_back(p.max_useful_deliberation(d) / 2);
  return allotted_schedule(p, legs, delta);
}

SchedulerTraits row(std::string_view name) {
  SchedulerTraits t;
  t.name = name;
  t.help = "half of the useful deliberation on every leg";
  t.make = half;
  return t;
}

TEST_CASE("a registered scheduler is found, listed and scheduled like a built-in one") {
  SchedulerTraits traits = row("half");
  traits.departs_after_arrival = true;
  const SchedulerId id = register_scheduler(traits);
  const SchedulerTraits* found = find_scheduler("half");
  REQUIRE(found != nullptr);
  CHECK(found->id == id);
  CHECK(found->departs_after_arrival);
  CHECK(&scheduling::traits(id) == found);
  for (const SchedulerTraits& builtin : schedulers())
    if (builtin.name != "half") CHECK(builtin.id != id);
  CHECK(schedulers().back().name == "half");
  CHECK(scheduler_list().find(", half") != std::string::npos);

  const Schedule s = make_schedule("half", kPaper, kLegs, std::nullopt);
  CHECK(s.scheduler == id);  // the row's id, whatever allotted_schedule said
  REQUIRE(s.legs.size() == 3);
  CHECK(s.legs[0].deliberation == doctest::Approx(2.5));  // tau_pt d / 2
  CHECK(s.legs[2].deliberation == doctest::Approx(1.75));
  // The timeline is built as the built-in schedulers build it: leg 1 waits
  // for its planning (2.5 s), then travels 10 (3 - 2 * 0.5) = 20 s.
  CHECK(s.legs[0].begin == doctest::Approx(2.5));
  CHECK(s.legs[0].end == doctest::Approx(22.5));
  // A pointer handed out stays valid while the table grows.
  register_scheduler(row("half-2"));
  CHECK(find_scheduler("half") == found);
}

TEST_CASE("bad rows are refused with a message naming the problem") {
  register_scheduler(row("taken"));
  CHECK_THROWS_WITH_AS(register_scheduler(row("taken")), doctest::Contains("exists already"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(register_scheduler(row("pr1")), doctest::Contains("exists already"),
                       std::invalid_argument);
  for (const char* bad : {"", "a,b", "pr1:paper", "two words", "new\nline"})
    CHECK_THROWS_WITH_AS(register_scheduler(row(bad)), doctest::Contains("must be letters"),
                         std::invalid_argument);
  SchedulerTraits no_make = row("no-make");
  no_make.make = nullptr;
  CHECK_THROWS_AS(register_scheduler(no_make), std::invalid_argument);
  SchedulerTraits two_lines = row("two-lines");
  two_lines.help = "one\ntwo";
  CHECK_THROWS_AS(register_scheduler(two_lines), std::invalid_argument);
  CHECK(find_scheduler("no-make") == nullptr);
  CHECK(find_scheduler("two-lines") == nullptr);
}

TEST_CASE("an implementation's own errors reach the caller of make_schedule") {
  SchedulerTraits wrong = row("too-few");
  wrong.make = [](const PathProfile& p, std::span<const double> legs,
                  const std::optional<TourProfile>&) {
    return allotted_schedule(p, legs, std::vector<double>{1.0});
  };
  register_scheduler(wrong);
  CHECK_THROWS_WITH_AS(make_schedule("too-few", kPaper, kLegs, std::nullopt),
                       doctest::Contains("1 allotments for 3 legs"), std::invalid_argument);
}

TEST_CASE("registering and looking up from many threads at once") {
  constexpr int kThreads = 8, kEach = 50;
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([t] {
      for (int i = 0; i < kEach; ++i) {
        register_scheduler(row("threaded-" + std::to_string(t) + "-" + std::to_string(i)));
        // Built-in rows and earlier registrations stay findable meanwhile.
        CHECK(find_scheduler("pr1") != nullptr);
        CHECK(find_scheduler("threaded-" + std::to_string(t) + "-0") != nullptr);
      }
    });
  for (std::thread& t : threads) t.join();
  std::set<int> ids;
  int threaded = 0;
  for (const SchedulerTraits& t : schedulers()) {
    ids.insert(static_cast<int>(t.id));
    threaded += t.name.starts_with("threaded-") ? 1 : 0;
  }
  CHECK(threaded == kThreads * kEach);
  CHECK(ids.size() == schedulers().size());  // every id unique
}

}  // namespace
}  // namespace courier::scheduling
