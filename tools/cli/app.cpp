#include "tools/cli/app.hpp"

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdlib>
#include <exception>
#include <ostream>
#include <string>
#include <string_view>

#include "sim/input_error.hpp"
#include "tools/cli/commands.hpp"

namespace courier {
namespace {

// Messages are one line on stderr: newlines and other control characters
// (from a YAML scalar quoted in a message, say) are written as \n, \xNN.
std::string one_line(std::string_view text) {
  constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (byte < 32 || byte == 127) {
      out += std::string("\\x") + kHex[byte >> 4] + kHex[byte & 15];
    } else {
      out += c;
    }
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

// CLI11 2.1 reads unsigned options with strtoull, which turns "-1" into
// 2^64 - 1 and 2^70 into 2^64 - 1 silently: every unsigned option of every
// subcommand refuses a sign and an overflow.
void refuse_negative_unsigned(CLI::App& app) {
  const CLI::Validator unsigned_only(
      [](std::string& value) {
        if (value.empty() || value.find('-') != std::string::npos)
          return "expected a non-negative integer, got '" + value + "'";
        errno = 0;
        char* end = nullptr;
        std::strtoull(value.c_str(), &end, 0);
        if (errno == ERANGE) return "expected an integer below 2^64, got '" + value + "'";
        return std::string();
      },
      "");
  for (CLI::App* sub : app.get_subcommands({}))
    for (CLI::Option* option : sub->get_options())
      if (option->get_type_name() == "UINT") option->check(unsigned_only);
}

// The usage error as one line naming the option or argument at fault.
std::string usage_message(const CLI::App& app, const CLI::ParseError& e) {
  if (app.get_subcommands().empty() && !app.remaining().empty()) {
    std::string names;
    for (const CLI::App* sub : app.get_subcommands({}))
      names += (names.empty() ? "" : ", ") + sub->get_name();
    return "unknown subcommand '" + app.remaining().front() + "' (expected one of: " + names + ")";
  }
  return one_line(e.what());
}

}  // namespace

int courier_main(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CLI::App app{
      "courier: a simulator of Boddy & Dean's robot courier -- anytime path planning and tour\n"
      "improvement under deliberation scheduling, replayed in a discrete-event kernel.",
      "courier"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "courier 0.1");
  const Streams io{out, err};
  add_run_command(app, io);
  add_path_command(app, io);
  add_plan_command(app, io);
  add_tour_command(app, io);
  add_calibrate_command(app, io);
  add_compare_command(app, io);
  add_step_command(app, io);

  refuse_negative_unsigned(app);

  std::vector<std::string> reversed(args.rbegin(), args.rend() - (args.empty() ? 0 : 1));
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" with exit code 0; everything else is usage: 2,
    // one line (not CLI11's two: the message, then "Run with --help ...").
    if (e.get_exit_code() == 0) return app.exit(e, out, err);
    err << "courier: " << usage_message(app, e) << " (see --help)\n";
    return 2;
  } catch (const InputError& e) {
    err << "courier: " << one_line(e.what()) << '\n';
    return 2;
  } catch (const std::exception& e) {
    err << "courier: internal error: " << one_line(e.what()) << '\n';
    return 1;
  }
  return 0;
}

}  // namespace courier
