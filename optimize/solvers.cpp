#include "optimize/solvers.hpp"

#include <nlopt.h>

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>

#include "lib/core/errors.hpp"

namespace caliber {
namespace {

// Evaluations with gradients are cached by point: NLopt asks for the objective and each
// constraint set separately at the same x, Ipopt for f, grad f, g and its Jacobian.
struct Cache {
  const DesignProblem* problem = nullptr;
  std::vector<double> z;
  double f = 0.0;
  std::vector<double> c, grad, jac;
  bool have_gradient = false;
  int calls = 0;

  void at(const double* x, bool gradient) {
    const std::size_t n = static_cast<std::size_t>(problem->dimension());
    const bool same = !z.empty() && std::equal(z.begin(), z.end(), x);
    if (same && (have_gradient || !gradient)) return;
    z.assign(x, x + n);
    ++calls;
    if (gradient) {
      f = problem->fitness_gradient(z, c, grad, jac);
    } else {
      f = problem->fitness(z, c);
    }
    have_gradient = gradient;
  }
};

struct NloptContext {
  Cache cache;
  nlopt_opt opt = nullptr;
  std::exception_ptr error;
  std::vector<int> eq, ineq;  // constraint indices
};

template <class F>
double guarded(NloptContext* ctx, F&& f) {
  try {
    return f();
  } catch (...) {
    if (!ctx->error) ctx->error = std::current_exception();
    nlopt_force_stop(ctx->opt);
    return std::numeric_limits<double>::quiet_NaN();
  }
}

double nlopt_objective(unsigned n, const double* x, double* grad, void* data) {
  auto* ctx = static_cast<NloptContext*>(data);
  return guarded(ctx, [&] {
    ctx->cache.at(x, grad != nullptr);
    if (grad) std::copy(ctx->cache.grad.begin(), ctx->cache.grad.begin() + n, grad);
    return ctx->cache.f;
  });
}

template <bool kEquality>
void nlopt_constraints(unsigned m, double* result, unsigned n, const double* x, double* grad,
                       void* data) {
  auto* ctx = static_cast<NloptContext*>(data);
  guarded(ctx, [&] {
    ctx->cache.at(x, grad != nullptr);
    const std::vector<int>& idx = kEquality ? ctx->eq : ctx->ineq;
    for (unsigned i = 0; i < m; ++i) {
      const std::size_t row = static_cast<std::size_t>(idx[i]);
      result[i] = ctx->cache.c[row];
      if (grad) {
        for (unsigned k = 0; k < n; ++k) grad[i * n + k] = ctx->cache.jac[row * n + k];
      }
    }
    return 0.0;
  });
}

std::string nlopt_status(nlopt_result r) {
  switch (r) {
    case NLOPT_SUCCESS:
      return "success";
    case NLOPT_STOPVAL_REACHED:
      return "stop value reached";
    case NLOPT_FTOL_REACHED:
      return "converged (objective tolerance reached)";
    case NLOPT_XTOL_REACHED:
      return "converged (variable tolerance reached)";
    case NLOPT_MAXEVAL_REACHED:
      return "stopped: evaluation limit reached";
    case NLOPT_MAXTIME_REACHED:
      return "stopped: time limit reached";
    case NLOPT_FAILURE:
      return "failed (generic failure)";
    case NLOPT_INVALID_ARGS:
      return "failed: invalid arguments";
    case NLOPT_OUT_OF_MEMORY:
      return "failed: out of memory";
    case NLOPT_ROUNDOFF_LIMITED:
      return "stopped: roundoff limited progress";
    case NLOPT_FORCED_STOP:
      return "stopped by an error in an evaluation";
    default:
      return "unknown status";
  }
}

SolverResult run_nlopt(const DesignProblem& p, nlopt_algorithm algorithm,
                       const std::vector<double>& start) {
  const unsigned n = static_cast<unsigned>(p.dimension());
  NloptContext ctx;
  ctx.cache.problem = &p;
  for (std::size_t i = 0; i < p.constraints().size(); ++i) {
    (p.constraints()[i].equality ? ctx.eq : ctx.ineq).push_back(static_cast<int>(i));
  }
  // A problem with bounds alone (phase one) goes to BOBYQA when a derivative-free method is
  // asked for: COBYLA's linear models creep on a smooth objective (Powell, "The BOBYQA
  // algorithm for bound constrained optimization without derivatives", 2009: quadratic
  // models), and stop short of the minimum within thousands of evaluations.
  if (algorithm == NLOPT_LN_COBYLA && p.constraints().empty()) algorithm = NLOPT_LN_BOBYQA;
  ctx.opt = nlopt_create(algorithm, n);
  const std::vector<double> lo = p.lower(), hi = p.upper();
  nlopt_set_lower_bounds(ctx.opt, lo.data());
  nlopt_set_upper_bounds(ctx.opt, hi.data());
  nlopt_set_min_objective(ctx.opt, nlopt_objective, &ctx);
  const std::vector<double> eq_tol(ctx.eq.size(), 1e-8), ineq_tol(ctx.ineq.size(), 1e-8);
  if (!ctx.eq.empty()) {
    nlopt_add_equality_mconstraint(ctx.opt, static_cast<unsigned>(ctx.eq.size()),
                                   nlopt_constraints<true>, &ctx, eq_tol.data());
  }
  if (!ctx.ineq.empty()) {
    nlopt_add_inequality_mconstraint(ctx.opt, static_cast<unsigned>(ctx.ineq.size()),
                                     nlopt_constraints<false>, &ctx, ineq_tol.data());
  }
  nlopt_set_xtol_rel(ctx.opt, 1e-9);
  nlopt_set_ftol_rel(ctx.opt, 1e-12);
  const bool derivative_free = algorithm == NLOPT_LN_COBYLA || algorithm == NLOPT_LN_BOBYQA;
  nlopt_set_maxeval(ctx.opt, derivative_free ? 3000 : 300);
  if (derivative_free) {
    std::vector<double> step(n, 0.05);
    nlopt_set_initial_step(ctx.opt, step.data());
  }
  std::vector<double> x = start;
  double f = 0.0;
  const nlopt_result r = nlopt_optimize(ctx.opt, x.data(), &f);
  nlopt_destroy(ctx.opt);
  if (ctx.error) std::rethrow_exception(ctx.error);
  SolverResult out;
  out.z = x;
  out.status =
      (algorithm == NLOPT_LN_BOBYQA ? "BOBYQA on the bounds-only problem: " : "") + nlopt_status(r);
  out.solver_converged = r > 0;
  out.iterations = ctx.cache.calls;
  return out;
}

// Ipopt's TNLP interface for the same problem: dense Jacobian, limited-memory Hessian.
class DesignTnlp : public Ipopt::TNLP {
 public:
  DesignTnlp(const DesignProblem& p, std::vector<double> start) : p_(p), start_(std::move(start)) {
    cache_.problem = &p;
  }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac, Ipopt::Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = p_.dimension();
    m = static_cast<Ipopt::Index>(p_.constraints().size());
    nnz_jac = n * m;
    nnz_h = 0;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* xl, Ipopt::Number* xu, Ipopt::Index m,
                       Ipopt::Number* gl, Ipopt::Number* gu) override {
    const auto lo = p_.lower(), hi = p_.upper();
    for (Ipopt::Index i = 0; i < n; ++i) {
      xl[i] = lo[static_cast<std::size_t>(i)];
      xu[i] = hi[static_cast<std::size_t>(i)];
    }
    for (Ipopt::Index i = 0; i < m; ++i) {
      gl[i] = p_.constraints()[static_cast<std::size_t>(i)].equality ? 0.0 : -2e19;
      gu[i] = 0.0;
    }
    return true;
  }
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool, Ipopt::Number*,
                          Ipopt::Number*, Ipopt::Index, bool, Ipopt::Number*) override {
    if (init_x) std::copy(start_.begin(), start_.begin() + n, x);
    return true;
  }
  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    return guard([&] {
      cache_.at(x, false);
      f = cache_.f;
    });
  }
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* g) override {
    return guard([&] {
      cache_.at(x, true);
      std::copy(cache_.grad.begin(), cache_.grad.begin() + n, g);
    });
  }
  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index m,
              Ipopt::Number* g) override {
    return guard([&] {
      cache_.at(x, false);
      std::copy(cache_.c.begin(), cache_.c.begin() + m, g);
    });
  }
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Index,
                  Ipopt::Index* rows, Ipopt::Index* cols, Ipopt::Number* values) override {
    if (!values) {
      for (Ipopt::Index i = 0; i < m; ++i) {
        for (Ipopt::Index k = 0; k < n; ++k) {
          rows[i * n + k] = i;
          cols[i * n + k] = k;
        }
      }
      return true;
    }
    return guard([&] {
      cache_.at(x, true);
      std::copy(cache_.jac.begin(), cache_.jac.begin() + n * m, values);
    });
  }
  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    solution_.assign(x, x + n);
  }

  std::vector<double> solution_;
  std::exception_ptr error_;
  Cache cache_;

 private:
  template <class F>
  bool guard(F&& f) {
    try {
      f();
      return true;
    } catch (...) {
      if (!error_) error_ = std::current_exception();
      return false;  // Ipopt stops and reports an evaluation error
    }
  }
  const DesignProblem& p_;
  std::vector<double> start_;
};

