#pragma once
// The max-probability objective (issue 15): the design with the highest probability of meeting
// every requirement under the design's own uncertainty model (its monte_carlo section).
//  - The probability is a sample-average approximation over N common samples: sample i of every
//    candidate draws the same random numbers (MonteCarloRunner: (seed, i) only), so two
//    candidates differ by what the design changes, not by sampling noise (Kleywegt, Shapiro and
//    Homem-de-Mello, "The sample average approximation method for stochastic discrete
//    optimization", SIAM J. Optim. 12, 2002).
//  - The indicator "every requirement met" is smoothed into the product of logistic functions
//    of the scaled margins, its width shrinking over the search (0.3 of each requirement's scale
//    down to 0.02), so that a local solver sees a smooth function that tends to the count.
//  - The estimator takes a per-sample margin function, so the machinery is tested on closed-form
//    problems independently of flights (tests/test_robust_design.cpp).
#include <cmath>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "lib/io/config.hpp"
#include "optimize/design_problem.hpp"
#include "sim/monte_carlo.hpp"
#include "sim/statistics.hpp"

namespace caliber {

/// The margins of sample `index` (scaled, >= 0 where met) into `margins`; false when the sample
/// could not be evaluated (it then meets nothing). Called from several threads at once.
using SampleMargins = std::function<bool(std::size_t index, double* margins)>;

/// How the margins group into requirements (a band has two margins).
struct MarginLayout {
  std::vector<std::size_t> owner;  ///< requirement of each margin
  std::size_t requirements = 0;
};

/// The estimate of P(every requirement met) over samples 0..n-1.
struct ProbabilityEstimate {
  long samples = 0;
  /// Mean over the samples of prod_k logistic(m_k / width): the smooth surrogate.
  double smooth = NAN;
  double width = NAN;     ///< of the surrogate
  long met_all = 0;       ///< samples meeting every requirement (the indicator's count)
  std::vector<long> met;  ///< per requirement
  long failed = 0;        ///< samples that could not be evaluated
  /// Per requirement, the mean of the product of its own margins' logistics (the chance
  /// constraints' surrogate of P(requirement met)).
  std::vector<double> smooth_of;
  Probability all() const { return wilson_interval(met_all, samples); }
  /// The count of requirement i, or of all together for i = met.size() (a chance constraint's
  /// index).
  long met_of(std::size_t i) const { return i < met.size() ? met[i] : met_all; }
  Probability of(std::size_t i) const { return wilson_interval(met[i], samples); }
};

/// The logistic surrogate of the indicator m >= 0: 1 / (1 + exp(-m / width)).
double smooth_indicator(double margin, double width);

/// Evaluates samples 0..n-1 on `threads` OpenMP threads (0: all) and sums them in index order,
/// so that the result is the same bit for bit for any thread count.
ProbabilityEstimate estimate_probability(const SampleMargins& margins, const MarginLayout& layout,
                                         std::size_t samples, double width, int threads);

struct ProbabilitySearchOptions {
  /// Surrogate widths of the successive stages, in scaled margin units.
  std::vector<double> widths{0.3, 0.08, 0.02};
  /// Extra starts of the first stage (a Halton sequence over the unit box): the best of them
  /// and the given start goes on to the narrower stages. 0: local search from the start.
  int multistart = 0;
  int max_evaluations = 40;  ///< per stage and start
  double ftol = 1e-6;        ///< a stage's absolute tolerance on the probability
};

/// The smoothed probability of a point of the unit box at a width.
using SmoothProbability = std::function<double(const std::vector<double>& z, double width)>;
/// Constraints c(z) <= 0 (the nominal limits the samples do not grade), `count` of them.
using NominalConstraints = std::function<void(const std::vector<double>& z, double* c)>;

struct ProbabilitySearchResult {
  std::vector<double> z;
  double smooth = NAN;  ///< at the last width
  int evaluations = 0;  ///< of the smoothed probability
  std::string solver;   ///< "NLopt COBYLA, 4 widths" ...
  std::string status;   ///< of the last stage
};

/// Maximises the smoothed probability over [0, 1]^n with NLopt COBYLA (BOBYQA without
/// constraints), stage by stage from the widest surrogate to the narrowest, each from the last.
ProbabilitySearchResult maximize_probability(const SmoothProbability& p, std::size_t constraints,
                                             const NominalConstraints& c,
                                             const std::vector<double>& start,
                                             const ProbabilitySearchOptions& options);

/// Chance constraints on a layout: P(requirement `index`) >= level, with index ==
/// layout.requirements meaning every requirement together.
struct ChanceConstraint {
  std::size_t index = 0;
  double level = 0.0;
};
/// The smoothed probabilities of a point of the unit box at a width: per requirement, then all
/// together (requirements + 1 values).
using SmoothProbabilities =
    std::function<std::vector<double>(const std::vector<double>& z, double width)>;
using SearchObjective = std::function<double(const std::vector<double>& z)>;

/// The widths of the chance-constrained stages: the widest is narrower than max-probability's,
/// because there the surrogate is a constraint, and a product of two logistics of width w stays
/// below logistic(1/w)^2 even at a band's centre (0.93 at w = 0.3: a level of 0.95 would be out
/// of reach of the first stage for a rocket with no uncertainty at all; 0.99991 at w = 0.1).
inline const std::vector<double> kChanceWidths{0.1, 0.04, 0.02};

struct ChanceSearchResult {
  std::vector<double> z;
  double objective = NAN;
  std::vector<double> smooth;  ///< at the last width, as SmoothProbabilities
  bool feasible = false;       ///< the last stage ended with every constraint met (smoothed)
  int evaluations = 0;         ///< of the smoothed probabilities
  std::string solver, status;
};

/// Minimises `objective` over [0, 1]^n subject to smoothed P >= level for each chance
/// constraint and to the nominal constraints, with NLopt COBYLA, stage by stage over
/// options.widths (kChanceWidths by default in solve_chance_constrained), each from the last.
/// The probabilities are evaluated once per point (COBYLA asks for the objective and the
/// constraints at the same point).
ChanceSearchResult minimize_with_chance_constraints(const SearchObjective& objective,
                                                    const SmoothProbabilities& p,
                                                    const std::vector<ChanceConstraint>& chance,
                                                    std::size_t constraints,
                                                    const NominalConstraints& c,
                                                    const std::vector<double>& start,
                                                    const ProbabilitySearchOptions& options);

/// The design problem of the max-probability objective: the design variables of DesignProblem
/// (impulse, empty mass, fin size D within their ranges); each candidate is flown as N 2DOF
/// samples of the configuration's monte_carlo study (optimization.samples of them, its seed),
/// graded by McRequirements (the definition `caliber mc` uses: apogee, margin, max Mach, and
/// rail-exit speed, max acceleration and thrust-to-weight when required); the requirements the
/// samples do not grade (the launch-wind case, the structure's mass) stay nominal constraints of
/// the design, and so do, with chance constraints, the graded ones without a level (unless
/// `all` has one).
class ProbabilityProblem {
 public:
  /// Throws InputError when the configuration has no monte_carlo section with parameters, or
  /// when that section changes the design (monte_carlo.nominal). The samples are flown with
  /// `model` (the 2DOF in the loop; the 6DOF for the refinement), `samples` of them (0:
  /// optimization.samples).
  /// With chance constraints (optimization.chance_constraints), a requirement the samples grade
  /// but that has no level stays a nominal constraint.
  explicit ProbabilityProblem(const Config& config,
                              FlightModel model = FlightModel::point_mass_2dof, int samples = 0);

