// courier step SCENARIO.yaml: an interactive stepper over one simulation.
//
// Reads one command a line (from stdin, or --commands FILE) and drives the
// scenario's Execution event by event, like a debugger: `step`, `until`,
// `next`, `run` move the kernel forward; `state`, `map`, `schedule`,
// `summary` look at it without moving it. Each command has a one-letter
// abbreviation, and any unambiguous prefix works.
//
// On a terminal: a prompt "(courier) ", line editing and history (libedit:
// arrows, Ctrl-R), Enter alone repeats the last command, and a bad command
// prints one line on stderr and the stepper goes on. A script (--commands
// FILE, or piped stdin) has no prompt, skips blank lines, and stops at its
// first bad command: "courier: FILE:LINE: ...", status 2. Lines starting
// with '#' are comments; end of input quits.
//
// Event lines read: number, time, kind, leg, robot cell, detail, e.g.
//      1      5.700 slice_end leg  1 (35,13) leg 1 planned: expansions=19 partial
//     22     38.700 move      leg  1 (51,16) fallback, arrival
// `leg` is the event's leg (TraceEvent::leg); a move that completes a leg
// says ", arrival" after its detail.
//
// Trap: the kernel only moves forward, so `until T` with T before now runs
// nothing; there is no stepping back (restart instead: runs are
// deterministic, so the same commands reproduce the same state).
#include <editline/readline.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "scheduling/scheduler.hpp"
#include "sim/ascii_render.hpp"
#include "sim/input_error.hpp"
#include "tools/cli/batch_flags.hpp"
#include "tools/cli/commands.hpp"
#include "tools/experiments/auto_profile.hpp"
#include "tools/experiments/opened_scenario.hpp"
#include "tools/io/text_file.hpp"
#include "tools/runs/prepared_run.hpp"
#include "tools/scenario/scenario.hpp"

namespace courier {
namespace {

// Worlds wider or taller than this are drawn as a window of at most
// kMapWindow x kMapWindow cells around the robot.
constexpr int kMapWindow = 64;

struct StepOptions {
  std::string scenario;
  std::optional<std::uint64_t> seed;
  std::string scheduler;
  std::vector<std::string> set;  // --set KEY=VALUE
  std::string commands;
};

// An event the stepper ran: the execution's record of it, and whether it
// completed a leg (a leg of length 0 ends with its departure).
struct Stepped {
  TraceEvent event;
  bool arrival = false;
};

std::string cell_text(Cell c) { return fmt::format("({},{})", c.x, c.y); }

std::string event_line(const Stepped& s) {
  const TraceEvent& e = s.event;
  return fmt::format("{:>6} {:>10.3f} {:<9} leg {:>2} {} {}{}", e.number, e.time,
                     to_string(e.kind()), e.leg, cell_text(e.cell), e.detail,
                     s.arrival ? ", arrival" : "");
}

// A record for a kernel event that traced none (a monitoring point that
// let its slice go on): only its kind, from the kernel's key.
TracePayload untraced_payload(EventKind kind) {
  switch (kind) {
    case EventKind::slice_end:
      return PathSliceEnd{};
    case EventKind::depart:
      return Departure{};
    case EventKind::move:
      return Move{};
  }
  return Move{};
}

std::string events_text(std::uint64_t n) { return fmt::format("{} event{}", n, n == 1 ? "" : "s"); }

std::string seconds_or_dash(bool known, double t) {
  return known ? fmt::format("{:.2f}", t) : std::string("-");
}

std::optional<long long> parse_count(const std::string& s) {
  long long n = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), n);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return n;
}

std::optional<double> parse_time(const std::string& s) {
  char* end = nullptr;
  const double t = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(t)) return std::nullopt;
  return t;
}

