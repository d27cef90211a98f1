#include "tools/experiments/plot.hpp"

#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/input_error.hpp"
#include "tools/io/json.hpp"
#include "tools/io/text_file.hpp"

extern char** environ;

namespace courier {
namespace {

// gnuplot's single-quoted strings: a quote is doubled.
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

std::string first_line_of(const std::string& path) {
  std::string text;
  try {
    text = read_text_file(path, "gnuplot log", kMaxYamlBytes);
  } catch (const InputError&) {
    return "";
  }
  std::istringstream in(text);
  std::string line, all;
  while (std::getline(in, line))
    if (!line.empty()) all = line;  // gnuplot's last line says what failed
  return all;
}

}  // namespace

std::string data_block(const std::string& name, const std::vector<std::vector<double>>& rows) {
  std::string s = "$" + name + " << EOD\n";
  for (const auto& row : rows) {
    std::string line;
    for (double v : row) line += (line.empty() ? "" : " ") + fmt::format("{}", v);
    s += line + "\n";
  }
  return s + "EOD\n";
}

void write_svg_plot(const std::string& path, const std::string& script) {
  const std::string stem = path + ".tmp." + std::to_string(::getpid());
  const std::string svg = stem + ".svg", gp = stem + ".gp", log = stem + ".log";
  const std::string terminal =
      "set terminal svg size 800,560 dynamic enhanced font 'Helvetica,13'\n";
  write_file_atomically(
      gp, terminal + "set output " + quoted(svg) + "\n" + script + "\nunset output\n");
  auto cleanup = [&] {
    std::error_code ec;
    for (const auto& f : {svg, gp, log}) std::filesystem::remove(f, ec);
  };
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::string program = "gnuplot";
  std::vector<char*> argv{program.data(), const_cast<char*>(gp.c_str()), nullptr};
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) {
    cleanup();
    throw InputError(path, 0, 0,
                     "cannot run gnuplot (" + std::string(std::strerror(spawned)) +
                         "): plots need it; install it with `apt-get install gnuplot-nox`");
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 && std::filesystem::exists(svg);
  if (!ok) {
    const std::string why = first_line_of(log);
    cleanup();
    throw InputError(path, 0, 0, "gnuplot failed" + (why.empty() ? std::string() : ": " + why));
  }
  // The script beside the figure, to restyle it or draw it in another format.
  std::filesystem::path kept = path;
  kept.replace_extension(".gp");
  write_file_atomically(kept.string(), terminal + "set output " +
                                           quoted(std::filesystem::path(path).filename().string()) +
                                           "\n" + script + "\nunset output\n");
  std::error_code ec;
  std::filesystem::rename(svg, path, ec);
  if (ec) {
    cleanup();
    throw InputError(path, 0, 0, "cannot write file: " + ec.message());
  }
  cleanup();
}

}  // namespace courier
