// One function per subcommand, each registering itself on the application.
// The callbacks throw InputError for bad input; courier_main maps it to 2.
#pragma once

#include <CLI/CLI.hpp>
#include <iosfwd>
#include <stdexcept>
#include <string>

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
      "POSITIVE");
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

}  // namespace courier
