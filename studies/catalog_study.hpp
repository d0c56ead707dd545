#pragma once
// Choosing a commercial motor (motor.catalog): every catalog motor that matches the team's
// filter and fits the airframe is flown as it is (never rescaled), the continuous variables
// (empty mass, fin size) are optimized for it against the requirements, and the motors are
// ranked: the ones that meet every requirement first, then by the objective; the others by
// how far they miss. The best ones are checked again with the 6DOF verification loop.
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lib/core/progress.hpp"
#include "lib/io/config.hpp"
#include "lib/io/motor_catalog.hpp"
#include "optimize/robust.hpp"
#include "studies/design_study.hpp"

namespace caliber {

/// One catalog motor in the search.
struct CatalogCandidate {
  explicit CatalogCandidate(CatalogMotor m) : motor(std::move(m)) {}
  CatalogMotor motor;
  std::string rejected;  ///< why it does not fit the airframe (empty when it does)
  std::string error;     ///< why its design could not be optimized (empty when it was)
  /// Not optimized: an energy bound shows no design of the search reaches the apogee band.
  std::string unreachable;
  OptimizeStudy study;    ///< the optimized design with this motor (when fitted and no error)
  bool verified = false;  ///< the 6DOF verification loop and its verdict ran (the top ones)
  /// [m] the 6DOF apogee of the verified design (the top candidates); NaN when not flown
  double apogee_6dof = NAN;
  std::string flight_error;  ///< why the 6DOF flight failed (else empty)
  int failed = 0;            ///< requirements missed
  double violation = 0.0;    ///< sum of the misses, each in its tolerance or band width
  double score = 0.0;        ///< the objective among the candidates that meet everything
  /// objective max-probability: P(every requirement) in the loop at this motor's robust design
  /// (the best ones that meet every requirement nominally; optimize/robust.hpp).
  std::optional<ProbabilityEstimate> probability;
  DesignPoint probability_point;  ///< that design (with `probability`)
};

struct CatalogStudy {
  std::string design_name;
  std::string folder;                    ///< the catalog read
  std::string filter_text;               ///< "class K..M, 75 mm mount, ..." as asked
  std::vector<SkippedFile> skipped;      ///< files of the catalog that could not be used
  int catalog_size = 0;                  ///< motors read
  int matching = 0;                      ///< motors that match the filter
  std::vector<CatalogCandidate> ranked;  ///< fitted motors, best first
  std::vector<CatalogCandidate> unfit;   ///< matching motors the airframe cannot take
  Objective objective = Objective::min_impulse;
  /// objective max-probability: the uncertainty model the best motors were ranked under, and
  /// its common 2DOF samples per candidate.
  std::string probability_source;
  int probability_samples = 0;
  double seconds = 0.0;  ///< wall time of the search
  /// The best motor's design (empty ranked: none fits).
  const CatalogCandidate* best() const { return ranked.empty() ? nullptr : &ranked.front(); }
};

/// Why a motor cannot go into this airframe (empty when it can): wider than the mount (or the
/// body), longer than the mount (or the body aft of the nose).
std::string motor_fit_problem(const Config& design, const MotorCatalogConfig& selection,
                              const CatalogMotor& motor);

/// Runs the search of a design with a motor.catalog section on `threads` OpenMP threads (0:
/// all). The same ranking for any thread count. With objective max-probability the motors are
/// optimized and verified for the lowest impulse first; then each of the best `top` that meets
/// every requirement gets its max-probability design (empty mass, fin size, elevation when
/// configured) on the common samples, and they are ranked on that P(every requirement).
/// Chance constraints are refused (each motor would need its own chance-constrained search). Throws
/// InputError when the design has no catalog section or the catalog folder cannot be read.
/// `progress` hears of each candidate optimized (the 2DOF pass of all, then the 6DOF loop of the
/// best `top`), from the loop's threads.
CatalogStudy compute_catalog_study(const Config& design, int threads,
                                   const ProgressFn& progress = {});

/// The ranked table and what was left out, as printed.
std::string format_catalog_text(const CatalogStudy& study, const Display& display = Display());
/// catalog_ranking.csv: one row per fitted motor in rank order, SI units in the header.
std::string catalog_ranking_csv(const CatalogStudy& study);
/// Runs the search, writes DIR/catalog_ranking.csv and returns the study. Progress goes to
/// `progress`, or with none to a line of its own on a terminal.
CatalogStudy run_catalog_study(const Config& design, int threads, const std::filesystem::path& dir,
                               const ProgressFn& progress = {});

/// The catalog motors closest to a motor to be designed: by the distance of the logarithms of
/// total impulse and burn time (a factor 2 off in either counts the same), at most `count`.
std::vector<CatalogMotor> closest_catalog_motors(const std::vector<CatalogMotor>& motors,
                                                 double total_impulse, double burn_time,
                                                 std::size_t count);
/// "closest catalog motors to 7848 N s and 4.60 s: ..." for the optimize report, or empty when
/// the shipped catalog is not found.
std::string closest_catalog_motors_text(double total_impulse, double burn_time,
                                        const Display& display = Display());

}  // namespace caliber
