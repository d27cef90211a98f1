// The command-line flags of batch commands (calibrate, compare): threads,
// shards, merging and the progress bar. See tools/experiments/batch.hpp.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "tools/experiments/batch.hpp"

namespace courier {

struct BatchFlags {
  unsigned threads = 0;
  std::string shard;               // "i/N"; empty: the whole batch
  std::vector<std::string> merge;  // shard files to combine instead of computing
  bool progress = false;
  bool no_progress = false;
};

void add_batch_flags(CLI::App& command, BatchFlags& flags, const std::string& output_flag);

// `--set KEY=VALUE` (repeatable), which every command that opens scenario
// files takes (ScenarioOverrides::set, tools/experiments/opened_scenario.hpp).
void add_set_option(CLI::App& command, std::vector<std::string>& set);

// `--resolved` (hidden, for tests): print what the scenario resolved to
// (describe, tools/runs/resolved_scenario.hpp) and stop, so that the
// commands' openings can be compared.
void add_resolved_flag(CLI::App& command, bool& resolved);

// A job's fingerprint (tools/experiments/batch.hpp): `options` (its kind,
// format and option fields), then a digest of each input file, then
// `courier=VERSION`.
std::string job_fingerprint(const std::string& options, const std::vector<ScenarioInput>& inputs);

// The batch options for a job; `journal` is the output file's ".partial"
// sibling (empty: no output file, so no resume). Throws InputError for a bad
// --shard, for --shard without an output file, and for --shard with --merge.
BatchOptions batch_options(const BatchFlags& flags, const std::string& fingerprint,
                           const std::string& output, std::ostream& err,
                           const std::string& unit_name);

// The job's records, in index order: merged from the --merge files, or
// computed. With --shard, the shard's records are written to `output` instead
// (reported on `out`) and nothing is returned: the caller finishes only a
// whole job. The journal is removed once its records are safe.
std::optional<std::vector<std::string>> batch_records(
    const BatchFlags& flags, const BatchOptions& options, std::size_t count,
    const std::function<std::string(std::size_t)>& unit, const std::string& output,
    std::ostream& out);

}  // namespace courier
