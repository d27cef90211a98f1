// courier view TRACE.jsonl... --out FILE.html: the replay page of a trace
// written by `courier run --trace` (the same page `run --html` writes), or
// of several on one page with one clock and one time axis.
#include <memory>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/input_error.hpp"
#include "tools/cli/commands.hpp"
#include "tools/io/json.hpp"
#include "tools/io/text_file.hpp"
#include "tools/runs/replay_page.hpp"

namespace courier {
namespace {

// Traces of the biggest worlds run to hundreds of megabytes; none valid comes near this.
constexpr std::size_t kMaxTraceBytes = std::size_t{1} << 32;

struct ViewOptions {
  std::vector<std::string> traces;
  std::string out;
};

// The message for a file that is no trace: what view expects, and where a
// scenario's page comes from.
std::string not_a_trace(const std::string& path, const std::string& why) {
  const bool yaml = path.ends_with(".yaml") || path.ends_with(".yml");
  return "expected a trace written by `courier run SCENARIO --trace FILE.jsonl`, but " + why +
         (yaml ? "; for a scenario's page run `courier run " + path + " --html PAGE.html`" : "");
}

// The run of a trace file: each line a record, the first the header. Bad
// lines are InputErrors naming the file and line.
ReplayPage run_of(const std::string& path) {
  const std::string text = read_text_file(path, "trace file", kMaxTraceBytes);
  std::optional<ReplayPage> page;
  int line = 0;
  for (std::size_t at = 0; at < text.size();) {
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    const std::string_view content(text.data() + at, end - at);
    ++line;
    at = end + 1;
    if (content.find_first_not_of(" \t\r") == std::string_view::npos) continue;
    Json record;
    try {
      record = Json::parse(content);
    } catch (const Json::parse_error& e) {
      // The first line not JSON: not a trace at all (a scenario, say), which
      // a JSON parser's message would not say.
      if (!page)
        throw InputError(path, line, 0, not_a_trace(path, "its first line is not JSON"),
                         InputError::Kind::syntax);
      const std::string what = e.what();  // "[json...] parse error at line 1, column 5: why"
      const std::size_t why = what.find(": ");
      throw InputError(
          path, line, static_cast<int>(e.byte),
          "not a JSON record: " + (why == std::string::npos ? what : what.substr(why + 2)),
          InputError::Kind::syntax);
    }
    try {
      if (!page)
        page.emplace(record);
      else
        page->add(record);
    } catch (const std::invalid_argument& e) {
      if (!page && !record.is_object())
        throw InputError(path, line, 0, not_a_trace(path, "its first line is not a JSON object"));
      throw InputError(path, line, 0, e.what());
    }
  }
  if (!page) throw InputError(path, 0, 0, "the trace is empty");
  return std::move(*page);
}

}  // namespace

void add_view_command(CLI::App& app, Streams io) {
  auto o = std::make_shared<ViewOptions>();
  CLI::App* cmd = app.add_subcommand(
      "view",
      "Write the replay page of a trace (courier run --trace FILE.jsonl): one self-contained HTML "
      "file to open in a browser; of several traces, one page with one clock and time axis");
  cmd->add_option("traces", o->traces,
                  "Trace files written by courier run --trace (two: two runs side by side, e.g. "
                  "two schedulers on the same seed)")
      ->required()
      ->type_name("FILE")
      ->default_str("");
  cmd->add_option("--out", o->out, "The page to write (HTML)")->required()->type_name("FILE");
  cmd->callback([o, io] {
    check_output_path(o->out, "--out");
    std::vector<ReplayPage> runs;
    for (const std::string& trace : o->traces) runs.push_back(run_of(trace));
    std::vector<const ReplayPage*> pages;
    for (const ReplayPage& run : runs) pages.push_back(&run);
    write_file_atomically(o->out, replay_html(pages));
    io.out << "wrote " << o->out << '\n';
  });
}

}  // namespace courier
