#include <iostream>
#include <string>
#include <vector>

#include "tools/cli/app.hpp"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv, argv + argc);
  return courier::courier_main(args, std::cout, std::cerr);
}
