#include "tools/cli/batch_flags.hpp"
#include "tools/io/text_file.hpp"

#include <unistd.h>

#include <fmt/format.h>

#include <stdexcept>

#include "sim/input_error.hpp"
#include "tools/cli/commands.hpp"
#include "tools/cli/version.hpp"
#include "tools/io/json.hpp"

namespace courier {

void add_batch_flags(CLI::App& cmd, BatchFlags& f, const std::string& output_flag) {
  cmd.add_option("--threads", f.threads,
                 "Worker threads, 1 to 1024 (default: every core); results do not depend on it")
      ->check(range_check(1u, 1024u))
      ->type_name("N")
      ->default_str("");
  cmd.add_option("--shard", f.shard,
                 "Compute only part i of N (i/N, 1 <= i <= N) and write it as a shard file to " +
                     output_flag + "; combine the N files with --merge")
      ->type_name("I/N");
  cmd.add_option("--merge", f.merge,
                 "Combine these shard files (same options, every shard) instead of computing: "
                 "the result equals a single-machine run")
      ->check(CLI::Validator(CLI::ExistingFile).description(""))
      ->type_name("FILE")
      ->default_str("");
  cmd.add_flag("--progress", f.progress,
               "Progress bar on stderr (default: when stderr is a terminal)");
  cmd.add_flag("--no-progress", f.no_progress, "No progress bar");
}

void add_set_option(CLI::App& cmd, std::vector<std::string>& set) {
  cmd.add_option("--set", set,
                 "Set a scenario key before the file is parsed, dotted for nesting "
                 "(deliveries=25, world.obstacle_density=0.3, robot.start=[0,0]); VALUE is YAML; "
                 "repeatable; a key the scenario format does not know is an error")
      ->type_name("KEY=VALUE")
      ->default_str("")
      ->take_all()
      ->allow_extra_args(false);
}

void add_resolved_flag(CLI::App& cmd, bool& resolved) {
  cmd.add_flag("--resolved", resolved, "Print the resolved scenario and stop")->group("");
}

std::string job_fingerprint(const std::string& options, const std::vector<ScenarioInput>& inputs) {
  return options + input_fields(inputs) + " " + fingerprint_field("courier", kCourierVersion);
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

std::optional<std::vector<std::string>> batch_records(
    const BatchFlags& f, const BatchOptions& o, std::size_t count,
    const std::function<std::string(std::size_t)>& unit, const std::string& output,
    std::ostream& out) {
  if (!f.merge.empty()) return merge_shards(f.merge, o.fingerprint, count);
  std::vector<std::string> records = run_batch(count, unit, o);
  if (o.shard.count == 1) return records;
  write_file_atomically(output, shard_file_text(o.fingerprint, count, o.shard, records));
  const UnitRange r = shard_range(count, o.shard);
  out << fmt::format("wrote shard {}/{} ({} {}..{} of {}) to {}\n", o.shard.index + 1,
                     o.shard.count, o.unit_name, r.first, r.last == 0 ? 0 : r.last - 1, count,
                     output);
  remove_journal(o.journal);
  return std::nullopt;
}

}  // namespace courier
