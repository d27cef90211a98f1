// The extension behind the Python package `courier` (tools/python/courier/:
// __init__.py gives every function its Python signature and documents it,
// __init__.pyi is its stub). Scenarios, runs, plans, comparisons and
// calibrations from Python, with results as Python objects (NumPy arrays when
// NumPy is installed, else lists), and schedulers written in Python, open or
// closed loop. docs/contracts.md ("Python") is the contract;
// tools/python/README.md shows it in use.
//
// A source is a scenario file (str or os.PathLike), a dict in the YAML
// schema, or a Scenario. Bad input raises courier.InputError (a ValueError)
// whose message is the CLI's one line (file:line:column: what), without the
// "courier: " prefix; the CLI's internal failures raise RuntimeError. An
// exception raised by a Python scheduler is the InputError's __cause__, its
// traceback kept. Everything long runs with the GIL released; Python
// schedulers take it back while they decide, so compare runs them from its
// worker threads.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "scheduling/allotment.hpp"
#include "scheduling/sampled_profile.hpp"
#include "scheduling/sched1.hpp"
#include "scheduling/scheduler.hpp"
#include "sim/closed_loop.hpp"
#include "sim/input_error.hpp"
#include "sim/path_planner.hpp"
#include "tools/cli/app.hpp"
#include "tools/cli/commands.hpp"
#include "tools/experiments/auto_profile.hpp"
#include "tools/experiments/opened_scenario.hpp"
#include "tools/io/json.hpp"
#include "tools/runs/planning.hpp"
#include "tools/runs/prepared_run.hpp"
#include "tools/runs/user_rescheduler.hpp"
#include "tools/scenario/profile_yaml.hpp"
#include "tools/scenario/scenario.hpp"

namespace py = pybind11;

