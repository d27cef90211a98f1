// Built against the installed package: the scheduling layer used directly,
// then the whole command line as a library, given this program's arguments.
#include <iostream>
#include <string>
#include <vector>

#include "scheduling/path_profile.hpp"
#include "scheduling/sched1.hpp"
#include "tools/cli/app.hpp"

int main(int argc, char** argv) {
  // Sched-1 on the worked example of docs/model.md: completion at 26.
  namespace sch = courier::scheduling;
  const sch::PathProfile paper = sch::PathProfile::paper(1.0, 3.0, 0.5, 1.0);
  const std::vector<double> legs{10, 4, 7};
  std::cerr << "sched1 predicts " << sch::sched1(paper, legs).predicted_completion << '\n';
  const std::vector<std::string> args(argv, argv + argc);
  return courier::courier_main(args, std::cout, std::cerr);
}
