#include "tools/batch_flags.hpp"

#include <unistd.h>

#include <stdexcept>

#include "sim/input_error.hpp"

namespace courier {

void add_batch_flags(CLI::App& cmd, BatchFlags& f, const std::string& output_flag) {
  cmd.add_option("--threads", f.threads,
                 "Worker threads (default: every core); results do not depend on it")
      ->check(CLI::Range(1u, 1024u));
  cmd.add_option("--shard", f.shard,
                 "Compute only part i of N (i/N, 1 <= i <= N) and write it as a shard file to " +
                     output_flag + "; combine the N files with --merge");
  cmd.add_option("--merge", f.merge,
                 "Combine these shard files (same options, every shard) instead of computing: "
                 "the result equals a single-machine run")
      ->check(CLI::ExistingFile);
  cmd.add_flag("--progress", f.progress,
               "Progress bar on stderr (default: when stderr is a terminal)");
  cmd.add_flag("--no-progress", f.no_progress, "No progress bar");
}

BatchOptions batch_options(const BatchFlags& f, const std::string& fingerprint,
                           const std::string& output, std::ostream& err,
                           const std::string& unit_name) {
  BatchOptions o;
  o.threads = f.threads;
  o.fingerprint = fingerprint;
  o.unit_name = unit_name;
  if (!f.shard.empty()) {
    try {
      o.shard = parse_shard(f.shard);
    } catch (const std::invalid_argument& e) {
      throw InputError("--shard", 0, 0, e.what());
    }
    if (output.empty()) throw InputError("--shard", 0, 0, "a shard needs an output file to write");
    if (!f.merge.empty()) throw InputError("--shard", 0, 0, "use --shard or --merge, not both");
  }
  if (!output.empty()) o.journal = output + ".partial";
  const bool show = f.progress || (!f.no_progress && ::isatty(STDERR_FILENO));
  if (show) o.progress = &err;
  return o;
}

}  // namespace courier