namespace courier {
namespace {

using scheduling::PathProfile;

PyObject* input_error_type = nullptr;

const char* kind_name(InputError::Kind kind) {
  switch (kind) {
    case InputError::Kind::value:
      return "value";
    case InputError::Kind::file:
      return "file";
    case InputError::Kind::syntax:
      return "syntax";
    case InputError::Kind::usage:
      return "usage";
    case InputError::Kind::uncalibrated:
      return "uncalibrated";
    case InputError::Kind::world:
      return "world";
  }
  return "value";
}

// The file name of a dict scenario. Its YAML is json.dumps of the dict,
// text the user never wrote: its errors name the key path (YamlReader puts
// it in the message), never a line or column of that text.
constexpr const char* kDictSource = "<dict>";

// ---------------------------------------------------------------- kept exceptions

// A Python scheduler's exception crosses C++ (and compare's worker threads)
// as a message; the exception itself waits here, its traceback attached, to
// become the __cause__ of the InputError that carries its message.
struct KeptException {
  std::string message;
  py::object exception;
};
std::mutex kept_mutex;
std::vector<KeptException>& kept_exceptions() {
  static auto* kept = new std::vector<KeptException>();  // never destroyed
  return *kept;
}

// With the GIL: `e` as the message `what` and a kept exception.
std::string keep_exception(py::error_already_set& e, const std::string& what) {
  const std::string message = what + ": " + py::str(e.type().attr("__name__")).cast<std::string>() +
                              ": " + one_line(py::str(e.value()).cast<std::string>());
  py::object value = e.value();
  if (e.trace()) PyException_SetTraceback(value.ptr(), e.trace().ptr());
  const std::lock_guard lock(kept_mutex);
  std::vector<KeptException>& kept = kept_exceptions();
  if (kept.size() >= 16) kept.erase(kept.begin());  // from calls that failed otherwise
  kept.push_back({message, std::move(value)});
  return message;
}

// With the GIL: the kept exception whose message `message` carries, or none;
// the others are dropped (their call is over).
py::object take_kept_exception(const std::string& message) {
  const std::lock_guard lock(kept_mutex);
  std::vector<KeptException>& kept = kept_exceptions();
  py::object cause;
  for (const KeptException& k : kept)
    if (!cause && message.find(k.message) != std::string::npos) cause = k.exception;
  kept.clear();
  return cause;
}

// Sets courier.InputError(message) with its kind, file, line and column.
// Chained from a Python scheduler's exception when the message is its.
void set_input_error(const std::string& message, const char* kind, const std::string& file,
                     int line, int column) {
  py::object error = py::reinterpret_borrow<py::object>(input_error_type)(message);
  error.attr("kind") = kind;
  error.attr("file") = file;
  error.attr("line") = line;
  error.attr("column") = column;
  if (py::object cause = take_kept_exception(message))
    PyException_SetCause(error.ptr(), cause.release().ptr());  // steals the reference
  PyErr_SetObject(input_error_type, error.ptr());
}

[[noreturn]] void raise_input_error(const std::string& message, const char* kind,
                                    const std::string& file, int line, int column) {
  set_input_error(message, kind, file, line, column);
  throw py::error_already_set();
}

Json to_json_value(const std::string& text) { return Json::parse(text); }

py::object to_python(const Json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

// ---------------------------------------------------------------- NumPy or none

// NumPy is optional: arrays where the environment has it, lists where not.
bool have_numpy() {
  try {
    py::module_::import("numpy");
    return true;
  } catch (py::error_already_set& e) {
    if (!e.matches(PyExc_ImportError)) throw;
    return false;
  }
}

// One value per row, as a NumPy array of T or a list.
template <class T, class Rows, class F>
py::object numbers(const Rows& rows, F field) {
  if (!have_numpy()) {
    py::list values;
    for (const auto& row : rows) values.append(static_cast<T>(field(row)));
    return values;
  }
  py::array_t<T> a(static_cast<py::ssize_t>(rows.size()));
  auto m = a.template mutable_unchecked<1>();
  for (std::size_t i = 0; i < rows.size(); ++i) m(static_cast<py::ssize_t>(i)) = field(rows[i]);
  return a;
}

py::object double_numbers(const std::vector<double>& values) {
  return numbers<double>(values, [](double v) { return v; });
}

// ---------------------------------------------------------------- sources

// The scenario as parsed, not opened yet (a Scenario object as it is): what
// load_scenario returns, opened by the functions that plan or run it.
Scenario parsed_scenario(const py::handle& source) {
  if (py::isinstance<Scenario>(source)) return source.cast<Scenario>();
  if (py::isinstance<py::dict>(source)) {
    // JSON is YAML: the dict goes through the same strict reader as files;
    // its messages name the key path, not this text's lines (kDictSource).
    // Paths and NumPy scalars are values too; anything else is named.
    const py::cpp_function plain([](const py::object& value) -> py::object {
      if (py::hasattr(value, "__fspath__")) return py::module_::import("os").attr("fspath")(value);
      if (py::hasattr(value, "item") && py::hasattr(value, "dtype")) return value.attr("item")();
      throw InputError(kDictSource, 0, 0,
                       "a " + py::str(value.get_type().attr("__name__")).cast<std::string>() +
                           " is not a scenario value (expected str, a number, bool, None, a "
                           "list, a dict or a path)");
    });
    const std::string text =
        py::module_::import("json")
            .attr("dumps")(source, py::arg("indent") = 1, py::arg("default") = plain)
            .cast<std::string>();
    return parse_scenario(text, kDictSource);
  }
  const std::string path = py::str(py::module_::import("os").attr("fspath")(source));
  return load_scenario(path);
}

// The CLI's one open path (tools/experiments/opened_scenario.hpp): the
// overrides first, then the world, `profile: auto` and the model.
// `simulation`: what an abstract scenario is told, for a run.
ResolvedScenario opened(const py::handle& source, const ScenarioOverrides& overrides,
                        const std::string& simulation = {}) {
  return open_scenario(parsed_scenario(source), overrides, simulation);
}

ScenarioOverrides overrides_of(const std::optional<std::string>& scheduler,
                               const std::optional<std::uint64_t>& seed,
                               const std::optional<std::string>& planner) {
  ScenarioOverrides o;
  o.scheduler = scheduler;
  o.seed = seed;
  o.planner = planner;
  return o;
}

// ---------------------------------------------------------------- profiles

// [[x, y], ...]: a NumPy array of shape (n, 2), or a list of lists.
py::object breakpoint_array(const PathProfile& p) {
  const auto& points = p.breakpoints();
  if (!have_numpy()) {
    py::list rows;
    for (const auto& b : points) rows.append(py::make_tuple(b.x, b.y));
    return rows;
  }
  py::array_t<double> a({static_cast<py::ssize_t>(points.size()), py::ssize_t{2}});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i) {
    m(static_cast<py::ssize_t>(i), 0) = points[i].x;
    m(static_cast<py::ssize_t>(i), 1) = points[i].y;
  }
  return a;
}

PathProfile profile_of(const py::handle& given) {
  if (py::isinstance<PathProfile>(given)) return given.cast<PathProfile>();
  if (py::isinstance<py::str>(given) || py::hasattr(given, "__fspath__"))
    return load_profile_file(py::str(py::module_::import("os").attr("fspath")(given))).profile;
  throw py::type_error("profile: expected a courier.Profile or a profile file name");
}

// ---------------------------------------------------------------- runs

struct Run {
  py::object json;  // as `courier run --json`
  std::string json_text;
  std::string scenario, scheduler;  // the scenario's name, the scheduler's
  std::uint64_t seed = 0;
  double predicted_completion = 0, simulated_completion = 0;
  std::size_t decisions = 0;  // closed loop: decision points (0 for an open loop)
  py::dict legs, trace;
  std::vector<std::string> violations;
};

std::string seconds_text(double t) {
  std::ostringstream o;
  o.precision(1);
  o << std::fixed << t;
  return o.str();
}

std::string run_repr(const Run& r) {
  return "<courier.Run " + r.scenario + " seed " + std::to_string(r.seed) + " " + r.scheduler +
         ": " + std::to_string(py::len(r.legs["end"])) + " legs, simulated " +
         seconds_text(r.simulated_completion) + " s, predicted " +
         seconds_text(r.predicted_completion) + " s" +
         (r.decisions > 0 ? ", " + std::to_string(r.decisions) + " decisions" : "") + ">";
}

// Columns walked from a record's field tables (sim/record_field.hpp), as
// NumPy arrays (lists without NumPy),
// one row per record: a number or allotment as float64 (NaN where a row
// lacks the field), an integer as int32, a count as uint64 and a flag as
// bool (0 and false where it lacks it), text as str; a cell as NAME_x and
// NAME_y (the trace's robot as x and y); paths are left out.
class Columns {
 public:
  explicit Columns(std::size_t rows) : rows_(rows) {}