const char* const kHelp =
    "commands (the letter in brackets is the abbreviation; any unambiguous prefix works too):\n"
    "  step [N]      [s] run N events (default 1), one line each: number, time, kind, leg, "
    "robot, detail\n"
    "  until T       [u] run every event at simulated time <= T\n"
    "  next KIND     [n] run until an event of KIND has run; KIND: slice_end, depart (or leg),\n"
    "                move, arrival (a move that completes a leg)\n"
    "  state         [t] clock, current leg and its record, robot, pending events\n"
    "  map           [m] the world with robot R, goal G, planned path *, deliveries left 1-9 a-z "
    "D\n"
    "                (worlds over 64 cells wide or high: a 64 x 64 window around the robot)\n"
    "  schedule      [p] the predicted schedule beside what has been realised so far\n"
    "  summary       [y] the run summary (as `courier run` prints it): mid-run, only what has\n"
    "                happened so far (no simulated completion before the last delivery)\n"
    "  run           [r, c] run to the end\n"
    "  help          [h, ?] this list\n"
    "  quit, exit    [q] leave (so does end of input)\n"
    "on a terminal: arrows and Ctrl-R recall earlier commands, Enter alone repeats the last one;\n"
    "a script (--commands FILE, piped stdin) stops at its first bad command with status 2\n";

// Full command names, and their abbreviations.
constexpr std::string_view kCommands[] = {"step",    "until", "next", "state", "map", "schedule",
                                          "summary", "run",   "help", "quit",  "exit"};
constexpr std::pair<std::string_view, std::string_view> kAbbreviations[] = {
    {"s", "step"}, {"u", "until"},    {"n", "next"},    {"t", "state"},
    {"m", "map"},  {"p", "schedule"}, {"y", "summary"}, {"r", "run"},
    {"c", "run"},  {"h", "help"},     {"?", "help"},    {"q", "quit"}};

// The command `word` names: itself, its abbreviation's, or the one command it
// is a prefix of. An error message instead when none or several match.
std::string resolve_command(const std::string& word, std::string& error) {
  for (const auto& [letter, name] : kAbbreviations)
    if (word == letter) return std::string(name);
  std::vector<std::string_view> matches;
  for (const std::string_view name : kCommands) {
    if (word == name) return word;
    if (name.substr(0, word.size()) == word) matches.push_back(name);
  }
  if (matches.size() == 1) return std::string(matches.front());
  if (matches.empty()) {
    error = "unknown command '" + word + "' (try 'help')";
  } else {
    error = "ambiguous command '" + word + "': ";
    for (std::size_t i = 0; i < matches.size(); ++i)
      error += (i ? ", " : "") + std::string(matches[i]);
  }
  return {};
}

// Command lines: from a terminal through libedit (a prompt, line editing,
// history), else read plainly from `in` with no prompt.
class LineSource {
 public:
  LineSource(std::istream& in, bool terminal) : in_(in), terminal_(terminal) {}

  // The next line, false at end of input.
  bool next(std::string& line) {
    ++line_number_;
    if (!terminal_) return static_cast<bool>(std::getline(in_, line));
    std::cout.flush();
    char* text = ::readline("(courier) ");
    if (text == nullptr) {
      std::cout << '\n';
      return false;
    }
    line = text;
    std::free(text);
    if (line.find_first_not_of(" \t") != std::string::npos) ::add_history(line.c_str());
    return true;
  }

  std::size_t line_number() const { return line_number_; }

 private:
  std::istream& in_;
  bool terminal_;
  std::size_t line_number_ = 0;
};

class Stepper {
 public:
  Stepper(std::unique_ptr<PreparedRun> run, Streams io) : run_(std::move(run)), io_(io) {
    exec().set_trace([this](const TraceEvent& t) { traced_.push_back(t); });
  }

  void banner() {
    const World& w = run_->world;
    io_.out << fmt::format(
        "scenario {} (seed {}): {} x {} world, {} deliveries, scheduler {}, predicted completion "
        "{:.2f}; 'help' lists the commands\n",
        run_->scenario.name, run_->scenario.seed, w.grid.width(), w.grid.height(),
        w.deliveries.size(), scheduling::traits(run_->schedule.scheduler).name,
        run_->schedule.predicted_completion);
  }

