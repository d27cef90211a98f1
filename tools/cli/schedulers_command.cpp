// courier schedulers [--json]: the scheduler table (scheduling/scheduler.hpp),
// built-in rows first, then any registered in this process: what each is
// called, what it does, and the traits tools and tests branch on (a closed
// loop and the open-loop twin compare pairs it with, its monitor, whether it
// improves the tour), so that nothing outside the sources keeps its own list.
#include <fmt/format.h>

#include <algorithm>
#include <cstddef>
#include <memory>
#include <ostream>
#include <string>

#include "scheduling/scheduler.hpp"
#include "tools/cli/commands.hpp"
#include "tools/io/json.hpp"

namespace courier {
namespace {

const char* monitor_name(scheduling::Monitor m) {
  switch (m) {
    case scheduling::Monitor::dp:
      return "dp";
    case scheduling::Monitor::myopic:
      return "myopic";
    case scheduling::Monitor::none:
      break;
  }
  return "none";
}

// What compare and the docs call its kind.
std::string kind(const scheduling::SchedulerTraits& t) {
  if (t.baseline) return "baseline";
  if (!t.closed_loop()) return "open loop";
  return t.monitor == scheduling::Monitor::none ? "closed loop" : "monitored closed loop";
}

Json row_json(const scheduling::SchedulerTraits& t) {
  Json j{{"name", std::string(t.name)},
         {"help", std::string(t.help)},
         {"kind", kind(t)},
         {"baseline", t.baseline},
         {"closed_loop", t.closed_loop()}};
  j["closed_loop_of"] =
      t.closed_loop() ? Json(std::string(scheduling::traits(*t.closed_loop_of).name)) : Json();
  j["monitor"] = monitor_name(t.monitor);
  j["improves_tour"] = t.needs_tour_profile;
  j["plans_until_complete"] = t.plans_until_complete;
  j["departs_after_arrival"] = t.departs_after_arrival;
  j["plans_everything_first"] = t.plans_everything_first;
  j["profile"] =
      t.profile == scheduling::ProfileVariant::given_order ? "given_order" : "improved_order";
  return j;
}

void run_schedulers(bool json, Streams io) {
  const auto rows = scheduling::schedulers();
  if (json) {
    Json all = Json::array();
    for (const auto& t : rows) all.push_back(row_json(t));
    io.out << all.dump(2) << '\n';
    return;
  }
  std::size_t width = 0;
  for (const auto& t : rows) width = std::max(width, t.name.size());
  for (const auto& t : rows)
    io.out << fmt::format("{:<{}}  {:<21}  {}\n", t.name, width, kind(t), t.help);
}

}  // namespace

void add_schedulers_command(CLI::App& app, Streams io) {
  auto json = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand(
      "schedulers", "List the schedulers a scenario's `scheduler:` and --scheduler accept");
  cmd->add_flag("--json", *json,
                "Print the table as JSON: per row its name, help, kind, closed_loop and "
                "closed_loop_of (its open-loop twin), monitor, improves_tour and the timing "
                "traits (docs/cli.md)");
  cmd->callback([json, io] { run_schedulers(*json, io); });
}

}  // namespace courier