  template <class Record>
  void add(FieldTable<Record> table, const Record& record, std::size_t row) {
    for (const RecordField<Record>& field : table) {
      if (field.type == FieldType::path) continue;
      const FieldValue value = field.get(record);
      if (const Cell* c = std::get_if<Cell>(&value)) {
        const std::string name(field.name);
        const bool robot = name == "robot";
        at(robot ? "x" : name + "_x", FieldType::integer)[row] = c->x;
        at(robot ? "y" : name + "_y", FieldType::integer)[row] = c->y;
      } else {
        at(std::string(field.name), field.type)[row] = value;
      }
    }
  }
  // Declares a table's columns, in its order, before any row has them.
  template <class Record>
  void declare(FieldTable<Record> table) {
    for (const RecordField<Record>& field : table) {
      if (field.type == FieldType::path) continue;
      const std::string name(field.name);
      if (field.type == FieldType::cell) {
        at(name == "robot" ? "x" : name + "_x", FieldType::integer);
        at(name == "robot" ? "y" : name + "_y", FieldType::integer);
      } else {
        at(name, field.type);
      }
    }
  }

  py::dict dict() const {
    py::dict out;
    for (const Column& c : columns_) out[py::str(c.name)] = array(c);
    return out;
  }

 private:
  struct Column {
    std::string name;
    FieldType type;
    std::vector<FieldValue> values;
  };

  std::vector<FieldValue>& at(const std::string& name, FieldType type) {
    for (Column& c : columns_)
      if (c.name == name) return c.values;
    return columns_.push_back({name, type, std::vector<FieldValue>(rows_)}), columns_.back().values;
  }

  // One value per row (numbers(), above), `missing` where a row lacks it.
  template <class T>
  static py::object numbers(const std::vector<FieldValue>& values, T missing) {
    return courier::numbers<T>(values, [missing](const FieldValue& value) {
      const T* v = std::get_if<T>(&value);
      return v != nullptr ? *v : missing;
    });
  }

  static py::object array(const Column& c) {
    switch (c.type) {
      case FieldType::flag:
        return numbers<bool>(c.values, false);
      case FieldType::integer:
      case FieldType::cell:
        return numbers<int>(c.values, 0);
      case FieldType::count:
        return numbers<std::uint64_t>(c.values, 0);
      case FieldType::number:
      case FieldType::allotment:
        return numbers<double>(c.values, std::numeric_limits<double>::quiet_NaN());
      case FieldType::text:
      case FieldType::path:
        break;
    }
    py::list texts;
    for (const FieldValue& v : c.values)
      texts.append(std::holds_alternative<std::string>(v) ? std::get<std::string>(v) : "");
    return have_numpy() ? py::module_::import("numpy").attr("array")(texts) : texts;
  }

