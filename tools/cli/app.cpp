#include "tools/cli/app.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <exception>
#include <numeric>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "sim/input_error.hpp"
#include "tools/cli/commands.hpp"
#include "tools/cli/version.hpp"
#include "tools/io/log.hpp"

namespace courier {

// Messages are one line on stderr: newlines and other control characters
// (from a YAML scalar quoted in a message, say) are written as \n, \xNN.
std::string one_line(std::string_view text) {
  constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (byte < 32 || byte == 127) {
      out += std::string("\\x") + kHex[byte >> 4] + kHex[byte & 15];
    } else {
      out += c;
    }
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

namespace {

// CLI11 2.1 reads unsigned options with strtoull, which turns "-1" into
// 2^64 - 1 and 2^70 into 2^64 - 1 silently: every unsigned option of every
// subcommand refuses a sign and an overflow. Those are the options whose
// help token is "N" (commands.hpp), or CLI11's own UINT where none was set.
void refuse_negative_unsigned(CLI::App& app) {
  const CLI::Validator unsigned_only(
      [](std::string& value) {
        if (value.empty() || value.find('-') != std::string::npos)
          return "expected a non-negative integer, got '" + value + "'";
        errno = 0;
        char* end = nullptr;
        std::strtoull(value.c_str(), &end, 0);
        if (errno == ERANGE) return "expected an integer below 2^64, got '" + value + "'";
        return std::string();
      },
      "");
  for (CLI::App* sub : app.get_subcommands({}))
    for (CLI::Option* option : sub->get_options())
      if (option->get_type_name() == "N" || option->get_type_name() == "UINT")
        option->check(unsigned_only);
}

// Levenshtein distance: insertions, deletions and substitutions.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// " (did you mean 'NAME'?)" for the known name `word` was meant to be: the
// one it begins (an abbreviation: --sched for --scheduler), else the nearest
// when it is near enough to be a typo (a third of its letters, at least 2);
// "" when none is.
std::string suggestion(std::string_view word, const std::vector<std::string>& names) {
  std::vector<const std::string*> extended;
  const std::size_t letters = word.size() - std::min(word.find_first_not_of('-'), word.size());
  if (letters >= 2)
    for (const std::string& name : names)
      if (name.size() > word.size() && name.compare(0, word.size(), word) == 0)
        extended.push_back(&name);
  if (extended.size() == 1) return " (did you mean '" + *extended.front() + "'?)";
  if (extended.size() > 1) {
    std::string list;
    for (const std::string* name : extended) list += (list.empty() ? "'" : ", '") + *name + "'";
    return " (did you mean one of " + list + "?)";
  }
  const std::string* best = nullptr;
  std::size_t best_distance = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const std::string& name : names)
    if (const std::size_t d = edit_distance(word, name); d < best_distance)
      best = &name, best_distance = d;
  return best ? " (did you mean '" + *best + "'?)" : std::string();
}

std::vector<std::string> option_names(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::Option* option : app.get_options()) {
    for (const std::string& n : option->get_lnames()) names.push_back("--" + n);
    for (const std::string& n : option->get_snames()) names.push_back("-" + n);
  }
  return names;
}

// The usage error as one line naming the option or argument at fault, with
// the nearest known subcommand or option when the word looks mistyped.
std::string usage_message(const CLI::App& app, const CLI::ParseError& e) {
  const std::vector<CLI::App*> chosen = app.get_subcommands();
  if (chosen.empty() && !app.remaining().empty()) {
    std::vector<std::string> names;
    for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
    const std::string word = app.remaining().front();
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    if (word.rfind('-', 0) == 0) {
      const std::string name = word.substr(0, word.find('='));
      return one_line("unknown option '" + name + "'" + suggestion(name, option_names(app)) +
                      " before the subcommand (one of: " + list + ")");
    }
    return one_line("unknown subcommand '" + word + "'" + suggestion(word, names) +
                    " (expected one of: " + list + ")");
  }
  if (dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr) {
    // What is left over: unknown options (of the subcommand or the app), or
    // positional words nothing takes.
    const CLI::App& where = chosen.empty() ? app : *chosen.front();
    std::vector<std::string> left = app.remaining();
    if (left.empty()) left = where.remaining();
    std::vector<std::string> known = option_names(where);
    if (&where != &app)
      for (const std::string& n : option_names(app)) known.push_back(n);
    std::string message;
    bool after_option = false;  // a word after an unknown option is taken as its value
    for (const std::string& word : left) {
      const std::string name = word.substr(0, word.find('='));
      const bool option = name.size() > 1 && name.front() == '-';
      if (!option && after_option) continue;
      after_option = option;
      if (!message.empty()) message += "; ";
      message += option ? "unknown option '" + name + "'" +
                              (&where != &app ? " for '" + where.get_name() + "'" : "") +
                              suggestion(name, known)
                        : "unexpected argument '" + word + "'";
    }
    if (!message.empty()) return one_line(message);
  }
  return one_line(e.what());
}

// What `courier` alone prints on stderr: every subcommand with the first
// clause of its description (up to a ':' or ';').
std::string subcommand_list(const CLI::App& app) {
  std::string out = "courier: a subcommand is required, one of:\n";
  for (const CLI::App* sub : app.get_subcommands({})) {
    std::string summary = sub->get_description();
    summary = summary.substr(0, std::min(summary.find(": "), summary.find("; ")));
    out += "  " + sub->get_name() +
           std::string(12 - std::min<std::size_t>(sub->get_name().size(), 11), ' ') +
           one_line(summary) + '\n';
  }
  return out + "(courier SUBCOMMAND --help shows its options; courier --help the common ones)\n";
}

// --log-level, or else COURIER_LOG_LEVEL: one of the log's level names.
CLI::Validator log_level_name() {
  return CLI::Validator(
      [](std::string& text) {
        if (parse_log_level(text)) return std::string();
        return "unknown log level '" + text + "' (expected one of: " + std::string(kLogLevelNames) +
               "; from --log-level or COURIER_LOG_LEVEL)";
      },
      "");
}

// The log goes to the app's stderr while it runs, and back to its default after.
struct LogScope {
  explicit LogScope(std::ostream& err) { configure_log(LogLevel::warn, err); }
  ~LogScope() { reset_log(); }
  LogScope(const LogScope&) = delete;
  LogScope& operator=(const LogScope&) = delete;
};

}  // namespace