  // Runs one command line; false when it asks to quit. A bad command leaves
  // its message in last_error() (empty after a good one).
  bool execute(const std::string& line) {
    last_error_.clear();
    std::istringstream words(line);
    std::string command;
    std::vector<std::string> args;
    if (!(words >> command) || command.front() == '#') return true;
    for (std::string a; words >> a;) args.push_back(a);
    std::string unknown;
    command = resolve_command(command, unknown);
    if (command.empty()) return error(unknown);
    if (command == "quit" || command == "exit") return false;
    if (command == "step") {
      if (!expect_args(command, args, 1)) return true;
      long long n = 1;
      if (!args.empty()) {
        const auto parsed = parse_count(args[0]);
        if (!parsed || *parsed < 1)
          return error("step: N must be a positive whole number, not '" + args[0] + "'");
        n = *parsed;
      }
      step(n);
    } else if (command == "until") {
      if (args.size() != 1) return error("until: expected one time T (simulated seconds)");
      const auto t = parse_time(args[0]);
      if (!t) return error("until: T must be a finite number of seconds, not '" + args[0] + "'");
      until(*t);
    } else if (command == "next") {
      if (args.size() != 1)
        return error("next: expected one kind: slice_end, depart, leg, move, arrival");
      next(args[0]);
    } else if (command == "run") {
      if (expect_args(command, args, 0)) run_to_end();
    } else if (command == "state") {
      if (expect_args(command, args, 0)) state();
    } else if (command == "map") {
      if (expect_args(command, args, 0)) map();
    } else if (command == "schedule") {
      if (expect_args(command, args, 0)) schedule();
    } else if (command == "summary") {
      if (expect_args(command, args, 0))
        io_.out << run_summary(*run_,
                               {slices_done_, tour_done_ || run_->schedule.tour_improvement <= 0});
    } else if (command == "help") {
      io_.out << kHelp;
    }
    return true;
  }

  const std::string& last_error() const { return last_error_; }

  // On a terminal a bad command is reported and the session goes on; in a
  // script the caller ends it with last_error().
  void set_report_errors(bool report) { report_errors_ = report; }

 private:
  Execution& exec() { return *run_->execution; }
  const Execution& exec() const { return *run_->execution; }

  bool error(const std::string& message) {
    if (last_error_.empty()) last_error_ = message;
    if (report_errors_) {
      io_.out.flush();
      io_.err << "error: " << message << '\n';
    }
    return true;
  }

  // False (after an error line) unless `args` has at most `most` words.
  bool expect_args(const std::string& command, const std::vector<std::string>& args,
                   std::size_t most) {
    if (args.size() <= most) return true;
    error(command + ": unexpected argument '" + args[most] + "'");
    return false;
  }

  int legs_finished() const {
    return static_cast<int>(std::count_if(exec().legs().begin(), exec().legs().end(),
                                          [](const LegRecord& l) { return l.finished; }));
  }

  // Runs one kernel event and describes it; nothing once the run is over.
  std::optional<Stepped> step_one() {
    const auto key = exec().simulation().peek();
    const int finished_before = legs_finished();
    const std::size_t violations_before = exec().violations().size();
    traced_.clear();
    if (!key || !exec().step()) return std::nullopt;
    Stepped e;
    if (!traced_.empty()) {
      // The execution's own record of the event, typed; `detail` is only shown.
      e.event = traced_.back();
      if (std::holds_alternative<TourSliceEnd>(e.event.payload)) tour_done_ = true;
      // Legs are planned in order: leg k's slice ending means k slices done.
      if (std::holds_alternative<PathSliceEnd>(e.event.payload))
        slices_done_ = static_cast<std::size_t>(e.event.leg);
    } else {  // every event traces one entry; the kernel's key stands in otherwise
      e.event = TraceEvent{.number = exec().simulation().executed(),
                           .time = key->time,
                           .leg = exec().current_leg(),
                           .cell = exec().robot(),
                           .detail = {},
                           .payload = untraced_payload(static_cast<EventKind>(key->kind))};
    }
    e.arrival = legs_finished() > finished_before;
    report_violations(violations_before);
    return e;
  }

  // Once no event is left: the run's own end-of-run check, and one line.
  // Every command that moves the kernel ends with this.
  void finish_if_over() {
    if (finished_ || exec().simulation().peek()) return;
    finished_ = true;
    const std::size_t before = exec().violations().size();
    exec().run();  // no events left: only checks that every delivery was made
    report_violations(before);
    io_.out << fmt::format(
        "run complete after {} events: simulated completion {:.2f}, predicted {:.2f}\n",
        exec().simulation().executed(), exec().simulated_completion(),
        run_->schedule.predicted_completion);
  }

