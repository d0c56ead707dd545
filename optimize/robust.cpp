#include "optimize/robust.hpp"

#include <nlopt.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <exception>
#include <limits>
#include <numeric>

#include "lib/core/errors.hpp"

namespace caliber {

double smooth_indicator(double margin, double width) {
  if (std::isnan(margin)) return 0.0;
  return 1.0 / (1.0 + std::exp(-margin / width));
}

ProbabilityEstimate estimate_probability(const SampleMargins& margins, const MarginLayout& layout,
                                         std::size_t samples, double width, int threads) {
  const std::size_t nm = layout.owner.size(), nr = layout.requirements;
  const long n = static_cast<long>(samples);
  // Per sample: its surrogate and which requirements it meets (nr + 1 flags, the last "all"),
  // summed afterwards in index order: the sum does not depend on how the loop was split.
  std::vector<double> smooth(samples, 0.0), smooth_of(samples * nr, 0.0);
  std::vector<unsigned char> met(samples * (nr + 1), 0);
  std::vector<unsigned char> failed(samples, 0);
  std::exception_ptr error;
  const int nthreads = threads > 0 ? threads : omp_get_max_threads();
#pragma omp parallel num_threads(nthreads)
  {
    std::vector<double> m(nm);
#pragma omp for schedule(dynamic, 64)
    for (long k = 0; k < n; ++k) {
      const std::size_t i = static_cast<std::size_t>(k);
      bool ok = false;
      try {
        ok = margins(i, m.data());
      } catch (...) {
        // No exception may leave an OpenMP region: the first is carried out after the loop.
#pragma omp critical(caliber_probability_error)
        if (!error) error = std::current_exception();
      }
      if (!ok) {
        failed[i] = 1;
        continue;
      }
      double s = 1.0;
      double* own = smooth_of.data() + i * nr;
      for (std::size_t r = 0; r < nr; ++r) own[r] = 1.0;
      for (std::size_t j = 0; j < nm; ++j) {
        const double l = smooth_indicator(m[j], width);
        s *= l;
        own[layout.owner[j]] *= l;
      }
      smooth[i] = s;
      bool all = true;
      for (std::size_t r = 0; r < nr; ++r) {
        bool ok_r = true;
        for (std::size_t j = 0; j < nm; ++j) {
          if (layout.owner[j] == r && !(m[j] >= 0.0)) ok_r = false;
        }
        met[i * (nr + 1) + r] = ok_r;
        all = all && ok_r;
      }
      met[i * (nr + 1) + nr] = all;
    }
  }
  if (error) std::rethrow_exception(error);
  ProbabilityEstimate e;
  e.samples = n;
  e.width = width;
  e.met.assign(nr, 0);
  e.smooth_of.assign(nr, 0.0);
  double sum = 0.0;
  for (std::size_t i = 0; i < samples; ++i) {
    sum += smooth[i];
    for (std::size_t r = 0; r < nr; ++r) e.smooth_of[r] += smooth_of[i * nr + r];
    for (std::size_t r = 0; r < nr; ++r) e.met[r] += met[i * (nr + 1) + r];
    e.met_all += met[i * (nr + 1) + nr];
    e.failed += failed[i];
  }
  e.smooth = n > 0 ? sum / static_cast<double>(n) : NAN;
  for (double& v : e.smooth_of) v = n > 0 ? v / static_cast<double>(n) : NAN;
  return e;
}

namespace {

struct SearchContext {
  const SmoothProbability* p = nullptr;
  const NominalConstraints* c = nullptr;
  std::size_t n = 0;
  double width = 0.0;
  int evaluations = 0;
  nlopt_opt opt = nullptr;
  std::exception_ptr error;
};

double search_objective(unsigned n, const double* x, double*, void* data) {
  auto* ctx = static_cast<SearchContext*>(data);
  try {
    ++ctx->evaluations;
    return -(*ctx->p)(std::vector<double>(x, x + n), ctx->width);
  } catch (...) {
    if (!ctx->error) ctx->error = std::current_exception();
    nlopt_force_stop(ctx->opt);
    return 0.0;
  }
}

void search_constraints(unsigned, double* result, unsigned n, const double* x, double*,
                        void* data) {
  auto* ctx = static_cast<SearchContext*>(data);
  try {
    (*ctx->c)(std::vector<double>(x, x + n), result);
  } catch (...) {
    if (!ctx->error) ctx->error = std::current_exception();
    nlopt_force_stop(ctx->opt);
  }
}

// One stage: the smoothed probability at one width, from `z`.
nlopt_result run_stage(SearchContext& ctx, std::size_t constraints, std::vector<double>& z,
                       double step, int max_evaluations, double ftol, double& value) {
  const unsigned n = static_cast<unsigned>(z.size());
  // Without constraints BOBYQA's quadratic models converge on a smooth objective where COBYLA's
  // linear ones creep (Powell 2009; see optimize/solvers.cpp); BOBYQA needs two variables.
  const nlopt_algorithm algorithm = constraints == 0 && n >= 2 ? NLOPT_LN_BOBYQA : NLOPT_LN_COBYLA;
  ctx.opt = nlopt_create(algorithm, n);
  const std::vector<double> lo(n, 0.0), hi(n, 1.0), steps(n, step);
  nlopt_set_lower_bounds(ctx.opt, lo.data());
  nlopt_set_upper_bounds(ctx.opt, hi.data());
  nlopt_set_min_objective(ctx.opt, search_objective, &ctx);
  const std::vector<double> tol(constraints, 1e-8);
  if (constraints > 0) {
    nlopt_add_inequality_mconstraint(ctx.opt, static_cast<unsigned>(constraints),
                                     search_constraints, &ctx, tol.data());
  }
  nlopt_set_initial_step(ctx.opt, steps.data());
  // 1e-4 of each variable's range (0.5 N s of a 5000 N s range) and a tenth of one sample's
  // weight in the probability: below what N samples resolve (their sampling error moves the
  // optimum by more), so a stage stops where more evaluations would only chase noise.
  nlopt_set_xtol_abs1(ctx.opt, 1e-4);
  nlopt_set_ftol_abs(ctx.opt, ftol);
  nlopt_set_maxeval(ctx.opt, max_evaluations);
  double f = 0.0;
  const nlopt_result r = nlopt_optimize(ctx.opt, z.data(), &f);
  nlopt_destroy(ctx.opt);
  ctx.opt = nullptr;
  if (ctx.error) std::rethrow_exception(ctx.error);
  value = -f;
  return r;
}

// Point i (1-based) of the Halton sequence in the first n prime bases (Halton, Numer. Math. 2,
// 1960): starts spread over the box, the same on every run.
std::vector<double> halton(int i, std::size_t n) {
  static const int primes[] = {2, 3, 5, 7, 11, 13};
  std::vector<double> z(n);
  for (std::size_t k = 0; k < n; ++k) {
    const int b = primes[k % 6];
    double f = 1.0, r = 0.0;
    for (int j = i; j > 0; j /= b) {
      f /= b;
      r += f * (j % b);
    }
    z[k] = r;
  }
  return z;
}

std::string status_text(nlopt_result r) {
  switch (r) {
    case NLOPT_SUCCESS:
    case NLOPT_XTOL_REACHED:
    case NLOPT_FTOL_REACHED:
      return "converged";
    case NLOPT_MAXEVAL_REACHED:
      return "evaluation limit of the stage reached";
    case NLOPT_ROUNDOFF_LIMITED:
      return "roundoff limited";
    default:
      return "NLopt status " + std::to_string(static_cast<int>(r));
  }
}

}  // namespace

ProbabilitySearchResult maximize_probability(const SmoothProbability& p, std::size_t constraints,
                                             const NominalConstraints& c,
                                             const std::vector<double>& start,
                                             const ProbabilitySearchOptions& options) {
  ProbabilitySearchResult out;
  out.z = start;
  SearchContext ctx;
  ctx.p = &p;
  ctx.c = &c;
  const std::size_t n = start.size();
  out.solver =
      std::string(constraints == 0 && n >= 2 ? "NLopt BOBYQA" : "NLopt COBYLA") + ", " +
      std::to_string(options.widths.size()) + " surrogate widths" +
      (options.multistart > 0 ? ", first from " + std::to_string(options.multistart + 1) + " starts"
                              : "");
  if (n == 0) {
    out.status = "no free variable";
    out.smooth = options.widths.empty() ? NAN : p(out.z, options.widths.back());
    return out;
  }
  double step = 0.1;
  for (std::size_t stage = 0; stage < options.widths.size(); ++stage) {
    ctx.width = options.widths[stage];
    std::vector<double> best = out.z;
    double best_value = -1.0;
    nlopt_result r =
        run_stage(ctx, constraints, best, step, options.max_evaluations, options.ftol, best_value);
    if (stage == 0) {
      for (int s = 1; s <= options.multistart; ++s) {
        std::vector<double> z = halton(s, n);
        double v = -1.0;
        const nlopt_result rs =
            run_stage(ctx, constraints, z, step, options.max_evaluations, options.ftol, v);
        // A start that ends violating the nominal constraints does not compete.
        std::vector<double> g(constraints);
        if (constraints > 0) c(z, g.data());
        const bool feasible = std::all_of(g.begin(), g.end(), [](double x) { return x <= 1e-6; });
        if (feasible && v > best_value) {
          best = z;
          best_value = v;
          r = rs;
        }
      }
    }
    out.z = best;
    out.smooth = best_value;
    out.status = status_text(r);
    step = std::max(0.5 * step, 0.01);
  }
  out.evaluations = ctx.evaluations;
  return out;
}

namespace {

struct ChanceContext {
  const SearchObjective* f = nullptr;
  const SmoothProbabilities* p = nullptr;
  const std::vector<ChanceConstraint>* chance = nullptr;
  const NominalConstraints* c = nullptr;
  std::size_t nominal = 0;
  double width = 0.0;
  int evaluations = 0;
  // The probabilities of the last point: COBYLA asks for the constraints at the point whose
  // objective it has just asked for, and each evaluation flies every sample.
  std::vector<double> last_z, last_p;
  double last_width = NAN;
  // The best point of the stage that meets every constraint exactly: COBYLA may end a hair
  // outside one (its constraints hold to first order in the trust region), and a design a
  // hair below the structure's mass has no mass model at all.
  std::vector<double> best_z;
  double best_f = INFINITY;
  nlopt_opt opt = nullptr;
  std::exception_ptr error;