std::string ipopt_status(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
      return "converged (optimal solution found)";
    case Ipopt::Solved_To_Acceptable_Level:
      return "converged to an acceptable level";
    case Ipopt::Infeasible_Problem_Detected:
      return "infeasible problem detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "stopped: search direction too small";
    case Ipopt::Diverging_Iterates:
      return "failed: diverging iterates";
    case Ipopt::User_Requested_Stop:
      return "stopped on request";
    case Ipopt::Feasible_Point_Found:
      return "feasible point found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "stopped: iteration limit reached";
    case Ipopt::Restoration_Failed:
      return "failed: restoration phase failed";
    case Ipopt::Error_In_Step_Computation:
      return "failed: error in step computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "stopped: time limit reached";
    case Ipopt::Invalid_Number_Detected:
      return "stopped by an error in an evaluation";
    default:
      return "failed (Ipopt status " + std::to_string(static_cast<int>(s)) + ")";
  }
}

SolverResult run_ipopt(const DesignProblem& p, const std::vector<double>& start) {
  Ipopt::SmartPtr<DesignTnlp> nlp = new DesignTnlp(p, start);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetNumericValue("tol", 1e-9);
  // Finite-difference gradients carry noise of ~1e-10: the strict test may never pass where
  // the iterates have stopped moving; then the acceptable level (1e-7) for 3 iterations ends
  // the solve instead of the iteration limit.
  app->Options()->SetNumericValue("acceptable_tol", 1e-7);
  app->Options()->SetIntegerValue("acceptable_iter", 3);
  app->Options()->SetNumericValue("constr_viol_tol", 1e-8);
  app->Options()->SetIntegerValue("max_iter", 200);
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  if (app->Initialize() != Ipopt::Solve_Succeeded)
    throw SimulationError("Ipopt could not be initialised", 0.0);
  const Ipopt::ApplicationReturnStatus status =
      app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
  if (nlp->error_) std::rethrow_exception(nlp->error_);
  SolverResult out;
  out.z = nlp->solution_.empty() ? start : nlp->solution_;
  out.status = ipopt_status(status);
  out.solver_converged =
      status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  out.iterations = nlp->cache_.calls;
  return out;
}

}  // namespace

