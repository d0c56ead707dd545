#include "studies/plot.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sstream>

extern char** environ;

namespace caliber {

ProgramRun run_program(const std::vector<std::string>& argv,
                       const std::filesystem::path& working_dir, const std::string& log_file) {
  if (argv.empty()) return {false, "no program given"};
  posix_spawn_file_actions_t actions;
  if (posix_spawn_file_actions_init(&actions) != 0) return {false, "cannot prepare the child"};
  // In order: the child changes to its folder first, so that the log opens there.
  const std::string dir = working_dir.empty() ? std::string(".") : working_dir.string();
  const std::string log = log_file.empty() ? std::string("/dev/null") : log_file;
  int rc = posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
  if (rc == 0) rc = posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  if (rc == 0) {
    rc = posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                          0644);
  }
  if (rc == 0) rc = posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  if (rc == 0) rc = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    return {false, "cannot run " + argv[0] + " in " + dir + ": " + std::strerror(rc)};
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return {false, "lost " + argv[0] + ": " + std::strerror(errno)};
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return {true, ""};
  if (WIFEXITED(status)) {
    return {false, argv[0] + " exited with status " + std::to_string(WEXITSTATUS(status))};
  }
  if (WIFSIGNALED(status)) {
    return {false, argv[0] + " was stopped by signal " + std::to_string(WTERMSIG(status)) + " (" +
                       strsignal(WTERMSIG(status)) + ")"};
  }
  return {false, argv[0] + " ended abnormally"};
}

bool gnuplot_available() {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const std::filesystem::path candidate =
        std::filesystem::path(dir.empty() ? "." : dir) / "gnuplot";
    std::error_code ec;
    if (std::filesystem::is_regular_file(candidate, ec) && access(candidate.c_str(), X_OK) == 0) {
      return true;
    }
  }
  return false;
}

bool run_gnuplot(const std::filesystem::path& script) {
  const std::filesystem::path dir = script.parent_path().empty() ? "." : script.parent_path();
  const ProgramRun r = run_program({"gnuplot", script.filename().string()}, dir, "gnuplot.log");
  if (!r.ok) {
    std::cerr << "caliber: gnuplot failed on " << script.string() << " (" << r.problem
              << "; its messages are in " << (dir / "gnuplot.log").string()
              << "); the CSV data are written\n";
    return false;
  }
  std::error_code ec;
  std::filesystem::remove(dir / "gnuplot.log", ec);
  return true;
}

std::string gnuplot_string(std::string_view text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'') out += '\'';
    out += (c == '\n' || c == '\r') ? ' ' : c;  // a line break would end the command
  }
  return out + "'";
}

}  // namespace caliber