  void report_violations(std::size_t from) {
    const auto& v = exec().violations();
    for (std::size_t i = from; i < v.size(); ++i) io_.out << "INVARIANT VIOLATED: " << v[i] << '\n';
  }

  bool over_already() {
    if (!finished_) return false;
    io_.out << fmt::format("the run is over (t = {:.2f}, {} events)\n", exec().now(),
                           exec().simulation().executed());
    return true;
  }

  void step(long long n) {
    if (over_already()) return;
    for (long long i = 0; i < n; ++i) {
      const auto e = step_one();
      if (!e) break;
      io_.out << event_line(*e) << '\n';
    }
    finish_if_over();
  }

  void until(double t) {
    if (over_already()) return;
    std::uint64_t count = 0;
    std::optional<Stepped> last;
    for (;;) {
      const auto next_time = exec().simulation().next_time();
      if (!next_time || *next_time > t) break;
      last = step_one();
      if (!last) break;
      ++count;
    }
    io_.out << fmt::format("ran {} to t <= {}", events_text(count), t);
    if (last) io_.out << "; last:\n" << event_line(*last);
    io_.out << '\n';
    if (const auto key = exec().simulation().peek())
      io_.out << fmt::format("clock {:.3f}; next event at {:.3f} ({})\n", exec().now(), key->time,
                             to_string(static_cast<EventKind>(key->kind)));
    finish_if_over();
  }

  void next(const std::string& kind) {
    const bool arrival = kind == "arrival";
    EventKind wanted = EventKind::move;
    if (kind == "slice_end")
      wanted = EventKind::slice_end;
    else if (kind == "depart" || kind == "leg")
      wanted = EventKind::depart;
    else if (kind != "move" && !arrival) {
      error("next: unknown kind '" + kind + "'; expected slice_end, depart, leg, move or arrival");
      return;
    }
    if (over_already()) return;
    std::uint64_t count = 0;
    while (const auto e = step_one()) {
      ++count;
      if (arrival ? e->arrival : e->event.kind() == wanted) {
        io_.out << fmt::format("ran {}; stopped after:\n{}\n", events_text(count), event_line(*e));
        finish_if_over();
        return;
      }
    }
    io_.out << fmt::format("ran {}; the run ended before a {} event\n", events_text(count), kind);
    finish_if_over();
  }

  void run_to_end() {
    if (over_already()) return;
    std::uint64_t count = 0;
    while (step_one()) ++count;
    io_.out << fmt::format("ran {}\n", events_text(count));
    finish_if_over();
  }

  // The leg in focus: the one being travelled, else the next to start
  // (== legs().size() when every leg is done).
  std::size_t focus_leg() const {
    const auto current = static_cast<std::size_t>(exec().current_leg());
    if (current > 0 && !exec().legs()[current - 1].finished) return current - 1;
    return current;
  }