std::string solver_name(SolverKind s) {
  switch (s) {
    case SolverKind::slsqp:
      return "NLopt SLSQP (gradient-based)";
    case SolverKind::cobyla:
      return "NLopt COBYLA (derivative-free)";
    case SolverKind::multistart:
      return "multi-start NLopt SLSQP (global)";
    case SolverKind::ipopt:
      return "Ipopt (interior point, limited-memory BFGS)";
  }
  return "unknown";
}

SolverResult solve_design(const DesignProblem& p, SolverKind solver) {
  const auto t0 = std::chrono::steady_clock::now();
  const long evals0 = p.evaluations();
  SolverResult out;
  switch (solver) {
    case SolverKind::slsqp:
      out = run_nlopt(p, NLOPT_LD_SLSQP, p.start());
      break;
    case SolverKind::cobyla:
      out = run_nlopt(p, NLOPT_LN_COBYLA, p.start());
      break;
    case SolverKind::ipopt:
      out = run_ipopt(p, p.start());
      break;
    case SolverKind::multistart: {
      // SLSQP from the nominal design and the 2^n points at 1/4 and 3/4 of each range; the
      // feasible result with the best objective wins (the least violation if none is).
      std::vector<std::vector<double>> starts{p.start()};
      const int nf = p.free_variables();
      for (int mask = 0; mask < (1 << nf); ++mask) {
        std::vector<double> z = p.start();
        for (int k = 0; k < nf; ++k) z[static_cast<std::size_t>(k)] = (mask >> k) & 1 ? 0.75 : 0.25;
        starts.push_back(z);
      }
      bool have = false;
      double best_f = 0.0, best_v = 0.0;
      int calls = 0;
      for (const auto& z0 : starts) {
        SolverResult r;
        try {
          r = run_nlopt(p, NLOPT_LD_SLSQP, z0);
        } catch (const SimulationError&) {
          continue;  // a start whose flight fails; the others go on
        }
        calls += r.iterations;
        std::vector<double> c;
        const double f = p.fitness(r.z, c);
        double v = 0.0;
        for (std::size_t i = 0; i < c.size(); ++i) {
          v = std::max(v, p.constraints()[i].equality ? std::abs(c[i]) : c[i]);
        }
        const bool better =
            !have || (v <= 1e-6 && (best_v > 1e-6 || f < best_f)) || (best_v > 1e-6 && v < best_v);
        if (better) {
          out = r;
          best_f = f;
          best_v = v;
          have = true;
        }
      }
      if (!have) throw SimulationError("no start of the multi-start search could be flown", 0.0);
      out.iterations = calls;
      out.status = "best of " + std::to_string(starts.size()) + " SLSQP starts: " + out.status;
      break;
    }
  }
  out.solver = solver_name(solver);
  out.point = p.point(out.z);
  out.objective = p.fitness(out.z, out.constraints);
  out.evaluations = p.evaluations() - evals0;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

double worst_violation(const DesignProblem& p, const std::vector<double>& c) {
  double v = 0.0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    v = std::max(v, p.constraints()[i].equality ? std::abs(c[i]) : c[i]);
  }
  return v;
}