  const DesignProblem& design() const { return problem_; }
  const McRequirements& graded() const { return graded_; }
  const MarginLayout& layout() const { return layout_; }
  /// The in-loop study: the monte_carlo section flown with the 2DOF, optimization.samples.
  const MonteCarloConfig& study() const { return study_; }
  /// Nominal requirements kept as constraints (indices into design().requirements()).
  const std::vector<std::size_t>& nominal_rows() const { return nominal_rows_; }
  /// optimization.chance_constraints on graded()'s requirements (index size(): all together).
  const std::vector<ChanceConstraint>& chance() const { return chance_; }
  /// The chance-constrained objective at a design: the total impulse over the nominal design's
  /// (min-impulse) or the lift-off mass over its (min-liftoff-mass), plus the fin-size tie-break
  /// of the nominal problem (kFinTieBreak).
  double objective(const DesignPoint& p) const;

  /// The configuration the samples of a design fly: design().design_config(p), with a
  /// structure (ballast) that a rounding leaves below zero at its bound (an optimum on the
  /// structure_mass limit) set to zero, as DesignProblem::evaluate flies it.
  Config sample_design(const DesignPoint& p) const;
  /// The estimate at a design with the common samples.
  ProbabilityEstimate estimate(const DesignPoint& p, double width, int threads) const;
  /// The nominal constraints at a design (scaled rows, <= 0 met); a design that cannot be flown
  /// violates them by 1.
  void constraints(const DesignPoint& p, double* c) const;

 private:
  DesignProblem problem_;
  McRequirements graded_;
  MarginLayout layout_;
  MonteCarloConfig study_;
  std::vector<std::size_t> nominal_rows_;
  std::vector<ChanceConstraint> chance_;
  double nominal_impulse_ = 0.0, nominal_liftoff_mass_ = 0.0;
};

/// The robust design: the search from `start` (the nominal optimum), then the count at the
/// narrowest width. With SolverKind::multistart the first stage also starts from 4 points
/// spread over the box.
struct RobustSolution {
  DesignPoint point;
  ProbabilityEstimate estimate;  ///< at the design, common samples, narrowest width
  ProbabilitySearchResult search;
  double seconds = 0.0;
};
RobustSolution solve_max_probability(const ProbabilityProblem& problem, const DesignPoint& start,
                                     SolverKind solver, int threads);

/// The chance-constrained design: minimise problem.objective subject to problem.chance() from
/// `start` (the nominal optimum), then the count at the narrowest width.
struct ChanceSolution {
  DesignPoint point;
  ProbabilityEstimate estimate;  ///< at the design, common samples, narrowest width
  ChanceSearchResult search;
  /// Searches run again because a level's count fell short of it where the smoothed
  /// probability met it (with the level raised by the shortfall): tried, and kept (each kept
  /// one met every smoothed level and the nominal constraints and lessened the shortfall).
  int repairs_tried = 0, repairs = 0;
  double seconds = 0.0;
};
ChanceSolution solve_chance_constrained(const ProbabilityProblem& problem, const DesignPoint& start,
                                        int threads);

/// The fidelity ladder's top (optimization.refine: 6dof): from the 2DOF optimum `start`, the
/// narrowest stage again on `six` (a ProbabilityProblem flying the 6DOF): max-probability or,
/// with chance constraints, the chance-constrained search, then the 6DOF count there.
struct Refinement6dof {
  DesignPoint point;
  ProbabilityEstimate estimate;  ///< 6DOF common samples at the refined design
  ProbabilityEstimate at_start;  ///< 6DOF common samples at the 2DOF optimum
  int evaluations = 0;
  std::string status;
  double seconds = 0.0;
};
Refinement6dof refine_with_6dof(const ProbabilityProblem& six, const DesignPoint& start,
                                int threads);

}  // namespace caliber
