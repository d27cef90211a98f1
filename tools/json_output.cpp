#include "tools/json_output.hpp"

#include <unistd.h>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "sim/input_error.hpp"

namespace courier {

void write_file_atomically(const std::string& path, const std::string& content) {
  const std::string temp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out)
      throw InputError(path, 0, 0, "cannot write file: " + std::string(std::strerror(errno)));
    out << content;
    out.flush();
    if (!out) {
      std::remove(temp.c_str());
      throw InputError(path, 0, 0, "cannot write file (disk full?)");
    }
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    std::remove(temp.c_str());
    throw InputError(path, 0, 0, "cannot write file: " + ec.message());
  }
}

}  // namespace courier
