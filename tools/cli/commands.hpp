// One function per subcommand, each registering itself on the application.
// The callbacks throw InputError for bad input; courier_main maps it to 2.
#pragma once

#include <CLI/CLI.hpp>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

#include "scheduling/scheduler.hpp"

namespace courier {

struct Streams {
  std::ostream& out;
  std::ostream& err;
};

// A finite number > 0, with a message that says so (CLI11's PositiveNumber
// prints the whole double range).
inline CLI::Validator positive_number() {
  return CLI::Validator(
      [](std::string& text) {
        try {
          std::size_t used = 0;
          const double v = std::stod(text, &used);
          if (used == text.size() && v > 0 && v < 1e300) return std::string();
        } catch (const std::exception&) {
        }
        return "expected a positive number, got '" + text + "'";
      },
      "");
}

// Value tokens in --help are words set with type_name ("--seed N", "--time
// T", "--csv FILE"), never CLI11's type names (UINT, FLOAT, TEXT); "N" is a
// whole number >= 0, which app.cpp checks (CLI11 would wrap "-1" around).
// Validators carry no description, which CLI11 would append to the token
// ("N:INT in [1 - 100]"): the help text gives the range.
template <class T>
CLI::Validator range_check(T low, T high) {
  CLI::Validator range = CLI::Range(low, high);
  range.description("");
  return range;
}

// One of `names`, its help token "{a,b,c}".
inline CLI::Validator one_of(const std::vector<std::string>& names) {
  CLI::Validator member = CLI::IsMember(names);
  member.description("");
  return member;
}
inline std::string choices(const std::vector<std::string>& names) {
  std::string out = "{";
  for (const std::string& n : names) out += (out.size() > 1 ? "," : "") + n;
  return out + "}";
}

// A name in the scheduler table (scheduling/scheduler.hpp).
inline CLI::Validator scheduler_name() {
  return CLI::Validator(
      [](std::string& text) {
        if (scheduling::find_scheduler(text) != nullptr) return std::string();
        return "unknown scheduler '" + text +
               "' (expected one of: " + scheduling::scheduler_list() + ")";
      },
      "");
}

void add_run_command(CLI::App& app, Streams io);
void add_plan_command(CLI::App& app, Streams io);
void add_path_command(CLI::App& app, Streams io);
void add_tour_command(CLI::App& app, Streams io);
void add_calibrate_command(CLI::App& app, Streams io);
void add_compare_command(CLI::App& app, Streams io);
void add_step_command(CLI::App& app, Streams io);
void add_view_command(CLI::App& app, Streams io);
void add_world_command(CLI::App& app, Streams io);
void add_schedulers_command(CLI::App& app, Streams io);

}  // namespace courier
