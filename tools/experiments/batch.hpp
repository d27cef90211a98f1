// A batch: `count` independent units of work (the worlds of a calibration,
// the trials of a comparison), each a pure function of its index that returns
// a one-line text record. What `calibrate` and `compare` share:
//
// - Every core: units run on worker threads, records come back in index
//   order, so the result of a seed is the same for any thread count.
// - Shards: `--shard i/N` computes the i-th of N contiguous index ranges and
//   writes a shard file; merging the N files gives exactly the records of a
//   single-machine run (same records, same order, so the same bytes after).
// - Resume: with a journal file, each finished record is appended (and
//   flushed) as it completes; a rerun with the same job reads them back and
//   computes only the rest, so an interrupted run loses nothing and redoes
//   nothing. A journal or shard file names its job (the fingerprint: the
//   options that determine the records, a digest of every input file and the
//   program's version), and is refused for any other job with the fields
//   that differ named (the map file that changed, the trials, ...).
// - Progress: a bar on stderr, redrawn as units finish.
//
// Records must be deterministic text without newlines or tabs; numbers should
// be printed so they read back exactly (fmt's "{}" does).
#pragma once

#include <cstddef>
#include <functional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "tools/scenario/scenario.hpp"

namespace courier {

// A fingerprint is one line: the job's kind and format ("compare v4"), then
// space-separated `key=value` fields: the options its records depend on, one
// `role:path=digest` per input file (ScenarioInput) and `courier=VERSION`.
// Keys and values are escaped (a space, '=', '%' and control characters as
// %XX) so that the line splits back into its fields.
std::string fingerprint_field(std::string_view key, std::string_view value);
// " role:path=digest" for each input, in order.
std::string input_fields(const std::vector<ScenarioInput>& inputs);
// Why a file's fingerprint `written` is not `current`, for a message: the
// fields that differ ("the map file maps/room.map has changed; trials 10 in
// the file, 20 now"), or that the file was written in another format or by
// an older courier (a fingerprint without `courier=`, when `current` has one).
std::string fingerprint_difference(const std::string& written, const std::string& current);

struct Shard {
  std::size_t index = 0;  // 0-based
  std::size_t count = 1;
};

// "i/N" with 1 <= i <= N; throws std::invalid_argument otherwise.
Shard parse_shard(const std::string& text);

// The unit indices [first, last) of shard s of a batch of `count` units.
struct UnitRange {
  std::size_t first = 0;
  std::size_t last = 0;
};
UnitRange shard_range(std::size_t count, Shard s);

struct BatchOptions {
  unsigned threads = 0;              // 0: every core
  Shard shard;                       // the part to compute
  std::string fingerprint;           // the job, one line
  std::string journal;               // resumable journal file; empty: none
  std::ostream* progress = nullptr;  // progress bar here (stderr), or none
  std::string unit_name = "units";
};

// Runs the units of the shard's range that the journal does not hold yet and
// returns the records of the whole range, in index order. A unit's exception
// stops the batch: the workers are joined (units in flight finish and are
// journaled, so the journal holds every unit before the failed one, as
// complete lines, and a rerun resumes from it) and the first exception is
// rethrown here, in the caller's thread, as thrown (an InputError stays one:
// the CLI's status 2; anything else is an internal failure, status 1; a
// non-std::exception becomes a std::runtime_error naming the unit).
// Throws InputError for a journal of another job (naming what differs,
// fingerprint_difference) or one that cannot be written.
std::vector<std::string> run_batch(std::size_t count,
                                   const std::function<std::string(std::size_t)>& unit,
                                   const BatchOptions& options);

// The text of a finished shard file (what `--shard` writes).
std::string shard_file_text(const std::string& fingerprint, std::size_t count, Shard shard,
                            const std::vector<std::string>& records);

// Reads shard files and returns all `count` records in index order. Throws
// InputError naming the file and line for a shard of another job (and what
// differs, fingerprint_difference), an overlap,
// a gap, or a malformed line.
std::vector<std::string> merge_shards(const std::vector<std::string>& files,
                                      const std::string& fingerprint, std::size_t count);

// Removes a finished run's journal (no error if it is absent).
void remove_journal(const std::string& journal);

// Records of numbers: space-separated, each in the shortest form that reads
// back exactly. parse_numbers throws std::invalid_argument for anything else.
std::string format_numbers(const std::vector<double>& values);
std::vector<double> parse_numbers(const std::string& record);

}  // namespace courier