  void state() {
    const Execution& e = exec();
    const auto& legs = e.legs();
    const std::size_t i = focus_leg();
    std::string out =
        fmt::format("time {:.3f}, {} executed, {} of {} legs done\n", e.now(),
                    events_text(e.simulation().executed()), legs_finished(), legs.size());
    out += fmt::format("robot {}\n", cell_text(e.robot()));
    if (i >= legs.size()) {
      out += "every delivery made\n";
    } else {
      const LegRecord& leg = legs[i];
      out += fmt::format("leg {} of {}: {} -> {}, d = {}; goal {}\n", i + 1, legs.size(),
                         cell_text(leg.from), cell_text(leg.to), leg.distance, cell_text(leg.to));
      const int planned_moves = std::max(0, static_cast<int>(e.planned_path().size()) - 1);
      if (leg.started)
        out += leg.planned_cells < planned_moves
                   ? fmt::format("moving along the planned path ({} of {} planned cells)\n",
                                 leg.planned_cells, planned_moves)
                   : fmt::format(
                         "moving by the fallback navigator ({} cells so far, after {} planned)\n",
                         leg.fallback_cells, leg.planned_cells);
      else if (waiting_for_tour())
        out += "waiting for tour improvement\n";
      else if (slices_done_ <= i)
        out += fmt::format("waiting for leg {}'s deliberation\n", i + 1);
      else
        out += "waiting to depart (deliberation done)\n";
      const bool deliberated = slices_done_ > i;
      // A search interrupted after it reached the goal has a whole path, not yet proven shortest
      // (as `path` says); the planned path is known once the leg departs.
      const bool reaches_goal =
          leg.started && !e.planned_path().empty() && e.planned_path().back() == leg.to;
      const std::string path = !deliberated        ? "-"
                               : leg.path_complete ? "complete"
                               : reaches_goal      ? "to the goal (not proven shortest)"
                                                   : "partial";
      out += fmt::format(
          "deliberation: scheduled {}, realised {}, {} expansions, path {}\n",
          std::isinf(leg.scheduled_allotment) ? std::string("until complete")
                                              : fmt::format("{:.2f}", leg.scheduled_allotment),
          deliberated ? fmt::format("{:.2f} (t = {:.2f} .. {:.2f})", leg.realised_deliberation(),
                                    leg.deliberation_start, leg.deliberation_end)
                      : std::string("-"),
          deliberated ? std::to_string(leg.expansions) : std::string("-"), path);
      out += fmt::format(
          "travel: {} planned cells, {} fallback cells; predicted begin {:.2f} end {:.2f}; "
          "simulated begin {} end {}\n",
          leg.planned_cells, leg.fallback_cells, leg.predicted_begin, leg.predicted_end,
          seconds_or_dash(leg.started, leg.begin), seconds_or_dash(leg.finished, leg.end));
    }
    out += fmt::format("pending events {}", e.simulation().pending_count());
    if (const auto key = e.simulation().peek())
      out += fmt::format(", next at t = {:.3f} ({})", key->time,
                         to_string(static_cast<EventKind>(key->kind)));
    io_.out << out << '\n';
  }

  bool waiting_for_tour() const {
    const DeliberationPlan& p = exec().plan();
    return p.tour_improvement > 0 && !tour_done_ && exec().tour().size() - p.prefix > 1 &&
           focus_leg() >= p.prefix;
  }

  void map() {
    const Execution& e = exec();
    const Grid& grid = run_->world.grid;
    Overlay overlay;
    overlay.robot = e.robot();
    // Numbered by tour position ('1' is leg 1's goal); made deliveries are
    // moved off the grid, which render() ignores, so the numbers stay put.
    for (std::size_t k = 0; k < e.tour().size(); ++k)
      overlay.deliveries.push_back(e.legs()[k].finished ? Cell{-1, -1} : e.tour()[k]);
    overlay.path = e.planned_path();
    if (const std::size_t i = focus_leg(); i < e.legs().size()) overlay.goal = e.legs()[i].to;
    if (grid.width() <= kMapWindow && grid.height() <= kMapWindow) {
      io_.out << render(grid, overlay);
    } else {
      const int w = std::min(kMapWindow, grid.width());
      const int h = std::min(kMapWindow, grid.height());
      const Cell corner{std::clamp(e.robot().x - w / 2, 0, grid.width() - w),
                        std::clamp(e.robot().y - h / 2, 0, grid.height() - h)};
      io_.out << fmt::format("columns {}..{}, rows {}..{} of {} x {}\n", corner.x, corner.x + w - 1,
                             corner.y, corner.y + h - 1, grid.width(), grid.height())
              << render(grid, overlay, corner, w, h);
    }
    io_.out
        << "R robot, G goal, * planned path, 1-9 a-z D deliveries left (tour order), # blocked\n";
  }