  const std::vector<double>& probabilities(const std::vector<double>& z) {
    if (z != last_z || width != last_width) {
      ++evaluations;
      last_p = (*p)(z, width);
      last_z = z;
      last_width = width;
    }
    return last_p;
  }
};

double chance_objective(unsigned n, const double* x, double*, void* data) {
  auto* ctx = static_cast<ChanceContext*>(data);
  try {
    return (*ctx->f)(std::vector<double>(x, x + n));
  } catch (...) {
    if (!ctx->error) ctx->error = std::current_exception();
    nlopt_force_stop(ctx->opt);
    return 0.0;
  }
}

void chance_constraints(unsigned, double* result, unsigned n, const double* x, double*,
                        void* data) {
  auto* ctx = static_cast<ChanceContext*>(data);
  try {
    const std::vector<double> z(x, x + n);
    const std::vector<double>& pr = ctx->probabilities(z);
    const std::vector<ChanceConstraint>& k = *ctx->chance;
    for (std::size_t j = 0; j < k.size(); ++j) result[j] = k[j].level - pr[k[j].index];
    if (ctx->nominal > 0) (*ctx->c)(z, result + k.size());
    const std::size_t m = k.size() + ctx->nominal;
    if (std::all_of(result, result + m, [](double g) { return g <= 0.0; })) {
      const double fz = (*ctx->f)(z);
      if (fz < ctx->best_f) {
        ctx->best_f = fz;
        ctx->best_z = z;
      }
    }
  } catch (...) {
    if (!ctx->error) ctx->error = std::current_exception();
    nlopt_force_stop(ctx->opt);
  }
}

}  // namespace

ChanceSearchResult minimize_with_chance_constraints(const SearchObjective& objective,
                                                    const SmoothProbabilities& p,
                                                    const std::vector<ChanceConstraint>& chance,
                                                    std::size_t constraints,
                                                    const NominalConstraints& c,
                                                    const std::vector<double>& start,
                                                    const ProbabilitySearchOptions& options) {
  ChanceSearchResult out;
  out.z = start;
  out.solver = "NLopt COBYLA, " + std::to_string(options.widths.size()) + " surrogate widths";
  ChanceContext ctx;
  ctx.f = &objective;
  ctx.p = &p;
  ctx.chance = &chance;
  ctx.c = &c;
  ctx.nominal = constraints;
  const unsigned n = static_cast<unsigned>(start.size());
  const std::size_t m = chance.size() + constraints;
  const auto feasible_at = [&](const std::vector<double>& z) {
    std::vector<double> g(m);
    chance_constraints(0, g.data(), n, z.data(), nullptr, &ctx);
    if (ctx.error) std::rethrow_exception(ctx.error);
    return std::all_of(g.begin(), g.end(), [](double x) { return x <= 0.0; });
  };
  double step = 0.1;
  bool restarted = false, again = false;
  for (std::size_t stage = 0; stage < options.widths.size() && n > 0; ++stage) {
    ctx.width = options.widths[stage];
    ctx.opt = nlopt_create(NLOPT_LN_COBYLA, n);
    const std::vector<double> lo(n, 0.0), hi(n, 1.0), steps(n, step);
    nlopt_set_lower_bounds(ctx.opt, lo.data());
    nlopt_set_upper_bounds(ctx.opt, hi.data());
    nlopt_set_min_objective(ctx.opt, chance_objective, &ctx);
    const std::vector<double> tol(m, 1e-8);
    nlopt_add_inequality_mconstraint(ctx.opt, static_cast<unsigned>(m), chance_constraints, &ctx,
                                     tol.data());
    nlopt_set_initial_step(ctx.opt, steps.data());
    // As run_stage: 1e-4 of each variable's range, below what the samples resolve.
    nlopt_set_xtol_abs1(ctx.opt, 1e-4);
    nlopt_set_ftol_abs(ctx.opt, options.ftol);
    nlopt_set_maxeval(ctx.opt, options.max_evaluations);
    std::vector<double> z = out.z;
    double fz = 0.0;
    if (!again) {  // the restart keeps what the stage found
      ctx.best_z.clear();
      ctx.best_f = INFINITY;
    }
    again = false;
    const nlopt_result r = nlopt_optimize(ctx.opt, z.data(), &fz);
    nlopt_destroy(ctx.opt);
    ctx.opt = nullptr;
    if (ctx.error) std::rethrow_exception(ctx.error);
    // Where the stage ended, unless it ended outside a constraint and met them all elsewhere.
    std::vector<double> g(m);
    chance_constraints(0, g.data(), n, z.data(), nullptr, &ctx);
    if (ctx.error) std::rethrow_exception(ctx.error);
    const bool met = std::all_of(g.begin(), g.end(), [](double x) { return x <= 0.0; });
    if (!met && stage + 1 == options.widths.size() && !restarted) {
      // The last stage ended outside a constraint: once more from there with a fresh trust
      // region (COBYLA's linear models of the constraints are then rebuilt about the end).
      restarted = again = true;
      out.z = z;
      --stage;
      continue;
    }
    out.z = z;
    if (!met && !ctx.best_z.empty()) {
      // Repair: the point nearest the stage's end on the segment to the best point that met
      // every constraint, by bisection on "every constraint met" (8 halvings: 1/256 of it).
      const std::vector<double> good = ctx.best_z;
      double bad_t = 0.0, good_t = 1.0;
      for (int k = 0; k < 8; ++k) {
        const double t = 0.5 * (bad_t + good_t);
        std::vector<double> zt(n);
        for (unsigned q = 0; q < n; ++q) zt[q] = z[q] + t * (good[q] - z[q]);
        (feasible_at(zt) ? good_t : bad_t) = t;
      }
      for (unsigned q = 0; q < n; ++q) out.z[q] = z[q] + good_t * (good[q] - z[q]);
      if (good_t == 1.0) out.z = good;
    }
    out.status = status_text(r);
    step = std::max(0.5 * step, 0.01);
  }
  if (!options.widths.empty()) {
    ctx.width = options.widths.back();
    out.feasible = feasible_at(out.z);
    out.smooth = ctx.probabilities(out.z);
  }
  out.objective = objective(out.z);
  out.evaluations = ctx.evaluations;
  if (n == 0) out.status = "no free variable";
  return out;
}

namespace {

using Kind = Requirement::Kind;

// The McRequirements requirement a design requirement is graded as by the samples; none for
// those the samples do not grade (the launch-wind case, the structure's mass), which stay
// nominal constraints.
std::optional<McRequirements::Kind> graded_kind(const Requirement& q) {
  using G = McRequirements::Kind;
  switch (q.kind) {
    case Kind::apogee:
      return G::apogee;
    case Kind::margin_min:
    case Kind::margin_max:
      return G::static_margin;  // its one or two edges
    case Kind::min_rail_exit_speed:
      return G::rail_exit_speed;
    case Kind::max_mach:
      return G::max_mach;
    case Kind::max_acceleration:
      return G::max_acceleration;
    case Kind::min_thrust_to_weight:
      return G::thrust_to_weight;
    case Kind::launch_wind:
    case Kind::structure_mass:
      return std::nullopt;
  }
  return std::nullopt;
}

MonteCarloConfig in_loop_study(const Config& c, FlightModel model, int samples) {
  const bool chance = c.optimization.chance_constraints.any();
  const std::string what =
      chance ? "optimization.chance_constraints" : "optimization.objective max-probability";
  const std::string need =
      what + " needs a monte_carlo section with parameters (the uncertainty model whose " +
      (chance ? "probabilities it bounds)" : "probability it maximises)");
  if (!c.monte_carlo) throw InputError(c.source + ": " + need + "; the design has none");
  if (c.monte_carlo->parameters.empty() && !c.monte_carlo->aero_error) {
    throw InputError(c.source + ": " + need + "; its monte_carlo section varies nothing");
  }
  if (!c.monte_carlo->nominal.empty()) {
    throw InputError(c.source + ": " + what +
                     ": the monte_carlo section's nominal changes (monte_carlo.nominal) would "
                     "make the samples fly another design than the one optimized; remove them");
  }
  MonteCarloConfig s = *c.monte_carlo;
  s.model = model;
  s.samples = samples > 0 ? samples : c.optimization.samples;
  return s;
}

// The chance constraints of optimization.chance_constraints on McRequirements' order, `all`
// last.
std::vector<ChanceConstraint> chance_constraints_of(const ProbabilityLevels& l,
                                                    const McRequirements& g) {
  using G = McRequirements::Kind;
  std::vector<ChanceConstraint> out;
  const auto add = [&](const std::optional<double>& level, G kind) {
    if (level && g.index(kind)) out.push_back({*g.index(kind), *level});
  };
  add(l.apogee, G::apogee);
  add(l.static_margin, G::static_margin);
  add(l.rail_exit_speed, G::rail_exit_speed);
  if (l.all) out.push_back({g.size(), *l.all});
  return out;
}

}  // namespace

ProbabilityProblem::ProbabilityProblem(const Config& config, FlightModel model, int samples)
    : problem_(config),
      graded_(config.requirements),
      study_(in_loop_study(config, model, samples)) {
  layout_.requirements = graded_.size();
  for (std::size_t k = 0; k < graded_.margin_count(); ++k)
    layout_.owner.push_back(graded_.owner(k));
  chance_ = chance_constraints_of(config.optimization.chance_constraints, graded_);
  // With chance constraints, a graded requirement without a level (and not covered by `all`)
  // is still asked for: at the nominal point, as in the nominal problem.
  std::vector<bool> bounded(graded_.size(),
                            chance_.empty() || config.optimization.chance_constraints.all);
  for (const ChanceConstraint& k : chance_) {
    if (k.index < bounded.size()) bounded[k.index] = true;
  }
  const std::vector<Requirement>& q = problem_.requirements();
  for (std::size_t i = 0; i < q.size(); ++i) {
    const std::optional<McRequirements::Kind> kind = graded_kind(q[i]);
    const std::optional<std::size_t> at = kind ? graded_.index(*kind) : std::nullopt;
    if (!at || !bounded[*at]) nominal_rows_.push_back(i);
  }
  nominal_impulse_ = config.motor.total_impulse();
  nominal_liftoff_mass_ = config.mass_model().loaded().mass;
  // The sampled paths are checked once, on the nominal design (an error names the path).
  MonteCarloRunner check(config, study_);
}

Config ProbabilityProblem::sample_design(const DesignPoint& p) const {
  // design_config already sets a ballast that rounding left a hair below zero to zero.
  return problem_.design_config(p);
}

ProbabilityEstimate ProbabilityProblem::estimate(const DesignPoint& p, double width,
                                                 int threads) const {
  const std::size_t n = static_cast<std::size_t>(study_.samples);
  // Each sample's margins only (a few numbers, not the whole sample), written by the sample's
  // index as it finishes.
  const std::size_t k = graded_.margin_count();
  std::vector<double> sample_margins(n * k);
  std::vector<char> flew(n, 0);
  try {
    const MonteCarloRunner runner(sample_design(p), study_);
    std::vector<std::size_t> indices(n);
    std::iota(indices.begin(), indices.end(), std::size_t{0});
    runner.run_each(indices, threads, [&](const McSample& s) {
      if (!s.ok) return;
      graded_.margins(s.outputs, sample_margins.data() + s.index * k);
      flew[s.index] = 1;
    });
  } catch (const SimulationError&) {
    // A design that cannot be built or flown (fins past the body's end, no positive mass):
    // every sample fails, and the estimate counts nothing.
    std::fill(flew.begin(), flew.end(), 0);
  } catch (const InputError&) {
    std::fill(flew.begin(), flew.end(), 0);
  }
  const SampleMargins margins = [&](std::size_t i, double* m) {
    if (!flew[i]) return false;
    std::copy_n(sample_margins.data() + i * k, k, m);
    return true;
  };
  return estimate_probability(margins, layout_, n, width, threads);
}

double ProbabilityProblem::objective(const DesignPoint& p) const {
  const std::vector<double> z = problem_.scaled(p);
  const std::vector<std::string> names = problem_.free_names();
  double tie = 0.0;
  for (std::size_t k = 0; k < names.size() && k < z.size(); ++k) {
    if (names[k] == "fin_size") tie = kFinTieBreak * z[k];
  }
  if (problem_.config().optimization.objective == Objective::min_liftoff_mass) {
    try {
      return problem_.design_config(p).mass_model().loaded().mass / nominal_liftoff_mass_ + tie;
    } catch (const InputError&) {
      // No mass model (the parts heavier than the empty mass): the empty mass and the motor
      // stand in, as continuous as the model they replace; the constraints reject the point.
      const Config d = problem_.design_config(p);
      return (p.empty_mass + d.motor.propellant_mass()) / nominal_liftoff_mass_ + tie;
    }
  }
  return p.impulse / nominal_impulse_ + tie;
}

void ProbabilityProblem::constraints(const DesignPoint& p, double* c) const {
  try {
    const std::vector<double> rows = problem_.rows(problem_.evaluate(p));
    for (std::size_t j = 0; j < nominal_rows_.size(); ++j) c[j] = rows[nominal_rows_[j]];
  } catch (const SimulationError&) {
    for (std::size_t j = 0; j < nominal_rows_.size(); ++j) c[j] = 1.0;
  } catch (const InputError&) {
    // A mass model that cannot be built (the parts heavier than the empty mass): not a design.
    for (std::size_t j = 0; j < nominal_rows_.size(); ++j) c[j] = 1.0;
  }
}

RobustSolution solve_max_probability(const ProbabilityProblem& problem, const DesignPoint& start,
                                     SolverKind solver, int threads) {
  const auto t0 = std::chrono::steady_clock::now();
  const DesignProblem& d = problem.design();
  ProbabilitySearchOptions options;
  // With the rail elevation free the nominal optimum sits at its steepest bound and the
  // probability has several local optima: from there alone the second rocket's search ended
  // at a fresh P(all) of 32.6 %, below the 40.4 % of the rail fixed at 85 deg. The first stage
  // then also starts from 4 points spread over the box, as multistart does (42.6 %).
  const std::vector<std::string> names = d.free_names();
  const bool elevation_free = std::find(names.begin(), names.end(), "elevation") != names.end();
  if (solver == SolverKind::multistart || elevation_free) options.multistart = 4;
  options.ftol = 0.1 / problem.study().samples;
  const SmoothProbability p = [&](const std::vector<double>& z, double width) {
    return problem.estimate(d.point(z), width, threads).smooth;
  };
  const NominalConstraints c = [&](const std::vector<double>& z, double* g) {
    problem.constraints(d.point(z), g);
  };
  RobustSolution out;
  out.search = maximize_probability(p, problem.nominal_rows().size(), c, d.scaled(start), options);
  out.point = d.point(out.search.z);
  out.estimate = problem.estimate(out.point, options.widths.back(), threads);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

namespace {

// The chance-constrained search on a problem from `start` over `widths`.
ChanceSearchResult chance_search(const ProbabilityProblem& problem, const DesignPoint& start,
                                 const std::vector<double>& widths,
                                 const std::vector<ChanceConstraint>& levels, int threads) {
  const DesignProblem& d = problem.design();
  ProbabilitySearchOptions options;
  options.widths = widths;
  // COBYLA's linear models of an objective and several constraints need more points per stage
  // than the one-function search (60 ended the second rocket's stages at the limit); the objective
  // is in units of the nominal impulse, 1e-5 of it is below what the samples resolve.
  options.max_evaluations = 100;
  options.ftol = 1e-5;
  const std::size_t nr = problem.layout().requirements;
  const SmoothProbabilities p = [&, nr](const std::vector<double>& z, double width) {
    const ProbabilityEstimate e = problem.estimate(d.point(z), width, threads);
    std::vector<double> out = e.smooth_of;
    out.resize(nr, 0.0);  // a design that cannot be built: nothing met
    out.push_back(e.smooth);
    return out;
  };
  const SearchObjective f = [&](const std::vector<double>& z) {
    return problem.objective(d.point(z));
  };
  const NominalConstraints c = [&](const std::vector<double>& z, double* g) {
    problem.constraints(d.point(z), g);
  };
  return minimize_with_chance_constraints(f, p, levels, problem.nominal_rows().size(), c,
                                          d.scaled(start), options);
}

// The samples level k of the problem's chance constraints lacks at an estimate (0 when its
// count reaches the level).
double count_shortfall(const ProbabilityEstimate& e, const ChanceConstraint& k) {
  return std::max(
      0.0, k.level * static_cast<double>(e.samples) - static_cast<double>(e.met_of(k.index)));
}

double total_shortfall(const ProbabilityEstimate& e, const std::vector<ChanceConstraint>& levels) {
  double s = 0.0;
  for (const ChanceConstraint& k : levels) s += count_shortfall(e, k);
  return s;
}

}  // namespace

ChanceSolution solve_chance_constrained(const ProbabilityProblem& problem, const DesignPoint& start,
                                        int threads) {
  const auto t0 = std::chrono::steady_clock::now();
  ChanceSolution out;
  const double width = kChanceWidths.back();
  out.search = chance_search(problem, start, kChanceWidths, problem.chance(), threads);
  out.point = problem.design().point(out.search.z);
  out.estimate = problem.estimate(out.point, width, threads);
  // The search bounds the smoothed probabilities; the verdict counts the samples, and the two
  // differ by the samples within about a width of a band's edge. When the search met every
  // level (smoothed) but a level's count falls short, the level is asked again with the
  // shortfall added (plus one sample) by the whole search from the same start (from the design
  // found, the narrowest stage alone wandered off: COBYLA's first steps are a tenth of the box).
  // A repair is kept when it also meets every smoothed level and the nominal constraints and
  // lessens the shortfall; at most two. A level out of reach is not repaired: it is reported.
  std::vector<ChanceConstraint> asked = problem.chance();
  const double n = static_cast<double>(out.estimate.samples);
  for (int round = 0; round < 2 && n > 0 && out.search.feasible; ++round) {
    const double before = total_shortfall(out.estimate, problem.chance());
    if (before <= 0.0) break;
    for (std::size_t i = 0; i < asked.size(); ++i) {
      const double short_by = count_shortfall(out.estimate, problem.chance()[i]);
      if (short_by > 0.0)
        asked[i].level = std::min(1.0 - 0.5 / n, asked[i].level + (short_by + 1.0) / n);
    }
    const ChanceSearchResult again = chance_search(problem, start, kChanceWidths, asked, threads);
    out.search.evaluations += again.evaluations;
    ++out.repairs_tried;
    if (!again.feasible) break;
    const DesignPoint x = problem.design().point(again.z);
    const ProbabilityEstimate e = problem.estimate(x, width, threads);
    if (total_shortfall(e, problem.chance()) >= before) break;
    const int evaluations = out.search.evaluations;
    out.search = again;
    out.search.evaluations = evaluations;
    out.point = x;
    out.estimate = e;
    ++out.repairs;
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

Refinement6dof refine_with_6dof(const ProbabilityProblem& six, const DesignPoint& start,
                                int threads) {
  const auto t0 = std::chrono::steady_clock::now();
  Refinement6dof out;
  // The narrowest stage only: the 2DOF stages already found the region, the 6DOF samples move
  // the optimum by what the 2DOF misses (weathercocking, angle of attack).
  const double width = kChanceWidths.back();
  out.at_start = six.estimate(start, width, threads);
  if (!six.chance().empty()) {
    const ChanceSearchResult r = chance_search(six, start, {width}, six.chance(), threads);
    out.point = six.design().point(r.z);
    out.evaluations = r.evaluations;
    out.status = r.status;
  } else {
    const DesignProblem& d = six.design();
    ProbabilitySearchOptions options;
    options.widths = {width};
    options.ftol = 0.1 / six.study().samples;
    const SmoothProbability p = [&](const std::vector<double>& z, double w) {
      return six.estimate(d.point(z), w, threads).smooth;
    };
    const NominalConstraints c = [&](const std::vector<double>& z, double* g) {
      six.constraints(d.point(z), g);
    };
    const ProbabilitySearchResult r =
        maximize_probability(p, six.nominal_rows().size(), c, d.scaled(start), options);
    out.point = d.point(r.z);
    out.evaluations = r.evaluations;
    out.status = r.status;
  }
  out.estimate = six.estimate(out.point, width, threads);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace caliber