DesignSolution solve_requirements(const Config& config, SolverKind solver,
                                  const ProblemOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  DesignSolution out;
  long flights = 0;
  const DesignProblem first(config, options);
  out.result = solve_design(first, solver);
  flights += out.result.evaluations;
  // A solver that cannot meet the constraints returns an arbitrary point; the optimum is
  // taken only where every constraint holds to 1e-5 of its scale (1 mm of apogee).
  if (worst_violation(first, out.result.constraints) > 1e-5) {
    // Phase one: the least violation over the bounds alone.
    ProblemOptions one = options;
    one.formulation = Formulation::least_violation;
    const DesignProblem p1(config, one);
    SolverResult r1 = solve_design(p1, solver);
    flights += r1.evaluations;
    const DesignEvaluation e1 = p1.evaluate(r1.point);
    const std::vector<double> rows = p1.rows(e1);
    out.violations.assign(rows.size(), 0.0);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const bool target = p1.requirements()[i].sense == Requirement::Sense::target;
      out.violations[i] = target ? std::abs(rows[i]) : std::max(rows[i], 0.0);
    }
    out.violation = r1.objective;
    out.phase_one = r1;
    // Phase two: the objective among the minimisers, i.e. with each requirement relaxed by
    // its phase-one violation (plus 1e-5 of its scale, so that the feasible set has an
    // interior the solvers can work in); where phase one found no violation, the problem was
    // feasible and this is the plain optimum from a better start.
    ProblemOptions two = options;
    two.start = r1.point;
    if (r1.objective > 1e-10) {
      two.relaxation.assign(rows.size(), 0.0);
      for (std::size_t i = 0; i < rows.size(); ++i) {
        if (!p1.requirements()[i].physical && out.violations[i] > 1e-6) {
          two.relaxation[i] = out.violations[i] + 1e-5;
        }
      }
    }
    const DesignProblem p2(config, two);
    SolverResult r2 = solve_design(p2, solver);
    flights += r2.evaluations;
    // A phase two that cannot hold even the relaxed limits keeps phase one's design.
    if (worst_violation(p2, r2.constraints) > 1e-4 && !two.relaxation.empty()) {
      r2.point = r1.point;
      r2.status = "phase two did not converge (" + r2.status + "); phase one's design kept";
    }
    out.result = r2;
    out.least_violation = r1.objective > 1e-10;
  }
  const DesignEvaluation e = first.evaluate(out.result.point);
  out.feasible = true;
  const std::vector<Requirement>& req = first.requirements();
  for (const Requirement& q : req) out.feasible &= q.met(q.value(e));
  out.evaluations = flights + 1;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace caliber
