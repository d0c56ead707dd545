#pragma once
// Plots: gnuplot scripts beside their CSV data, run without a shell. A script names its data
// files relative to its own folder, and gnuplot runs in that folder, so no path (which may hold
// quotes, semicolons or spaces) is ever written into a script or a command line.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace caliber {

/// How a program run went.
struct ProgramRun {
  bool ok = false;
  std::string problem;  ///< in words when not ok: "exited with status 1", "cannot run ..."
};

/// Runs a program with an argument vector, without a shell: argv[0] is looked up on the PATH
/// and every argument reaches the program exactly as given. The child works in `working_dir`,
/// reads /dev/null and writes its output and messages to `log_file` (a name relative to
/// `working_dir`; empty: /dev/null). Waits for it; ok only when it exits with status 0.
ProgramRun run_program(const std::vector<std::string>& argv,
                       const std::filesystem::path& working_dir, const std::string& log_file = "");

/// True when an executable gnuplot is on the PATH.
bool gnuplot_available();

/// Runs `gnuplot SCRIPT` in the script's folder. Returns false, and says why on stderr, when
/// gnuplot fails (its messages stay in gnuplot.log beside the script); the data files are
/// written either way and the script stays so users can restyle the plot.
bool run_gnuplot(const std::filesystem::path& script);

/// A gnuplot single-quoted string literal of any text: 'text', a single quote inside doubled
/// (gnuplot's rule; backslashes have no meaning in single quotes).
std::string gnuplot_string(std::string_view text);

}  // namespace caliber
