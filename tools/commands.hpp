// One function per subcommand, each registering itself on the application.
// The callbacks throw InputError for bad input; courier_main maps it to 2.
#pragma once

#include <CLI/CLI.hpp>
#include <iosfwd>

namespace courier {

struct Streams {
  std::ostream& out;
  std::ostream& err;
};

void add_run_command(CLI::App& app, Streams io);
void add_plan_command(CLI::App& app, Streams io);
void add_path_command(CLI::App& app, Streams io);
void add_tour_command(CLI::App& app, Streams io);
void add_calibrate_command(CLI::App& app, Streams io);
void add_compare_command(CLI::App& app, Streams io);
void add_step_command(CLI::App& app, Streams io);

}  // namespace courier
