// What the CLI tests share: running `courier` in-process through
// courier_main (the binary's own entry point), and reading a file whole.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tools/cli/app.hpp"

namespace courier::testing {

struct Result {
  int status;
  std::string out;
  std::string err;
};

// `courier ARGS...`: its exit status and what it printed.
inline Result run_courier(std::vector<std::string> args) {
  args.insert(args.begin(), "courier");
  std::ostringstream out;
  std::ostringstream err;
  const int status = courier::courier_main(args, out, err);
  return {status, out.str(), err.str()};
}

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace courier::testing