  std::size_t rows_;
  std::vector<Column> columns_;
};

// The trace's columns: the common fields, then every kind's (sim/trace_event.hpp).
py::dict trace_columns(const std::vector<TraceEvent>& events) {
  Columns columns(events.size());
  columns.declare(trace_event_fields());
  columns.declare(path_slice_end_fields());
  columns.declare(tour_slice_end_fields());
  columns.declare(departure_fields());
  columns.declare(move_fields());
  columns.declare(arrival_fields());
  for (std::size_t i = 0; i < events.size(); ++i) {
    const TraceEvent& t = events[i];
    columns.add(trace_event_fields(), t, i);
    if (const auto* p = std::get_if<PathSliceEnd>(&t.payload))
      columns.add(path_slice_end_fields(), *p, i);
    if (const auto* p = std::get_if<TourSliceEnd>(&t.payload))
      columns.add(tour_slice_end_fields(), *p, i);
    if (const auto* p = std::get_if<Departure>(&t.payload)) columns.add(departure_fields(), *p, i);
    if (const auto* p = std::get_if<Move>(&t.payload)) columns.add(move_fields(), *p, i);
    if (const Arrival* a = t.arrival()) columns.add(arrival_fields(), *a, i);
  }
  return columns.dict();
}

py::dict leg_columns(const std::vector<LegRecord>& legs) {
  Columns columns(legs.size());
  columns.declare(leg_record_fields());
  for (std::size_t i = 0; i < legs.size(); ++i) columns.add(leg_record_fields(), legs[i], i);
  return columns.dict();
}

Run simulate(const py::handle& source, const std::optional<std::string>& scheduler,
             const std::optional<std::uint64_t>& seed, const std::optional<std::string>& planner) {
  ResolvedScenario scenario =
      opened(source, overrides_of(scheduler, seed, planner), "use 'courier plan'");
  std::unique_ptr<PreparedRun> prepared;
  std::vector<TraceEvent> events;
  std::string text;
  {
    const py::gil_scoped_release unlocked;
    prepared = prepare_run(std::move(scenario));
    prepared->execution->set_trace([&events](const TraceEvent& t) { events.push_back(t); });
    prepared->execution->run();
    text = dump_checked(run_json(*prepared), prepared->scenario.file);
  }
  Run r;
  r.json_text = text;
  r.json = to_python(to_json_value(text));
  const Execution& e = *prepared->execution;
  r.scenario = prepared->scenario.name;
  r.scheduler = prepared->scenario.scheduler;
  r.seed = prepared->scenario.seed;
  r.decisions = e.decisions();
  r.predicted_completion = prepared->schedule.predicted_completion;
  r.simulated_completion = e.simulated_completion();
  r.violations = e.violations();
  r.legs = leg_columns(e.legs());
  r.trace = trace_columns(events);
  return r;
}

std::string plan_text(const ResolvedScenario& r) {
  const py::gil_scoped_release unlocked;
  return dump_checked(plan_json(r.scenario(), scenario_prediction(r, plan_scenario(r))),
                      r.scenario().file);
}

// ---------------------------------------------------------------- the CLI

struct CliResult {
  int status;
  std::string out, err;
};

CliResult call_cli(std::vector<std::string> args) {
  args.insert(args.begin(), "courier");
  std::ostringstream out, err;
  int status = 0;
  {
    const py::gil_scoped_release unlocked;
    status = courier_main(args, out, err);
  }
  return {status, out.str(), err.str()};
}

// The CLI's exit statuses as exceptions: 2 is InputError with its one line.
void raise_for_status(const CliResult& r) {
  if (r.status == 0) return;
  std::string line = r.err.substr(0, r.err.find('\n'));
  if (line.rfind("courier: ", 0) == 0) line.erase(0, 9);
  if (r.status == 2) raise_input_error(line, "usage", "", 0, 0);
  throw std::runtime_error(line);
}

// A subcommand's long option names, as keywords (--tour-trials is
// tour_trials), each with what it takes; from the CLI's own
// definition, so that compare(**options) knows exactly what the CLI takes.
py::list command_options(const std::string& command) {
  CLI::App app;
  std::ostringstream sink;
  const Streams io{sink, sink};
  if (command == "compare")
    add_compare_command(app, io);
  else if (command == "calibrate")
    add_calibrate_command(app, io);
  else
    throw py::value_error("no options listed for the command '" + command + "'");
  // (keyword, flag, takes several values); the app's own --log-level too.
  py::list names;
  names.append(py::make_tuple("log_level", false, false));
  for (const CLI::Option* o : app.get_subcommand(command)->get_options()) {
    for (std::string name : o->get_lnames()) {
      if (name == "help") continue;
      for (char& c : name)
        if (c == '-') c = '_';
      names.append(
          py::make_tuple(name, o->get_expected_max() == 0, o->get_items_expected_max() > 1));
    }
  }
  return names;
}

// ---------------------------------------------------------------- Python schedulers

// A registered Python scheduler's functions, held by C++ (its row's `make`
// and its closed loop's factory): replaced under the GIL by
// register_scheduler(replace=True), dropped while the interpreter lives and
// at its exit (see the atexit hook below), never touched after it.
struct PythonCallable {
  py::object function;  // (profile, legs) -> seconds per leg, up front
  py::object decide;    // (DecisionState) -> seconds per open leg, or None: open loop
  scheduling::SchedulerTraits traits;  // as registered (name and help point into `name`, `help`)
  std::string name, help;
};

std::mutex python_callables_mutex;
std::map<std::string, std::shared_ptr<PythonCallable>>& python_callables() {
  static auto* held = new std::map<std::string, std::shared_ptr<PythonCallable>>();  // never freed
  return *held;
}

void forget_python_callables() {
  const std::lock_guard lock(python_callables_mutex);
  for (const auto& [name, c] : python_callables()) c->function = c->decide = py::object();
}

// One run of a Python closed loop: its scenario and what it decided so far.
struct PythonRun {
  PythonRun(std::shared_ptr<PythonCallable> c, const ResolvedScenario& r)
      : callable(std::move(c)),
        scenario(r.scenario()),
        profile(r.model().profile),
        world(r.world() ? std::optional<World>(*r.world()) : std::nullopt) {}
  std::shared_ptr<PythonCallable> callable;
  Scenario scenario;  // resolved: its overrides applied, `profile: auto` resolved
  PathProfile profile;
  std::vector<double> decided;  // per leg, as last decided
  std::vector<bool> was_decided;
  std::size_t decisions = 0;
  std::map<std::string, Rescheduler> builtin;
  std::optional<World> world;  // the run's, for decide_as's built-in closed loops
};

// What a decide callback sees at a decision point: read-only, all plain
// Python values (docs/contracts.md, "Python").
struct DecisionState {
  explicit DecisionState(PathProfile p) : profile(std::move(p)) {}
  double now = 0;
  std::pair<int, int> robot;  // the robot's cell (x, y)
  int leg = 0;                // the leg it is on (1-based; 0 before it first departs)
  std::size_t legs_done = 0;  // legs whose planning is over (the first open leg's index)
  double work_done = 0;   // seconds the first open leg has been planned (its slice is under way)
  double robot_busy = 0;  // seconds before the robot stands at the first open leg's start
  std::vector<double> open_distances;
  std::vector<std::pair<int, int>> ahead;  // per leg ahead: planned cells, unplanned distance
  std::optional<std::vector<double>> allotments;  // the last decision's, for the open legs
  std::size_t decision = 0;                       // decisions taken before this one in the run
  bool given_order = false;
  double window = 0, rest = 0;
  PathProfile profile;
  double speed = 1;
  // For decide_as: the run's scenario, the built-in closed loops asked so far.
  std::shared_ptr<PythonRun> run;
  DecisionPoint point;
};

// The allotments a built-in closed loop (pr1-cl, pr1-dp, ...) decides at the
// state's decision point, in the run's scenario.
std::vector<double> decide_as(const DecisionState& state, const std::string& name) {
  const scheduling::SchedulerTraits* t = scheduling::find_scheduler(name);
  if (t == nullptr || !t->closed_loop())
    throw py::value_error("decide_as: '" + name + "' is not a built-in closed-loop scheduler");
  const py::gil_scoped_release unlocked;
  Rescheduler& solve = state.run->builtin[name];
  if (!solve) {
    Scenario s = state.run->scenario;
    s.scheduler = name;
    solve = rescheduler_for(ResolvedScenario(std::move(s), state.run->world));
  }
  return solve(state.point).allotments;
}

// The completion allotments predict at `point`: the processor plans the open
// legs in order from now (the first one's work done counted), the robot
// reaches the first open leg's start after `robot_busy`, and each leg begins
// once the robot stands at its start and its path is planned.
double predicted_completion(const PathProfile& profile, const DecisionPoint& point,
                            double robot_busy, const std::vector<double>& allotments) {
  double processor = point.now, robot = point.now + robot_busy;
  for (std::size_t i = 0; i < allotments.size(); ++i) {
    processor += i == 0 ? std::max(0.0, allotments[0] - point.work_done) : allotments[i];
    robot =
        std::max(robot, processor) + profile.travel_time(point.open_distances[i], allotments[i]);
  }
  return robot + point.rest;
}

// With the GIL: decide's answer as allotments, one finite number >= 0 per open leg.
std::vector<double> checked_allotments(const py::object& answer, const DecisionPoint& point,
                                       const std::string& name, const std::string& file) {
  const std::string who = "python scheduler " + name + ": decide";
  std::vector<double> allotments;
  try {
    allotments = answer.cast<std::vector<double>>();
  } catch (const py::cast_error&) {
    throw InputError(file, 0, 0,
                     who + " returned " +
                         py::str(answer.get_type().attr("__name__")).cast<std::string>() +
                         ", expected a sequence of deliberation seconds, one per open leg");
  }
  if (allotments.size() != point.open_distances.size())
    throw InputError(file, 0, 0,
                     who + " returned " + std::to_string(allotments.size()) + " allotments for " +
                         std::to_string(point.open_distances.size()) + " open legs");
  for (std::size_t i = 0; i < allotments.size(); ++i)
    if (!std::isfinite(allotments[i]) || allotments[i] < 0)
      throw InputError(file, 0, 0,
                       who + " returned " + py::str(py::float_(allotments[i])).cast<std::string>() +
                           " seconds for open leg " + std::to_string(i) + " (leg " +
                           std::to_string(point.first_open + i + 1) +
                           "): expected a finite number >= 0");
  return allotments;
}

// The Rescheduler of one run: decide called with the GIL at every decision point.
Rescheduler python_rescheduler(std::shared_ptr<PythonRun> run) {
  return [run](const DecisionPoint& point) {
    const PythonCallable& c = *run->callable;
    DecisionState state(run->profile);
    state.now = point.now;
    state.robot = {point.robot.x, point.robot.y};
    state.leg = point.leg;
    state.legs_done = point.first_open;
    state.work_done = point.work_done;
    state.robot_busy = run_state(run->profile, run->scenario.speed, point).robot_busy;
    state.open_distances = point.open_distances;
    for (const DecisionPoint::Travel& t : point.ahead)
      state.ahead.emplace_back(t.planned_cells, t.unplanned_distance);
    const std::size_t end = point.first_open + point.open_distances.size();
    if (end <= run->decided.size()) {
      bool all = true;
      for (std::size_t i = point.first_open; i < end; ++i) all = all && run->was_decided[i];
      if (all)
        state.allotments = std::vector<double>(run->decided.begin() + point.first_open,
                                               run->decided.begin() + end);
    }
    state.decision = run->decisions;
    state.given_order = point.given_order;
    state.window = point.window;
    state.rest = point.rest;
    state.speed = run->scenario.speed;
    state.run = run;
    state.point = point;
    Decision decision;
    {
      const py::gil_scoped_acquire locked;
      if (!c.decide)
        throw std::invalid_argument("python scheduler " + c.name + ": the interpreter has exited");
      py::object answer;
      try {
        answer = c.decide(state);
      } catch (py::error_already_set& e) {
        throw InputError(run->scenario.file, 0, 0,
                         keep_exception(e, "python scheduler " + c.name + ": decide"));
      }
      decision.allotments = checked_allotments(answer, point, c.name, run->scenario.file);
    }
    decision.predicted_completion =
        predicted_completion(run->profile, point, state.robot_busy, decision.allotments);
    if (run->decided.size() < end) {
      run->decided.resize(end, 0);
      run->was_decided.resize(end, false);
    }
    for (std::size_t i = 0; i < decision.allotments.size(); ++i) {
      run->decided[point.first_open + i] = decision.allotments[i];
      run->was_decided[point.first_open + i] = true;
    }
    ++run->decisions;
    return decision;
  };
}

// The row a Python scheduler registers: its up-front decisions are
// `callable->function`'s (whatever it is when a schedule is made).
scheduling::SchedulerTraits python_row(const std::shared_ptr<PythonCallable>& callable) {
  scheduling::SchedulerTraits row = callable->traits;
  row.make = [callable](const PathProfile& profile, std::span<const double> legs,
                        const std::optional<scheduling::TourProfile>&) {
    const std::string& name = callable->name;
    std::vector<double> deliberation;
    {
      const py::gil_scoped_acquire locked;
      if (!callable->function)
        throw std::invalid_argument("python scheduler " + name + ": the interpreter has exited");
      py::object result;
      try {
        const std::vector<double> distances(legs.begin(), legs.end());
        result = callable->function(profile, double_numbers(distances));
      } catch (py::error_already_set& e) {
        throw std::invalid_argument(keep_exception(e, "python scheduler " + name));
      }
      try {
        deliberation = result.cast<std::vector<double>>();
      } catch (const py::cast_error&) {
        throw std::invalid_argument("python scheduler " + name +
                                    ": expected a sequence of deliberation seconds, one per leg");
      }
    }
    return scheduling::allotted_schedule(profile, legs, deliberation);
  };
  return row;
}

bool same_traits(const scheduling::SchedulerTraits& a, const scheduling::SchedulerTraits& b) {
  return a.help == b.help && a.baseline == b.baseline &&
         a.plans_until_complete == b.plans_until_complete &&
         a.departs_after_arrival == b.departs_after_arrival &&
         a.plans_everything_first == b.plans_everything_first && a.profile == b.profile;
}

void register_python_scheduler(const std::string& name, py::function function,
                               const std::string& help, const py::object& decide, bool replace,
                               bool baseline, bool plans_until_complete, bool departs_after_arrival,
                               bool plans_everything_first, bool improved_profile) {
  if (!decide.is_none() && !PyCallable_Check(decide.ptr()))
    throw py::type_error("register_scheduler: decide must be callable or None");
  auto callable = std::make_shared<PythonCallable>();
  callable->function = std::move(function);
  callable->decide = decide.is_none() ? py::object() : decide;
  callable->name = name;
  callable->help = help;
  scheduling::SchedulerTraits& row = callable->traits;
  row.name = callable->name;
  row.help = callable->help;
  row.baseline = baseline;
  row.plans_until_complete = plans_until_complete;
  row.departs_after_arrival = departs_after_arrival;
  row.plans_everything_first = plans_everything_first;
  row.profile = improved_profile ? scheduling::ProfileVariant::improved_order
                                 : scheduling::ProfileVariant::given_order;
  const std::lock_guard lock(python_callables_mutex);
  auto& held = python_callables();
  if (const auto found = held.find(name); found != held.end()) {
    PythonCallable& old = *found->second;
    if (!replace)
      throw py::value_error("a scheduler named '" + name +
                            "' exists already (replace=True replaces a Python scheduler)");
    if (!same_traits(old.traits, row))
      throw py::value_error("register_scheduler(replace=True): '" + name +
                            "' was registered with another help or other traits; only its "
                            "function and decide can be replaced (a new name, or a new "
                            "interpreter, for new traits)");
    old.function = callable->function;  // with the GIL: no decision reads them meanwhile
    old.decide = callable->decide;
    return;
  }
  if (replace && scheduling::find_scheduler(name) != nullptr)
    throw py::value_error("the scheduler '" + name +
                          "' is not a Python scheduler: built-in and C++ rows cannot be replaced");
  try {
    scheduling::register_scheduler(python_row(callable));
    // Its closed loop, when it has a decide (looked up per run, so a
    // replacement that adds or drops decide takes effect at the next run).
    register_rescheduler(name, [callable](const ResolvedScenario& r) -> Rescheduler {
      {
        const py::gil_scoped_acquire locked;
        if (!callable->decide) return nullptr;
      }
      return python_rescheduler(std::make_shared<PythonRun>(callable, r));
    });
  } catch (const std::invalid_argument& e) {
    throw py::value_error(e.what());
  }
  held.emplace(name, std::move(callable));
}

}  // namespace
}  // namespace courier

