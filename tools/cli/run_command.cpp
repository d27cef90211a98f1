// courier run SCENARIO.yaml: predict with the scenario's scheduler, then
// simulate the schedule in the kernel and compare.
#include <ostream>
#include <sstream>

#include "scheduling/scheduler.hpp"
#include "sim/input_error.hpp"
#include "tools/cli/batch_flags.hpp"
#include "tools/cli/commands.hpp"
#include "tools/experiments/auto_profile.hpp"
#include "tools/experiments/opened_scenario.hpp"
#include "tools/io/json.hpp"
#include "tools/io/log.hpp"
#include "tools/io/text_file.hpp"
#include "tools/runs/debug_break.hpp"
#include "tools/runs/leg_table.hpp"
#include "tools/runs/prepared_run.hpp"
#include "tools/runs/replay_page.hpp"
#include "tools/runs/trace_record.hpp"
#include "tools/scenario/scenario.hpp"

namespace courier {
namespace {

struct RunOptions {
  std::string scenario;
  bool json = false;
  std::string trace;
  std::string html;
  std::string csv;
  std::optional<std::uint64_t> seed;
  std::string scheduler;
  std::vector<std::string> set;  // --set KEY=VALUE
  DebugBreakAt break_at;
  bool resolved = false;  // --resolved
};

std::string trace_line(const TraceEvent& t) { return trace_records(t).front().dump(); }

}  // namespace

void add_run_command(CLI::App& app, Streams io) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* run = app.add_subcommand(
      "run",
      "Schedule deliberation for a scenario, simulate it, and compare predicted with simulated");
  run->add_option("scenario", o->scenario, "Grid scenario YAML file")
      ->required()
      ->type_name("FILE");
  run->add_flag("--json", o->json, "Print one JSON object (the plan plus the simulated figures)");
  run->add_option("--trace", o->trace, "Write every event to FILE.jsonl, one JSON object a line")
      ->type_name("FILE");
  run->add_option("--html", o->html,
                  "Write the replay page here: one self-contained HTML file (grid, robot over "
                  "time, Gantt chart, legs; open it in a browser)")
      ->type_name("FILE");
  run->add_option("--csv", o->csv,
                  "Write the per-leg table here as CSV (the columns of --json's simulation.legs)")
      ->type_name("FILE");
  run->add_option("--seed", o->seed, "Override the scenario's seed")->type_name("N");
  run->add_option("--scheduler", o->scheduler, "Override the scenario's scheduler")
      ->type_name("NAME")
      ->check(scheduler_name());
  add_set_option(*run, o->set);
  add_resolved_flag(*run, o->resolved);
  add_debug_break_options(*run, o->break_at);
  run->callback([o, io] {
    if (!o->trace.empty()) check_output_path(o->trace, "--trace");
    if (!o->html.empty()) check_output_path(o->html, "--html");
    if (!o->csv.empty()) check_output_path(o->csv, "--csv");
    ResolvedScenario opened = open_scenario(
        o->scenario, command_overrides(o->seed, o->scheduler, o->set), "use 'courier plan'");
    if (o->resolved) {
      io.out << describe(opened);
      return;
    }
    const auto prepared = prepare_run(std::move(opened));
    log_info(
        "scenario {} (seed {}): scheduler {} predicts completion at {:.2f} s; simulating {} "
        "legs",
        prepared->scenario.name, prepared->scenario.seed,
        scheduling::traits(prepared->schedule.scheduler).name,
        prepared->schedule.predicted_completion, prepared->schedule.legs.size());
    std::ostringstream trace;
    TraceSink sink;
    std::optional<ReplayPage> page;
    if (!o->trace.empty() || !o->html.empty()) {
      const Json header = trace_header(*prepared);
      if (!o->trace.empty()) trace << dump_checked(header, o->scenario) << '\n';
      if (!o->html.empty()) page.emplace(header);
      sink = [&trace, &page, tracing = !o->trace.empty(),
              &file = o->scenario](const TraceEvent& t) {
        for (const Json& record : trace_records(t)) {
          if (tracing) trace << dump_checked(record, file) << '\n';
          if (page) page->add(record);
        }
      };
    }
    if (log_enabled(LogLevel::debug))  // every kernel event, after its trace line
      sink = [inner = std::move(sink)](const TraceEvent& t) {
        if (inner) inner(t);
        log_debug("event {}", trace_line(t));
      };
    DebugBreak debug(o->break_at, *prepared->execution, &prepared->schedule);
    if (o->break_at.any()) sink = debug.wrap(std::move(sink));
    if (sink) prepared->execution->set_trace(std::move(sink));
    prepared->execution->run();
    if (!o->trace.empty()) write_file_atomically(o->trace, trace.str());
    if (page) write_file_atomically(o->html, page->html());
    if (!o->csv.empty()) write_file_atomically(o->csv, leg_table_csv(*prepared));
    if (const std::string missed = debug.unreached(); !missed.empty())
      io.err << "courier: never reached " << missed << '\n';
    if (o->json)
      io.out << dump_checked(run_json(*prepared), o->scenario) << '\n';
    else
      io.out << run_summary(*prepared);
    if (!prepared->execution->violations().empty())
      throw std::runtime_error("the simulation violated its invariants (see above)");
  });
}

}  // namespace courier
