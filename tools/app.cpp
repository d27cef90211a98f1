#include "tools/app.hpp"

#include <CLI/CLI.hpp>
#include <exception>
#include <ostream>

#include "sim/input_error.hpp"
#include "tools/commands.hpp"

namespace courier {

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
  add_step_command(app, io);

  std::vector<std::string> reversed(args.rbegin(), args.rend() - (args.empty() ? 0 : 1));
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" with exit code 0; everything else is usage: 2.
    const int code = app.exit(e, out, err);
    return code == 0 ? 0 : 2;
  } catch (const InputError& e) {
    err << "courier: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    err << "courier: internal error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}

}  // namespace courier