PYBIND11_MODULE(_courier, m) {
  using namespace courier;
  m.doc() = "The extension behind the package courier (its __init__ documents every name)";

  static py::exception<InputError> error_type(m, "InputError", PyExc_ValueError);
  input_error_type = error_type.ptr();
  error_type.attr("kind") = "value";
  error_type.attr("file") = "";
  error_type.attr("line") = 0;
  error_type.attr("column") = 0;
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      if (e.file() != kDictSource) {
        set_input_error(one_line(e.what()), kind_name(e.kind()), e.file(), e.line(), e.column());
        return;
      }
      // "<dict>:L:C: what" -> "<dict>: what"
      std::string message = e.what();
      std::string located = e.file();
      if (e.line() > 0) located += ":" + std::to_string(e.line());
      if (e.line() > 0 && e.column() > 0) located += ":" + std::to_string(e.column());
      if (message.rfind(located + ": ", 0) == 0)
        message = e.file() + ": " + message.substr(located.size() + 2);
      set_input_error(one_line(message), kind_name(e.kind()), e.file(), 0, 0);
    }
  });

  py::class_<scheduling::PathProfile>(m, "Profile",
                                      "A path-planning performance profile: expected travel "
                                      "seconds per cell y against deliberation seconds per cell x")
      .def(py::init([](const std::vector<std::array<double, 2>>& breakpoints,
                       std::optional<double> complete_at) {
             std::vector<scheduling::Breakpoint> points;
             for (const auto& b : breakpoints) points.push_back({b[0], b[1]});
             try {
               const PathProfile p = PathProfile::piecewise(points);
               return complete_at ? p.with_complete_at(*complete_at) : p;
             } catch (const std::invalid_argument& e) {
               throw InputError("profile", 0, 0, e.what());
             }
           }),
           py::arg("breakpoints"), py::arg("complete_at") = py::none(),
           "From breakpoints [[x, y], ...]: x from 0 increasing, y falling, convex")
      .def_static(
          "paper",
          [](double a, double b, double tau_pt, double speed) {
            try {
              return PathProfile::paper(a, b, tau_pt, speed);
            } catch (const std::invalid_argument& e) {
              throw InputError("profile", 0, 0, e.what());
            }
          },
          py::arg("a"), py::arg("b"), py::arg("tau_pt"), py::arg("speed") = 1.0,
          "The paper's one-slope form {a, b, tau_pt, v}")
      .def_static(
          "from_function",
          [](const py::function& f, const std::vector<double>& x,
             std::optional<double> complete_at) {
            try {
              return scheduling::sampled_profile([&f](double t) { return f(t).cast<double>(); }, x,
                                                 complete_at);
            } catch (const std::invalid_argument& e) {
              throw InputError("profile", 0, 0, e.what());
            }
          },
          py::arg("function"), py::arg("x"), py::arg("complete_at") = py::none(),
          "y = function(x) sampled at x (from 0), as its lower convex hull")
      .def_static(
          "load",
          [](const py::object& path) {
            return load_profile_file(py::str(py::module_::import("os").attr("fspath")(path)))
                .profile;
          },
          py::arg("path"), "The path profile of a profile file (what calibrate --out writes)")
      .def_property_readonly("breakpoints", &breakpoint_array)
      .def_property_readonly("complete_at", &PathProfile::complete_at)
      .def_property_readonly("segments", &PathProfile::segments)
      .def("slope", &PathProfile::slope, py::arg("segment"))
      .def("per_cell_travel", &PathProfile::per_cell_travel, py::arg("x"))
      .def("travel_time", &PathProfile::travel_time, py::arg("distance"), py::arg("deliberation"))
      .def("max_useful_deliberation", &PathProfile::max_useful_deliberation, py::arg("distance"))
      .def("__repr__", [](const PathProfile& p) {
        return "<courier.Profile with " + std::to_string(p.breakpoints().size()) + " breakpoints>";
      });

  py::class_<Scenario>(m, "Scenario", "A scenario as read from YAML (scenarios/README.md)")
      .def_readonly("file", &Scenario::file)
      .def_readwrite("name", &Scenario::name)
      .def_readwrite("seed", &Scenario::seed)
      .def_readwrite("scheduler", &Scenario::scheduler)
      .def_readwrite("planner", &Scenario::planner)
      .def_readwrite("expansion_cost", &Scenario::expansion_cost)
      .def_readwrite("exchange_cost", &Scenario::exchange_cost)
      .def_readwrite("carry_over", &Scenario::carry_over)
      .def_readwrite("legs", &Scenario::legs)
      .def_property_readonly("abstract", &Scenario::abstract)
      .def_property(
          "profile", [](const Scenario& s) { return s.profile; },
          [](Scenario& s, const py::object& p) {
            if (p.is_none())
              s.profile.reset();
            else
              s.profile = profile_of(p);
          },
          "The path profile (None: the calibrated default)")
      .def("__repr__", [](const Scenario& s) {
        return "<courier.Scenario " + s.name + " (" + s.file + ") seed " + std::to_string(s.seed) +
               " " + s.scheduler + ">";
      });

  m.def(
      "load_scenario", [](const py::object& source) { return parsed_scenario(source); },
      py::arg("source"), "A scenario from a file name or a dict in the YAML schema");

  py::class_<Run>(m, "Run", "A simulated run: the CLI's JSON, legs and trace as NumPy arrays")
      .def_readonly("json", &Run::json, "The dict `courier run --json` prints")
      .def_readonly("json_text", &Run::json_text, "Its line, byte for byte")
      .def_readonly("predicted_completion", &Run::predicted_completion)
      .def_readonly("simulated_completion", &Run::simulated_completion)
      .def_readonly("legs", &Run::legs,
                    "Per leg, the fields of run --json's simulation.legs (sim/leg_record.hpp): "
                    "from_x, from_y, to_x, to_y, distance, scheduled_deliberation, "
                    "realised_deliberation, expansions, ...")
      .def_readonly("trace", &Run::trace,
                    "Per kernel event, the fields of its --trace record (sim/trace_event.hpp): "
                    "event, time, kind, leg, x, y, detail, then each kind's (expansions, "
                    "along_plan, ...; NaN, 0, false or '' where the event's kind lacks one)")
      .def_readonly("violations", &Run::violations)
      .def_readonly("scenario", &Run::scenario, "The scenario's name")
      .def_readonly("scheduler", &Run::scheduler)
      .def_readonly("seed", &Run::seed)
      .def_readonly("decisions", &Run::decisions,
                    "Closed loop: the decision points the run took (0 for an open loop)")
      .def("__repr__", &run_repr);

  py::class_<DecisionState>(m, "DecisionState",
                            "What a closed-loop decide(state) sees at a decision point")
      .def_readonly("now", &DecisionState::now, "Simulated seconds")
      .def_readonly("robot", &DecisionState::robot, "The robot's cell, (x, y)")
      .def_readonly("leg", &DecisionState::leg,
                    "The leg the robot is on (1-based; 0 before it first departs)")
      .def_readonly("legs_done", &DecisionState::legs_done,
                    "Legs whose planning is over; the first open leg is leg legs_done + 1")
      .def_readonly("work_done", &DecisionState::work_done,
                    "Seconds the first open leg has been planned (its slice is under way), else 0")
      .def_readonly("robot_busy", &DecisionState::robot_busy,
                    "Expected seconds before the robot stands at the first open leg's start")
      .def_readonly("open_distances", &DecisionState::open_distances,
                    "Manhattan distance of each open leg, in tour order")
      .def_readonly("ahead", &DecisionState::ahead,
                    "Per leg the robot still has before the open ones: (planned cells, "
                    "unplanned distance)")
      .def_readonly("allotments", &DecisionState::allotments,
                    "The open legs' allotments as this run last decided them; None at its first "
                    "decision")
      .def_readonly("decision", &DecisionState::decision, "Decisions taken before this one")
      .def_readonly("given_order", &DecisionState::given_order)
      .def_readonly("window", &DecisionState::window)
      .def_readonly("rest", &DecisionState::rest)
      .def_readonly("profile", &DecisionState::profile, "The scenario's path profile")
      .def_readonly("speed", &DecisionState::speed, "Cells per second along a planned path")
      .def("decide_as", &decide_as, py::arg("scheduler"),
           "The allotments the built-in closed loop `scheduler` (pr1-cl, pr1-dp, ...) decides here")
      .def("__repr__", [](const DecisionState& d) {
        return "<courier.DecisionState at " + seconds_text(d.now) +
               " s: " + std::to_string(d.legs_done) + " legs planned, " +
               std::to_string(d.open_distances.size()) + " open>";
      });

  m.def(
      "simulate",
      [](const py::object& source, std::optional<std::string> scheduler,
         std::optional<std::uint64_t> seed,
         std::optional<std::string> planner) { return simulate(source, scheduler, seed, planner); },
      py::arg("source"), py::arg("scheduler") = py::none(), py::arg("seed") = py::none(),
      py::arg("planner") = py::none(), "Simulate a grid scenario; a Run");
  m.def(
      "run_json",
      [](const py::object& source, std::optional<std::string> scheduler,
         std::optional<std::uint64_t> seed, std::optional<std::string> planner) {
        return simulate(source, scheduler, seed, planner).json_text;
      },
      py::arg("source"), py::arg("scheduler") = py::none(), py::arg("seed") = py::none(),
      py::arg("planner") = py::none(), "The line `courier run --json` prints");
  m.def(
      "run",
      [](const py::object& source, std::optional<std::string> scheduler,
         std::optional<std::uint64_t> seed, std::optional<std::string> planner) {
        return simulate(source, scheduler, seed, planner).json;
      },
      py::arg("source"), py::arg("scheduler") = py::none(), py::arg("seed") = py::none(),
      py::arg("planner") = py::none(), "As `courier run --json`: a dict");
  auto planned = [](const py::object& source, std::optional<std::string> scheduler,
                    const py::object& profile) {
    Scenario s = parsed_scenario(source);
    if (!profile.is_none()) s.profile = profile_of(profile);
    return plan_text(
        open_scenario(std::move(s), overrides_of(scheduler, std::nullopt, std::nullopt)));
  };
  m.def("plan_json", planned, py::arg("source"), py::arg("scheduler") = py::none(),
        py::arg("profile") = py::none(), "The line `courier plan --json` prints");
  m.def(
      "plan",
      [planned](const py::object& source, std::optional<std::string> scheduler,
                const py::object& profile) {
        return to_python(to_json_value(planned(source, scheduler, profile)));
      },
      py::arg("source"), py::arg("scheduler") = py::none(), py::arg("profile") = py::none(),
      "As `courier plan --json`: a dict; profile: a Profile or a profile file");

  m.def(
      "_resolved",
      [](const py::object& source, std::optional<std::string> scheduler,
         std::optional<std::uint64_t> seed, std::optional<std::string> planner) {
        return describe(opened(source, overrides_of(scheduler, seed, planner)));
      },
      py::arg("source"), py::arg("scheduler") = py::none(), py::arg("seed") = py::none(),
      py::arg("planner") = py::none(),
      "What the scenario resolves to, as `courier run --resolved` prints it (for tests)");
  m.def(
      "cli",
      [](const py::args& args) {
        std::vector<std::string> a;
        for (const py::handle arg : args) a.push_back(py::str(arg));
        const CliResult r = call_cli(a);
        return py::make_tuple(r.status, r.out, r.err);
      },
      "courier ARGS...: (exit status, stdout, stderr), in-process");
  m.def(
      "_cli_checked",
      [](const std::vector<std::string>& args) {
        const CliResult r = call_cli(args);
        raise_for_status(r);
        return r.out;
      },
      py::arg("args"));
  m.def("register_scheduler", &register_python_scheduler, py::arg("name"), py::arg("function"),
        py::kw_only(), py::arg("help") = "a scheduler written in Python",
        py::arg("decide") = py::none(), py::arg("replace") = false, py::arg("baseline") = false,
        py::arg("plans_until_complete") = false, py::arg("departs_after_arrival") = false,
        py::arg("plans_everything_first") = false, py::arg("improved_profile") = false);
  m.def(
      "sched1",
      [](const PathProfile& profile, const std::vector<double>& legs) {
        try {
          std::vector<double> deliberation;
          if (legs.empty()) return deliberation;  // nothing open: nothing to decide
          for (const scheduling::LegPlan& leg : scheduling::sched1(profile, legs).legs)
            deliberation.push_back(leg.deliberation);
          return deliberation;
        } catch (const std::invalid_argument& e) {
          throw InputError("sched1", 0, 0, e.what());
        }
      },
      py::arg("profile"), py::arg("legs"));
  m.def("_command_options", &command_options, py::arg("command"));
  m.def("schedulers", [] {
    py::list rows;
    for (const scheduling::SchedulerTraits& t : scheduling::schedulers()) {
      py::dict row;
      row["name"] = std::string(t.name);
      row["help"] = std::string(t.help);
      row["baseline"] = t.baseline;
      row["plans_until_complete"] = t.plans_until_complete;
      row["departs_after_arrival"] = t.departs_after_arrival;
      row["plans_everything_first"] = t.plans_everything_first;
      row["needs_tour_profile"] = t.needs_tour_profile;
      rows.append(row);
    }
    return rows;
  });
  m.def(
      "planners", [] { return path_planner_list(); }, "The path planners' names");

  // Python callables held by registered schedulers are dropped while the
  // interpreter still runs.
  py::module_::import("atexit").attr("register")(
      py::cpp_function([] { forget_python_callables(); }));
}
