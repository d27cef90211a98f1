// A content-addressed cache of computed files (auto calibrations).
//
// An entry is named by a hash of its key text: everything the content depends
// on, written out in full. The entry records the key text and a checksum of
// its content; get() returns it only when both match, so an entry is never
// stale (another key is another file), and a corrupt, truncated or foreign
// one is rebuilt, never trusted. put() writes through a temporary file and a
// rename, so concurrent runs computing the same entry never see half of one.
// The folder is safe to delete at any time.
//
// Folder: $COURIER_CACHE_DIR, else $XDG_CACHE_HOME/courier, else
// $HOME/.cache/courier.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace courier {

class FileCache {
 public:
  explicit FileCache(std::filesystem::path folder) : folder_(std::move(folder)) {}
  static FileCache from_environment();

  const std::filesystem::path& folder() const { return folder_; }
  std::filesystem::path entry_path(std::string_view key) const;

  std::optional<std::string> get(std::string_view key) const;
  // Throws InputError naming the folder when it cannot be written.
  void put(std::string_view key, const std::string& content) const;

  // A 128-bit hash of `text`, as 32 hex digits (two FNV-1a 64 streams).
  static std::string hash(std::string_view text);

 private:
  std::filesystem::path folder_;
};

}  // namespace courier
