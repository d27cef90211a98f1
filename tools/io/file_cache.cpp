#include "tools/io/file_cache.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <system_error>

#include "sim/input_error.hpp"
#include "tools/io/text_file.hpp"

namespace courier {
namespace {

std::uint64_t fnv1a(std::string_view text, std::uint64_t h) {
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

std::string hex(std::uint64_t v) {
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(v));
  return buffer;
}

constexpr std::string_view kMagic = "# courier cache v1\n";

// The key on one line: newlines and backslashes escaped.
std::string one_line(std::string_view key) {
  std::string s;
  for (char c : key) {
    if (c == '\n')
      s += "\\n";
    else if (c == '\\')
      s += "\\\\";
    else
      s += c;
  }
  return s;
}

}  // namespace

std::string FileCache::hash(std::string_view text) {
  return hex(fnv1a(text, 1469598103934665603ULL)) + hex(fnv1a(text, 0x6c62272e07bb0142ULL));
}

FileCache FileCache::from_environment() {
  if (const char* dir = std::getenv("COURIER_CACHE_DIR"); dir != nullptr && *dir != '\0')
    return FileCache(dir);
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg != '\0')
    return FileCache(std::filesystem::path(xdg) / "courier");
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0')
    return FileCache(std::filesystem::path(home) / ".cache" / "courier");
  return FileCache(std::filesystem::temp_directory_path() / "courier-cache");
}

std::filesystem::path FileCache::entry_path(std::string_view key) const {
  return folder_ / (hash(key) + ".yaml");
}

std::optional<std::string> FileCache::get(std::string_view key) const {
  const std::filesystem::path path = entry_path(key);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
  std::string text;
  try {
    text = read_text_file(path.string(), "cache entry", kMaxYamlBytes);
  } catch (const InputError&) {
    return std::nullopt;
  }
  // Header: magic, "# key: ...", "# checksum: ...", then the content.
  const std::string key_line = "# key: " + one_line(key) + "\n";
  if (text.compare(0, kMagic.size(), kMagic) != 0) return std::nullopt;
  std::size_t at = kMagic.size();
  if (text.compare(at, key_line.size(), key_line) != 0) return std::nullopt;
  at += key_line.size();
  const std::string prefix = "# checksum: ";
  if (text.compare(at, prefix.size(), prefix) != 0) return std::nullopt;
  const std::size_t end = text.find('\n', at);
  if (end == std::string::npos) return std::nullopt;
  const std::string checksum = text.substr(at + prefix.size(), end - at - prefix.size());
  std::string content = text.substr(end + 1);
  if (checksum != hash(content)) return std::nullopt;
  return content;
}

void FileCache::put(std::string_view key, const std::string& content) const {
  std::error_code ec;
  std::filesystem::create_directories(folder_, ec);
  if (ec)
    throw InputError(folder_.string(), 0, 0, "cannot create the cache folder: " + ec.message(),
                     InputError::Kind::file);
  write_file_atomically(entry_path(key).string(), std::string(kMagic) + "# key: " + one_line(key) +
                                                      "\n# checksum: " + hash(content) + "\n" +
                                                      content);
}

}  // namespace courier
