// The Python module `courier`: scenarios, runs, plans, comparisons and
// calibrations from Python, with results as Python objects and NumPy arrays,
// and schedulers written in Python. docs/contracts.md ("Python") is the
// contract; tools/python/README.md shows it in use.
//
//   run(source, scheduler=None, seed=None, planner=None) -> dict   as `courier run --json`
//   plan(source, scheduler=None, profile=None) -> dict             as `courier plan --json`
//   run_json / plan_json                                           the CLI's line itself
//   simulate(source, ...) -> Run     legs, predicted and simulated times, the trace as arrays
//   compare(*scenarios, **options), calibrate(**options)           the CLI's options
//   register_scheduler(name, function, ...)                         a scheduler in Python
//   Profile, Scenario, load_scenario, schedulers(), planners(), cli(*args)
//
// A source is a scenario file (str or os.PathLike), a dict in the YAML
// schema, or a Scenario. Bad input raises courier.InputError (a ValueError)
// whose message is the CLI's one line (file:line:column: what), without the
// "courier: " prefix; the CLI's internal failures raise RuntimeError.
// Everything long runs with the GIL released; Python schedulers take it
// back while they decide, so compare runs them from its worker threads.
#include <pybind11/eval.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "scheduling/allotment.hpp"
#include "scheduling/sampled_profile.hpp"
#include "scheduling/scheduler.hpp"
#include "sim/input_error.hpp"
#include "sim/path_planner.hpp"
#include "tools/cli/app.hpp"
#include "tools/experiments/auto_profile.hpp"
#include "tools/experiments/opened_scenario.hpp"
#include "tools/io/json.hpp"
#include "tools/runs/planning.hpp"
#include "tools/runs/prepared_run.hpp"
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

// Sets courier.InputError(message) with its kind, file, line and column.
void set_input_error(const std::string& message, const char* kind, const std::string& file,
                     int line, int column) {
  py::object error = py::reinterpret_borrow<py::object>(input_error_type)(message);
  error.attr("kind") = kind;
  error.attr("file") = file;
  error.attr("line") = line;
  error.attr("column") = column;
  PyErr_SetObject(input_error_type, error.ptr());
}

[[noreturn]] void raise_input_error(const std::string& message, const char* kind,
                                    const std::string& file, int line, int column) {
  set_input_error(message, kind, file, line, column);
  throw py::error_already_set();
}

Json to_json_value(const std::string& text) { return Json::parse(text); }