int courier_main(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CLI::App app{
      "courier: a simulator of Boddy & Dean's robot courier -- anytime path planning and tour\n"
      "improvement under deliberation scheduling, replayed in a discrete-event kernel.",
      "courier"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("courier ") + kCourierVersion);
  // Every option's help shows its default; app options (--log-level) may
  // also follow the subcommand.
  app.option_defaults()->always_capture_default();
  app.fallthrough();
  const LogScope log_scope(err);
  std::string log_level = "warn";
  app.add_option("--log-level", log_level,
                 std::string("Diagnostics on stderr at this level and above: ") +
                     std::string(kLogLevelNames) +
                     " (debug: every kernel event of run; warn: doubtful input). Also read from "
                     "the environment variable COURIER_LOG_LEVEL")
      ->envname("COURIER_LOG_LEVEL")
      ->type_name("LEVEL")
      ->check(log_level_name());
  // After parsing, before the subcommand runs.
  app.parse_complete_callback(
      [&] { configure_log(parse_log_level(log_level).value_or(LogLevel::warn), err); });
  const Streams io{out, err};
  add_run_command(app, io);
  add_path_command(app, io);
  add_plan_command(app, io);
  add_tour_command(app, io);
  add_calibrate_command(app, io);
  add_compare_command(app, io);
  add_step_command(app, io);
  add_view_command(app, io);
  add_world_command(app, io);
  add_schedulers_command(app, io);

  refuse_negative_unsigned(app);

  std::vector<std::string> reversed(args.rbegin(), args.rend() - (args.empty() ? 0 : 1));
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" with exit code 0; everything else is usage: 2,
    // one line (not CLI11's two: the message, then "Run with --help ...").
    if (e.get_exit_code() == 0) return app.exit(e, out, err);
    if (dynamic_cast<const CLI::RequiredError*>(&e) != nullptr && app.get_subcommands().empty() &&
        app.remaining().empty()) {
      err << subcommand_list(app);
      return 2;
    }
    err << "courier: " << usage_message(app, e) << " (see --help)\n";
    return 2;
  } catch (const InputError& e) {
    err << "courier: " << one_line(e.what()) << '\n';
    return 2;
  } catch (const std::exception& e) {
    err << "courier: internal error: " << one_line(e.what()) << '\n';
    return 1;
  }
  return 0;
}

}  // namespace courier
