#pragma once
// `caliber design`: the main job. Requirement derivation and optimization with the 2DOF, the
// 6DOF check with the verification loop, the Monte Carlo robustness check, and one report.
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lib/io/config.hpp"
#include "lib/io/config_schema.hpp"
#include "optimize/verdict.hpp"
#include "sim/flight6d.hpp"
#include "studies/design_study.hpp"
#include "studies/mc_study.hpp"

namespace caliber {

struct DesignJobResult {
  bool meets_requirements = false;  ///< the verdict of the report
  std::string text;                 ///< printed summary with the stage timings
};

/// What the main job's stages found: each stage's printed text (its files are written in its
/// own folder), the design, its flights and the time each stage took.
struct DesignJob {
  std::string name;       ///< the design's name
  bool feasible = false;  ///< the 2DOF optimum meets every requirement as asked
  /// The 2DOF optimum, the 6DOF check of the same design and the Monte Carlo, together.
  Verdict verdict;
  Config design;             ///< the optimized design
  std::string catalog_text;  ///< the motor selection (a design with motor.catalog), else empty
  std::string derive_text, optimize_text, fins_text, mc_text;
  std::string flight_error;  ///< why the 6DOF or 2DOF flight of the design failed (else empty)
  FlightResult flight_2dof;
  Flight6DResult flight_6dof;
  std::vector<Trajectory6DSample> trajectory_6dof;     ///< the 6DOF ascent, for the report's plots
  std::vector<std::pair<std::string, double>> stages;  ///< name, [s]
  DesignEvaluation evaluation;                         ///< the design variables and the 2DOF flight
  std::vector<std::string> free_names;                 ///< the optimizer's free variables
  std::vector<std::string> at_bounds;                  ///< "impulse at its lower bound", ...
  /// Mach of the 6DOF flight at rail exit and at burnout: where the CP is drawn (0: not flown).
  double liftoff_mach = 0.0, burnout_mach = 0.0;
  McSummary mc;  ///< the Monte Carlo robustness check's statistics
  /// max-probability or chance constraints: the nominal optimum and the robust design compared.
  std::optional<RobustComparison> robust;
};

struct ReportTable;  // studies/html_report.hpp (which includes this header)
/// id "robust-comparison": the nominal optimum and the robust (or chance-constrained) design
/// side by side: variables, P(each requirement) in the loop and in the fresh 6DOF Monte Carlo
/// with their Wilson intervals, and the levels of chance constraints.
ReportTable robust_comparison_table(const RobustComparison& comparison,
                                    const Display& display = Display());

/// The report's verdict: one sentence, then each failed check on its own line.
std::string design_verdict(const DesignJob& job);
/// Every check of the verdict as a table: stage, requirement, value, limit, result, where.
std::string design_checks_table(const Verdict& verdict);
/// The stage timings as a table.
std::string design_timing_text(const DesignJob& job);
/// Writes DIR/report.md (images beside it), DIR/report.html (self-contained: images inline)
/// and DIR/profile.svg from the job and the plots its stages left in DIR.
void write_design_report(const DesignJob& job, const std::filesystem::path& dir);

/// Runs the whole job on a design source and writes DIR/report.html (self-contained),
/// DIR/report.md and every CSV, plot script, the resolved configuration and design.yaml.
DesignJobResult run_design_job(const ConfigSource& source, const std::vector<Override>& overrides,
                               const std::filesystem::path& dir, int threads);

/// The default robustness study around a design: the framework's "everything" group
/// (docs/models.md) with its spreads about the design's own nominal values; 20000 samples
/// and seed 4 unless the design has a monte_carlo section.
MonteCarloConfig default_robustness_study(const Config& design);

/// The study the main job runs: the design file's own monte_carlo section when it varies
/// something (parameters or aero_error), else the default robustness study about the
/// optimized `design` with the samples and seed of the configuration the user gave (`loaded`:
/// monte_carlo.samples and monte_carlo.seed from the design file or --set).
MonteCarloConfig design_job_study(const Config& loaded, const Config& design);

/// SVG side view of the rocket (nose profile, body, fins) with the CG (loaded and empty) and
/// the CP (alpha 0, Mach 0.3) marked.
std::string rocket_profile_svg(const Config& config);

/// The same drawing with the CG and the CP (alpha 0) at lift-off (loaded CG, `liftoff_mach`)
/// and at burnout (empty CG, `burnout_mach`), and the static margins they give.
std::string rocket_profile_svg(const Config& config, double liftoff_mach, double burnout_mach);

/// Base64 (RFC 4648) of bytes, for images embedded in the HTML report.
std::string base64(const std::string& bytes);

}  // namespace caliber