py::object to_python(const Json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

// ---------------------------------------------------------------- sources

// The scenario as parsed, not opened yet (a Scenario object as it is): what
// load_scenario returns, opened by the functions that plan or run it.
Scenario parsed_scenario(const py::handle& source) {
  if (py::isinstance<Scenario>(source)) return source.cast<Scenario>();
  if (py::isinstance<py::dict>(source)) {
    // JSON is YAML: the dict goes through the same strict reader as files;
    // its messages name the key path, not this text's lines (kDictSource).
    const std::string text = py::module_::import("json")
                                 .attr("dumps")(source, py::arg("indent") = 1)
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

py::array_t<double> breakpoint_array(const PathProfile& p) {
  const auto& points = p.breakpoints();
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
  double predicted_completion = 0, simulated_completion = 0;
  py::dict legs, trace;
  std::vector<std::string> violations;
};

// NumPy columns walked from a record's field tables (sim/record_field.hpp),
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

  template <class T>
  static py::array_t<T> numbers(const std::vector<FieldValue>& values, T missing) {
    py::array_t<T> a(static_cast<py::ssize_t>(values.size()));
    auto m = a.template mutable_unchecked<1>();
    for (std::size_t i = 0; i < values.size(); ++i) {
      const T* v = std::get_if<T>(&values[i]);
      m(static_cast<py::ssize_t>(i)) = v != nullptr ? *v : missing;
    }
    return a;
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
    return py::module_::import("numpy").attr("array")(texts);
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

// Keyword options as the CLI's: trials=20 -> --trials 20, no_progress=True
// -> --no-progress, schedulers=["none", "pr1"] -> --schedulers none,pr1,
// merge=[a, b] -> --merge a b; None and False are left out.
std::vector<std::string> cli_options(const py::kwargs& options) {
  std::vector<std::string> args;
  for (const auto& [key, value] : options) {
    std::string name = "--" + py::str(key).cast<std::string>();
    for (char& c : name)
      if (c == '_') c = '-';
    if (value.is_none()) continue;
    if (py::isinstance<py::bool_>(value)) {
      if (value.cast<bool>()) args.push_back(name);
      continue;
    }
    if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
      std::vector<std::string> items;
      for (const py::handle item : value) items.push_back(py::str(item));
      if (name == "--schedulers") {
        std::string joined;
        for (const std::string& item : items) joined += (joined.empty() ? "" : ",") + item;
        args.insert(args.end(), {name, joined});
      } else {
        args.push_back(name);
        args.insert(args.end(), items.begin(), items.end());
      }
      continue;
    }
    args.insert(args.end(), {name, py::str(value).cast<std::string>()});
  }
  return args;
}

// ---------------------------------------------------------------- Python schedulers

// A Python callable held by C++ (a registered scheduler's implementation):
// dropped with the GIL while the interpreter lives, and at its exit (see the
// atexit hook below), never touched after it.
struct PythonCallable {
  py::object function;
};

std::mutex python_callables_mutex;
std::vector<std::shared_ptr<PythonCallable>>& python_callables() {
  static auto* held = new std::vector<std::shared_ptr<PythonCallable>>();  // never destroyed
  return *held;
}

void forget_python_callables() {
  const std::lock_guard lock(python_callables_mutex);
  for (const auto& c : python_callables()) c->function = py::object();
}

void register_python_scheduler(const std::string& name, py::function function,
                               const std::string& help, bool baseline, bool plans_until_complete,
                               bool departs_after_arrival, bool plans_everything_first,
                               bool improved_profile) {
  auto callable = std::make_shared<PythonCallable>(PythonCallable{std::move(function)});
  scheduling::SchedulerTraits row;
  row.name = name;
  row.help = help;
  row.baseline = baseline;
  row.plans_until_complete = plans_until_complete;
  row.departs_after_arrival = departs_after_arrival;
  row.plans_everything_first = plans_everything_first;
  row.profile = improved_profile ? scheduling::ProfileVariant::improved_order
                                 : scheduling::ProfileVariant::given_order;
  row.make = [callable, name](const PathProfile& profile, std::span<const double> legs,
                              const std::optional<scheduling::TourProfile>&) {
    std::vector<double> deliberation;
    {
      const py::gil_scoped_acquire locked;
      if (!callable->function)
        throw std::invalid_argument("python scheduler " + name + ": the interpreter has exited");
      try {
        py::array_t<double> distances(static_cast<py::ssize_t>(legs.size()), legs.data());
        const py::object result = callable->function(profile, distances);
        deliberation = result.cast<std::vector<double>>();
      } catch (py::error_already_set& e) {
        const std::string type = py::str(e.type().attr("__name__"));
        throw std::invalid_argument("python scheduler " + name + ": " + type + ": " +
                                    one_line(py::str(e.value()).cast<std::string>()));
      } catch (const py::cast_error&) {
        throw std::invalid_argument("python scheduler " + name +
                                    ": expected a sequence of deliberation seconds, one per leg");
      }
    }
    return scheduling::allotted_schedule(profile, legs, deliberation);
  };
  try {
    scheduling::register_scheduler(row);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(e.what());
  }
  const std::lock_guard lock(python_callables_mutex);
  python_callables().push_back(std::move(callable));
}

}  // namespace
}  // namespace courier

PYBIND11_MODULE(courier, m) {
  using namespace courier;
  m.doc() =
      "courier: Boddy & Dean's robot courier -- scenarios, runs, plans, comparisons, "
      "calibrations and schedulers from Python (docs/contracts.md, tools/python/README.md)";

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
          "The path profile (None: the calibrated default)");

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
      .def_readonly("violations", &Run::violations);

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
  m.def(
      "_options", [](const py::kwargs& options) { return cli_options(options); },
      "Keyword options as the CLI's arguments");

  m.def("register_scheduler", &register_python_scheduler, py::arg("name"), py::arg("function"),
        py::arg("help") = "a scheduler written in Python", py::arg("baseline") = false,
        py::arg("plans_until_complete") = false, py::arg("departs_after_arrival") = false,
        py::arg("plans_everything_first") = false, py::arg("improved_profile") = false,
        "Register function(profile, legs) -> deliberation seconds per leg as a scheduler "
        "usable everywhere (run, plan, compare) under `name`");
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

  // compare and calibrate: the CLI's own commands, results read back.
  py::exec(R"PY(
import csv as _csv, os as _os, tempfile as _tempfile

def compare(*scenarios, **options):
    """courier compare SCENARIOS... with the CLI's options as keywords
    (trials=20, seed=1, schedulers=["pr1", "mine"], expansion_cost=0.9,
    threads=2, csv=FILE, plots=DIR, ...). Returns a dict: 'report' (what the
    CLI prints), 'csv' (the --csv text, byte for byte), 'schedulers' (labels in
    order) and 'trials' ({label: {'predicted': array, 'simulated': array,
    'seed': array}})."""
    import numpy
    with _tempfile.TemporaryDirectory() as scratch:
        csv_file = options.pop("csv", None) or _os.path.join(scratch, "compare.csv")
        options.setdefault("no_progress", "progress" not in options)
        args = ["compare", *map(_os.fspath, scenarios), *_options(csv=csv_file, **options)]
        report = _cli_checked(args)
        with open(csv_file, newline="") as f:
            text = f.read()
    rows = list(_csv.DictReader(text.splitlines()))
    labels = list(dict.fromkeys(r["scheduler"] for r in rows))
    trials = {}
    for label in labels:
        mine = [r for r in rows if r["scheduler"] == label]
        trials[label] = {
            "predicted": numpy.array([float(r["predicted"]) for r in mine]),
            "simulated": numpy.array([float(r["simulated"]) for r in mine]),
            "seed": numpy.array([int(r["seed"]) for r in mine], dtype=numpy.uint64),
        }
    return {"report": report, "csv": text, "schedulers": labels, "trials": trials}

def calibrate(**options):
    """courier calibrate with the CLI's options as keywords (legs=2400,
    tour_trials=300, seed=1, out=FILE, plots=DIR, threads=2, ...). Returns a
    dict: 'report' (what the CLI prints), 'profile_yaml' (the --out text, byte
    for byte) and 'profile' (its path profile, a Profile)."""
    with _tempfile.TemporaryDirectory() as scratch:
        out = options.pop("out", None) or _os.path.join(scratch, "profile.yaml")
        options.setdefault("no_progress", "progress" not in options)
        report = _cli_checked(["calibrate", *_options(out=out, **options)])
        with open(out) as f:
            text = f.read()
        profile = Profile.load(out)
    return {"report": report, "profile_yaml": text, "profile": profile}
)PY",
           m.attr("__dict__"));
}
