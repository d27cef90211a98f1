// courier-examples: the courier command line with the worked examples
// registered (the "steepest" scheduler, the "weighted-astar" planner). A
// researcher's own front end looks like this: register, then courier_main.
#include <iostream>
#include <string>
#include <vector>

#include "tools/cli/app.hpp"
#include "tools/examples/register_examples.hpp"

int main(int argc, char** argv) {
  courier::examples::register_examples();
  const std::vector<std::string> args(argv, argv + argc);
  return courier::courier_main(args, std::cout, std::cerr);
}