  void schedule() {
    const Execution& e = exec();
    const scheduling::Schedule& s = run_->schedule;
    std::string out =
        fmt::format("scheduler {}: predicted completion {:.2f}; now t = {:.2f}\n",
                    scheduling::traits(s.scheduler).name, s.predicted_completion, e.now());
    if (s.tour_improvement > 0)
      out +=
          fmt::format("tour improvement {:.2f} s scheduled{}\n", s.tour_improvement,
                      tour_done_ ? fmt::format(", done: {} exchanges; the legs after the first {} "
                                               "re-planned for the improved tour",
                                               e.tour_exchanges(), s.prefix)
                                 : "");
    out += fmt::format("  {:10} {:^30} | {:^29}\n", "", "predicted (s)", "realised so far (s)");
    out += fmt::format("  {:>4} {:>5} {:>10} {:>9} {:>9} | {:>9} {:>9} {:>9}\n", "leg", "d",
                       "delib", "begin", "end", "delib", "begin", "end");
    const std::size_t focus = focus_leg();
    for (std::size_t i = 0; i < e.legs().size(); ++i) {
      const LegRecord& leg = e.legs()[i];
      out += fmt::format(
          "{} {:>4} {:>5} {:>10} {:>9.2f} {:>9.2f} | {:>9} {:>9} {:>9}\n", i == focus ? '>' : ' ',
          i + 1, leg.distance,
          std::isinf(leg.scheduled_allotment) ? std::string("full")
                                              : fmt::format("{:.2f}", leg.scheduled_allotment),
          leg.predicted_begin, leg.predicted_end,
          seconds_or_dash(slices_done_ > i, leg.realised_deliberation()),
          seconds_or_dash(leg.started, leg.begin), seconds_or_dash(leg.finished, leg.end));
    }
    out +=
        "(d: Manhattan cells; delib: deliberation, 'full' until complete; '>' the current "
        "leg; '-' not yet realised)\n";
    io_.out << out;
  }

  std::unique_ptr<PreparedRun> run_;
  Streams io_;
  std::string last_error_;          // of the last command; empty if it was good
  bool report_errors_ = true;       // print "error: ..." (a terminal session)
  std::vector<TraceEvent> traced_;  // entries of the event being run
  std::size_t slices_done_ = 0;     // path-planning slices ended (legs are taken in order)
  bool tour_done_ = false;
  bool finished_ = false;
};

}  // namespace

void add_step_command(CLI::App& app, Streams io) {
  auto o = std::make_shared<StepOptions>();
  CLI::App* cmd = app.add_subcommand(
      "step",
      "Step one simulation event by event: step, until, next, state, map, schedule, summary");
  cmd->add_option("scenario", o->scenario, "Grid scenario YAML file")
      ->required()
      ->type_name("FILE");
  cmd->add_option("--seed", o->seed, "Override the scenario's seed")->type_name("N");
  cmd->add_option("--scheduler", o->scheduler, "Override the scenario's scheduler")
      ->type_name("NAME")
      ->check(scheduler_name());
  add_set_option(*cmd, o->set);
  cmd->add_option("--commands", o->commands,
                  "Read the commands from FILE instead of stdin (a script: its first bad command "
                  "exits 2, naming FILE:LINE)")
      ->type_name("FILE");
  cmd->footer(kHelp);
  cmd->callback([o, io] {
    ResolvedScenario opened = open_scenario(
        o->scenario, command_overrides(o->seed, o->scheduler, o->set), "use 'courier plan'");
    std::istringstream file;
    if (!o->commands.empty()) file.str(read_text_file(o->commands, "command file", kMaxYamlBytes));
    const bool terminal = o->commands.empty() && ::isatty(STDIN_FILENO);
    LineSource in(o->commands.empty() ? std::cin : file, terminal);
    const std::string source = o->commands.empty() ? "stdin" : o->commands;
    Stepper stepper(prepare_run(std::move(opened)), io);
    stepper.set_report_errors(terminal);
    stepper.banner();
    std::string last;  // the last command, which Enter alone repeats on a terminal
    for (std::string line; in.next(line);) {
      if (terminal && line.find_first_not_of(" \t") == std::string::npos) line = last;
      const bool go_on = stepper.execute(line);
      io.out.flush();
      if (!stepper.last_error().empty() && !terminal)
        throw InputError(source, static_cast<int>(in.line_number()), 0, stepper.last_error(),
                         InputError::Kind::usage);
      if (!go_on) break;
      if (line.find_first_not_of(" \t") != std::string::npos) last = line;
    }
  });
}

}  // namespace courier
