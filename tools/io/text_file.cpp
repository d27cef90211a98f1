#include "tools/io/text_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "sim/input_error.hpp"
#include "tools/io/file_cache.hpp"

namespace courier {
namespace {

thread_local FileReadLog* innermost_log = nullptr;

}  // namespace

FileReadLog::FileReadLog() : outer_(innermost_log) { innermost_log = this; }

FileReadLog::~FileReadLog() { innermost_log = outer_; }

void FileReadLog::record(const std::string& path, std::string_view what, std::string_view bytes) {
  if (innermost_log == nullptr) return;
  const std::string digest = FileCache::hash(bytes);
  for (FileReadLog* log = innermost_log; log != nullptr; log = log->outer_)
    log->reads_.push_back({path, std::string(what), digest});
}

std::string read_text_file(const std::string& path, std::string_view what, std::size_t max_bytes) {
  namespace fs = std::filesystem;
  const std::string kind(what);
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (status.type() == fs::file_type::not_found)
    throw InputError(path, 0, 0, "no such " + kind, InputError::Kind::file);
  if (ec)
    throw InputError(path, 0, 0, "cannot open " + kind + ": " + ec.message(),
                     InputError::Kind::file);
  if (fs::is_directory(status))
    throw InputError(path, 0, 0, "is a directory, expected a " + kind, InputError::Kind::file);
  if (fs::is_character_file(status) || fs::is_block_file(status))
    throw InputError(path, 0, 0, "is a device, expected a " + kind, InputError::Kind::file);
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > max_bytes)
    throw InputError(path, 0, 0,
                     "file has " + std::to_string(size) + " bytes, more than any valid " + kind +
                         " (limit " + std::to_string(max_bytes) + ")",
                     InputError::Kind::file);
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(path, 0, 0, "cannot open " + kind + " for reading: " + std::strerror(errno),
                     InputError::Kind::file);
  // Capped while reading too: a pipe has no size to check above.
  std::string text;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes)
      throw InputError(path, 0, 0,
                       kind + " exceeds the limit of " + std::to_string(max_bytes) + " bytes",
                       InputError::Kind::file);
  }
  if (in.bad()) throw InputError(path, 0, 0, "cannot read " + kind, InputError::Kind::file);
  FileReadLog::record(path, what, text);
  return text;
}

void write_file_atomically(const std::string& path, const std::string& content) {
  const std::string temp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out)
      throw InputError(path, 0, 0, "cannot write file: " + std::string(std::strerror(errno)),
                       InputError::Kind::file);
    out << content;
    out.flush();
    if (!out) {
      std::remove(temp.c_str());
      throw InputError(path, 0, 0, "cannot write file (disk full?)", InputError::Kind::file);
    }
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    std::remove(temp.c_str());
    throw InputError(path, 0, 0, "cannot write file: " + ec.message(), InputError::Kind::file);
  }
}

void check_output_path(const std::string& path, std::string_view option, bool folder) {
  namespace fs = std::filesystem;
  const std::string name(option);
  auto refuse = [&](const std::string& why) {
    throw InputError(name + " " + path, 0, 0, "cannot write here: " + why, InputError::Kind::usage);
  };
  if (path.empty()) refuse("the path is empty");
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (folder) {
    if (fs::exists(status)) {
      if (!fs::is_directory(status)) refuse("it exists and is not a folder");
      if (::access(path.c_str(), W_OK | X_OK) != 0) refuse("the folder is not writable");
      return;
    }
    // Created with its parents: the nearest folder that exists must be writable.
    fs::path existing = fs::absolute(fs::path(path), ec).parent_path();
    while (!existing.empty() && !fs::exists(existing, ec)) existing = existing.parent_path();
    if (!fs::is_directory(existing, ec)) refuse("'" + existing.string() + "' is not a folder");
    if (::access(existing.c_str(), W_OK | X_OK) != 0)
      refuse("the folder '" + existing.string() + "' is not writable");
    return;
  }
  if (fs::is_directory(status)) refuse("it is a folder, expected a file name");
  const fs::path parent = fs::path(path).parent_path();
  const std::string dir = parent.empty() ? std::string(".") : parent.string();
  if (!fs::exists(dir, ec)) refuse("the folder '" + dir + "' does not exist");
  if (!fs::is_directory(dir, ec)) refuse("'" + dir + "' is not a folder");
  if (::access(dir.c_str(), W_OK | X_OK) != 0) refuse("the folder '" + dir + "' is not writable");
}

}  // namespace courier
