// Scratch files for tests: a fresh directory of the test's own (mkdtemp under
// the temporary directory, $TMPDIR or /tmp), removed with everything in it,
// and checked writes. No test writes to a fixed name outside its own
// directory, so runs in parallel, by other users or left over from a crash
// never meet.
#pragma once

#include <stdlib.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace courier::testing {

// Writes `text` to `path` whole, or throws naming the path.
inline void write_file(const std::filesystem::path& path, std::string_view text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) throw std::runtime_error("cannot write the scratch file " + path.string());
}

// Appends `text` to `path`, or throws naming the path.
inline void append_file(const std::filesystem::path& path, std::string_view text) {
  std::ofstream out(path, std::ios::binary | std::ios::app);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) throw std::runtime_error("cannot append to the scratch file " + path.string());
}

class ScratchDir {
 public:
  explicit ScratchDir(std::string_view prefix = "courier_test") {
    std::string pattern =
        (std::filesystem::temp_directory_path() / (std::string(prefix) + "_XXXXXX")).string();
    if (::mkdtemp(pattern.data()) == nullptr)
      throw std::runtime_error("mkdtemp " + pattern + ": " + std::strerror(errno));
    path_ = pattern;
  }
  ~ScratchDir() {
    std::error_code ec;
    // Tests chmod files and folders to 000: give them back first.
    for (const auto& e : std::filesystem::recursive_directory_iterator(path_, ec))
      std::filesystem::permissions(e.path(), std::filesystem::perms::owner_all,
                                   std::filesystem::perm_options::add, ec);
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::string str() const { return path_.string(); }
  std::filesystem::path file(std::string_view name) const { return path_ / name; }
  // Writes path()/name (checked) and returns its path.
  std::filesystem::path write(std::string_view name, std::string_view text) const {
    write_file(file(name), text);
    return file(name);
  }

 private:
  std::filesystem::path path_;
};

}  // namespace courier::testing
