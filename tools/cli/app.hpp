// The `courier` command line: subcommands run, plan, step, path, tour.
//
// courier_main is the whole program minus the process: it parses arguments,
// runs one subcommand and returns the exit status (0 success, 2 bad input or
// usage of any kind, 1 internal failure), writing to the given streams, so
// tests can drive it in-process.
#pragma once

#include <string>
#include <string_view>

#include <iosfwd>
#include <string>
#include <vector>

namespace courier {

int courier_main(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

// A message as the CLI prints it: on one line, newlines and other control
// characters escaped (\n, \xNN), trailing blanks dropped.
std::string one_line(std::string_view text);

}  // namespace courier
