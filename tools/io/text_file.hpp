// The one way the tool reads and writes files.
//
// read_text_file: the whole of a user's file, or an InputError naming it.
// Devices and directories are refused, and reads are capped, so a mistaken
// /dev/zero or a huge file can never read forever or exhaust memory.
// write_file_atomically: a temporary file beside the target, then a rename,
// so an interrupted run never leaves a half-written file that looks whole.
// FileReadLog: the files read while it is alive, each with a digest of its
// bytes (what a batch job's fingerprint names, tools/experiments/batch.hpp).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace courier {

// Caps per kind of file: none valid comes near them.
inline constexpr std::size_t kMaxYamlBytes = std::size_t{1} << 24;     // 16 MiB
inline constexpr std::size_t kMaxMapBytes = std::size_t{1} << 27;      // 128 MiB: 2^26 cells
inline constexpr std::size_t kMaxTsplibBytes = std::size_t{1} << 27;   // 128 MiB
inline constexpr std::size_t kMaxJournalBytes = std::size_t{1} << 32;  // batch journals, shards

// `what` names the kind in messages ("map file", "YAML file"). Throws
// InputError (kind file) when the file is missing, a directory or a device,
// cannot be read, or has more than `max_bytes` bytes.
std::string read_text_file(const std::string& path, std::string_view what, std::size_t max_bytes);

// While one is alive, every file read_text_file reads on this thread is
// listed in it, in the order read, with FileCache::hash of its bytes (only
// then are the bytes hashed). Logs nest: every live log of the thread lists
// the read.
class FileReadLog {
 public:
  struct Read {
    std::string path;  // as read_text_file was given it
    std::string what;  // its `what`: "YAML file", "map file", ...
    std::string digest;
  };
  FileReadLog();
  ~FileReadLog();
  FileReadLog(const FileReadLog&) = delete;
  FileReadLog& operator=(const FileReadLog&) = delete;

  const std::vector<Read>& reads() const { return reads_; }

  // Lists a read in every live log of this thread (read_text_file does).
  static void record(const std::string& path, std::string_view what, std::string_view bytes);

 private:
  FileReadLog* outer_;
  std::vector<Read> reads_;
};

// Throws InputError naming `path` when it cannot be written.
void write_file_atomically(const std::string& path, const std::string& content);

// Checks, before any work, that `option`'s output could be written: a file
// whose folder exists and is writable and which is not itself a folder, or
// (folder = true) a folder that exists or can be created. Throws InputError
// (kind usage) naming the option, the path and what is wrong.
void check_output_path(const std::string& path, std::string_view option, bool folder = false);

}  // namespace courier
