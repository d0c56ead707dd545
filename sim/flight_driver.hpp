#pragma once
// The integration loop shared by the flight models: steps the equations of motion with the
// chosen integrator, lands exactly on the motor's breakpoints (so a thrust jump never falls
// inside a step), and locates the flight events inside the step on its dense output, so that
// every reported quantity is a smooth function of the inputs (the optimizer differentiates
// them). On the rail the rocket may come to rest (a motor that pauses) and start again; a
// state or a right-hand side that stops being finite ends the flight with the time, the phase
// and the quantity named, and an adaptive step that is not finite is retried shorter.
#include <cmath>
#include <limits>
#include <span>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>

#include "lib/core/errors.hpp"
#include "lib/core/integration.hpp"
#include "sim/flight_result.hpp"
#include "sim/integrators.hpp"

namespace caliber {

/// What the equations of motion depend on besides time and state.
struct Phase {
  bool on_rail = true;  ///< constrained to slide along the launch rail
  bool burning = true;  ///< before the last thrust breakpoint (burnout)
  /// At rest on the rail: the thrust does not overcome the weight along the rail and the
  /// friction, and the rocket does not slide back (the rail's foot holds it); the state is
  /// constant until the along-rail acceleration becomes positive.
  bool held = false;
};

/// The phase in words, for messages: "on the rail, motor burning".
inline std::string phase_words(const Phase& p) {
  std::string w = p.on_rail ? (p.held ? "at rest on the rail" : "on the rail") : "in free flight";
  return w + (p.burning ? ", motor burning" : ", after burnout");
}

enum class FlightEvent { rail_exit, burnout, max_speed, apogee };

/// Counts of the work an integration did.
struct IntegrationStats {
  int steps = 0;        ///< accepted steps
  int rejected = 0;     ///< rejected adaptive steps
  int evaluations = 0;  ///< right-hand-side evaluations (counted by the caller's system)
};

/// Throws SimulationError naming the first quantity of a flown result that is not finite, so
/// that no NaN reaches a report (an input the readers accept but the models cannot use, such
/// as a vanishing diameter in the static margin, ends the flight instead).
/// `with_margins` false: the flight has no stability model and its margins are NaN by design.
inline void require_finite_result(const FlightResult& r, std::string_view model,
                                  bool with_margins = true) {
  const std::pair<const char*, double> outputs[] = {
      {"apogee", r.apogee},
      {"apogee time", r.apogee_time},
      {"apogee speed", r.apogee_speed},
      {"apogee downrange", r.apogee_downrange},
      {"maximum speed", r.max_speed},
      {"maximum Mach number", r.max_mach},
      {"maximum acceleration", r.max_acceleration},
      {"rail-exit speed", r.rail_exit_speed},
      {"burnout altitude", r.burnout_altitude},
      {"burnout speed", r.burnout_speed},
      {"static margin at rail exit", r.static_margin_rail_exit},
      {"static margin at burnout", r.static_margin_burnout},
      {"minimum static margin", r.static_margin_min},
      {"maximum static margin", r.static_margin_max},
      {"rail-exit angle of attack", r.rail_exit_alpha}};
  for (const auto& [name, value] : outputs) {
    if (std::isfinite(value)) continue;
    if (!with_margins && std::string_view(name).find("margin") != std::string_view::npos) continue;
    std::ostringstream msg;
    msg << "the " << model << " flight reached apogee but its " << name << " is " << value
        << ": an input is outside what the models can compute with";
    throw SimulationError(msg.str(), r.apogee_time);
  }
}

/// Integrates a flight from lift-off to apogee.
///
/// System must provide: `State` (fixed-size Eigen vector);
/// `State derivative(double t, const State&, Phase) const` (not called while phase.held);
/// `double rail_travel(const State&) const` [m] and `double rail_length() const` [m];
/// `double rail_speed(const State&) const` [m/s], the signed speed along the rail, linear in
/// the state's velocity components (so that applied to a derivative it gives the along-rail
/// acceleration);
/// `double climb_rate(const State&) const` [m/s] upward;
/// `double speed_rate(const State& y, const State& dy) const`, whose sign is that of d|V|/dt;
/// `std::span<const double> breakpoints() const`, increasing times > 0 of thrust-curve
/// corners whose last element is burnout; `void normalise(State&) const`;
/// `void check(double t, const State&) const`, which throws SimulationError for a state that
/// cannot go on; and, for messages, `std::string_view model_name() const` ("2DOF") and
/// `std::string_view quantity_name(int i) const` (the state's component i in words).
///
/// Observer must provide `step(t, y, dy, phase)` (at lift-off and after every step; dy is the
/// left-hand derivative at a discontinuity), `event(FlightEvent, t, y, dy, phase)`, and
/// `sample(t, y, dy, phase)` (called every settings.output_interval when that is > 0).
/// Returns the apogee time; throws SimulationError when max_time passes first, when the
/// rocket comes to rest on the rail after burnout, or when the state or its derivative stops
/// being finite (naming the phase and the quantity); every state handed to the observer is
/// finite.
template <class System, class Observer>
double integrate_flight(const System& sys, typename System::State y, const IntegratorSettings& s,
                        Observer& obs, IntegrationStats* stats = nullptr) {
  using State = typename System::State;
  const std::span<const double> breakpoints = sys.breakpoints();
  Phase phase;
  phase.on_rail = !s.free_flight;
  phase.burning = !breakpoints.empty();
  double t = 0.0;
  std::size_t next_bp = 0;
  auto rhs = [&](double tt, const State& yy) -> State {
    if (phase.held) return State::Zero();
    return sys.derivative(tt, yy, phase);
  };
  // The along-rail acceleration at (tt, yy) if the rocket were free to slide.
  auto rail_acceleration = [&](double tt, const State& yy) {
    Phase sliding = phase;
    sliding.held = false;
    return sys.rail_speed(sys.derivative(tt, yy, sliding));
  };
  // The first component of y (or of its rate dy) that is not finite, in words; throws.
  auto require_finite = [&](double tt, const State& yy, const State& dy) {
    for (int pass = 0; pass < 2; ++pass) {
      const State& v = pass == 0 ? yy : dy;
      for (int i = 0; i < v.size(); ++i) {
        if (std::isfinite(v[i])) continue;
        std::ostringstream msg;
        msg << "the " << sys.model_name() << " state became non-finite " << phase_words(phase)
            << ": " << (pass == 0 ? "" : "the rate of change of ") << sys.quantity_name(i) << " is "
            << v[i];
        if (s.method != Integrator::dopri) {
          msg << " (fixed step " << s.step
              << " s: a shorter simulation.step or the dopri integrator may keep it finite)";
        }
        throw SimulationError(msg.str(), tt);
      }
    }
  };
  if (phase.on_rail) phase.held = !(rail_acceleration(t, y) > 0.0);

  State f = rhs(t, y);
  require_finite(t, y, f);
  State f_prev = f;
  bool have_prev = false;  // AB2 history
  double h_prev = s.step;
  double h_adaptive = s.step;
  long grid_index = 0;  // fixed-step methods keep to the grid t = n * step
  double next_sample = 0.0;
  double rest_time = 0.0;  // [s] when the rocket last came to rest on the rail
  IntegrationStats local;
  IntegrationStats& st = stats ? *stats : local;

  auto emit_samples = [&](const DenseSegment<State>& d, double t_until) {
    if (s.output_interval <= 0.0) return;
    while (next_sample <= t_until + 1e-12) {
      const State ys = d.value(next_sample);
      obs.sample(next_sample, ys, rhs(next_sample, ys), phase);
      next_sample += s.output_interval;
    }
  };
  // A rocket at rest on the rail after burnout stays there: say so now rather than at max_time.
  auto stuck_on_rail = [&]() {
    std::ostringstream msg;
    msg << "the rocket did not leave the rail: it came to rest " << sys.rail_travel(y)
        << " m along the " << sys.rail_length() << " m rail at t = " << rest_time << " s";
    if (rest_time >= breakpoints.back()) {
      msg << ", after the motor burned out at t = " << breakpoints.back() << " s";
    } else {
      msg << " and the motor burned out at t = " << breakpoints.back()
          << " s before its thrust could move it again";
    }
    return SimulationError(msg.str(), t);
  };
  obs.step(t, y, f, phase);
  if (s.output_interval > 0.0) {
    obs.sample(t, y, f, phase);
    next_sample = s.output_interval;
  }

  while (true) {
    if (t >= s.max_time) {
      if (s.free_flight) return t;
      std::ostringstream msg;
      msg << (phase.on_rail ? "the rocket did not leave the rail" : "apogee was not reached")
          << " within the simulated time of " << s.max_time << " s";
      throw SimulationError(msg.str(), t);
    }
    const double t_bp = next_bp < breakpoints.size() ? breakpoints[next_bp] : INFINITY;
    double t_end = 0.0;
    if (s.method == Integrator::dopri) {
      t_end = t + h_adaptive;
    } else {
      while ((grid_index + 1) * s.step <= t + 1e-12 * s.step) ++grid_index;
      t_end = (grid_index + 1) * s.step;
    }
    bool at_breakpoint = false;
    if (t_bp <= t_end + 1e-12 * s.step) {
      t_end = t_bp;
      at_breakpoint = true;
    }
    if (t_end > s.max_time && s.max_time > t) {
      t_end = s.max_time;
      at_breakpoint = t_bp <= t_end;
    }
    const double h = t_end - t;

    State y1, f1;
    DenseSegment<State> dense;
    if (phase.held) {
      // At rest: the state is constant; the step only looks for the instant the along-rail
      // acceleration turns positive (the thrust is continuous in time while it burns).
      y1 = y;
      f1 = f;
      dense = DenseSegment<State>::hermite(t, h, y, f, y1, f1);
      const double a1 = rail_acceleration(t_end, y);
      if (a1 > 0.0) {
        const double a0 = rail_acceleration(t, y);
        const double te = a0 > 0.0 ? t
                                   : find_root([&](double tt) { return rail_acceleration(tt, y); },
                                               t, t_end, a0, a1);
        emit_samples(dense, te - 1e-12);
        phase.held = false;
        t = te;
        f = rhs(t, y);
        require_finite(t, y, f);
        have_prev = false;
        obs.step(t, y, f, phase);
        continue;
      }
    } else if (s.method == Integrator::dopri) {
      // A system that keeps diagnostics of its right-hand sides (the 6DOF's table range) counts
      // accepted steps only: a rejected trial may pass through states the flight never reaches.
      if constexpr (requires { sys.begin_trial(); }) sys.begin_trial();
      const DopriResult<State> r = dopri_step(rhs, t, y, f, h);
      // A trial whose state or stages are not finite (a first step after rail exit that is too
      // long for the weathercocking, say) gives no error estimate: reject it like a failed one.
      const bool finite = r.y.allFinite() && r.f.allFinite();
      const double err = finite ? error_norm(r.err, y, r.y, s.tolerance)
                                : std::numeric_limits<double>::quiet_NaN();
      // Step-size control of Hairer et al. I, eq. II.4.13 (safety 0.9, factor in [0.2, 5]).
      const double factor = err == 0.0 ? 5.0 : std::clamp(0.9 * std::pow(err, -0.2), 0.2, 5.0);
      if (!(err <= 1.0)) {
        ++st.rejected;
        if constexpr (requires { sys.reject_trial(); }) sys.reject_trial();
        // A non-finite trial or estimate retries at the smallest factor.
        h_adaptive = std::isfinite(err) ? h * std::min(factor, 1.0) : 0.2 * h;
        if (h_adaptive < 1e-12) {
          if (!finite) require_finite(t_end, r.y, r.f);
          std::ostringstream msg;
          msg << "the adaptive integrator could not meet its tolerance " << phase_words(phase)
              << " (the step fell below 1e-12 s)";
          throw SimulationError(msg.str(), t);
        }
        continue;
      }
      if constexpr (requires { sys.accept_trial(); }) sys.accept_trial();
      // A step shortened to land on a breakpoint says nothing about the next one's size.
      h_adaptive = at_breakpoint ? std::max(h_adaptive, h * factor) : h * factor;
      y1 = r.y;
      f1 = r.f;
      dense = r.dense;
    } else {
      if (s.method == Integrator::rk4) {
        y1 = rk4_step(rhs, t, y, f, h);
      } else if (have_prev) {
        // Variable-step two-step Adams-Bashforth (Hairer et al. I, III.5):
        // y1 = y + h [(1 + w/2) f - (w/2) f_prev], w = h / h_prev.
        const double w = h / h_prev;
        y1 = y + h * ((1.0 + 0.5 * w) * f - (0.5 * w) * f_prev);
      } else {
        y1 = y + h * f;  // the framework's explicit Euler start
      }
      f1 = rhs(t_end, y1);
      require_finite(t_end, y1, f1);
      dense = DenseSegment<State>::hermite(t, h, y, f, y1, f1);
    }
    ++st.steps;

    if (phase.on_rail && !phase.held) {
      const double g0 = sys.rail_travel(y) - sys.rail_length();
      const double g1 = sys.rail_travel(y1) - sys.rail_length();
      if (g1 >= 0.0 && g0 < 0.0) {
        const double te = find_root(
            [&](double tt) { return sys.rail_travel(dense.value(tt)) - sys.rail_length(); }, t,
            t_end, g0, g1);
        State ye = dense.value(te);
        sys.normalise(ye);
        emit_samples(dense, te - 1e-12);
        const State fe = rhs(te, ye);
        require_finite(te, ye, fe);
        obs.event(FlightEvent::rail_exit, te, ye, fe, phase);
        phase.on_rail = false;
        t = te;
        y = ye;
        f = rhs(t, y);
        require_finite(t, y, f);
        have_prev = false;
        obs.step(t, y, f, phase);
        continue;
      }
      // The rocket slowed to rest on the rail within the step (thrust below the weight along
      // the rail and the friction): stop it where its along-rail speed is zero. A speed a
      // round-off below zero just after starting again is not a stop while it accelerates.
      const double v0 = sys.rail_speed(y);
      const double v1 = sys.rail_speed(y1);
      if (v1 < 0.0 && (v0 > 0.0 || !(rail_acceleration(t_end, y1) > 0.0))) {
        const double te =
            v0 > 0.0 ? find_root([&](double tt) { return sys.rail_speed(dense.value(tt)); }, t,
                                 t_end, v0, v1)
                     : t;
        State ye = dense.value(te);
        sys.normalise(ye);
        emit_samples(dense, te - 1e-12);
        phase.held = true;
        t = te;
        y = ye;
        f = rhs(t, y);
        require_finite(t, y, f);
        rest_time = t;
        have_prev = false;
        obs.step(t, y, f, phase);
        if (!phase.burning) throw stuck_on_rail();
        continue;
      }
    } else if (!phase.on_rail) {
      const double v0 = sys.speed_rate(y, f);
      const double v1 = sys.speed_rate(y1, f1);
      if (v0 > 0.0 && v1 <= 0.0) {
        const double te =
            find_root([&](double tt) { return sys.speed_rate(dense.value(tt), dense.rate(tt)); }, t,
                      t_end, v0, v1);
        const State ye = dense.value(te);
        const State fe = rhs(te, ye);
        require_finite(te, ye, fe);
        obs.event(FlightEvent::max_speed, te, ye, fe, phase);
      }
      const double c0 = sys.climb_rate(y);
      const double c1 = sys.climb_rate(y1);
      if (!s.free_flight && c0 > 0.0 && c1 <= 0.0) {
        const double te =
            find_root([&](double tt) { return sys.climb_rate(dense.value(tt)); }, t, t_end, c0, c1);
        State ye = dense.value(te);
        sys.normalise(ye);
        emit_samples(dense, te - 1e-12);
        const State fe = rhs(te, ye);
        require_finite(te, ye, fe);
        obs.event(FlightEvent::apogee, te, ye, fe, phase);
        if (s.output_interval > 0.0) obs.sample(te, ye, fe, phase);
        return te;
      }
    }

    emit_samples(dense, t_end);
    h_prev = h;
    f_prev = f;
    have_prev = true;
    t = t_end;
    y = y1;
    sys.normalise(y);
    f = f1;
    sys.check(t, y);
    if (at_breakpoint) {
      ++next_bp;
      if (next_bp == breakpoints.size()) {
        obs.step(t, y, f, phase);  // left-hand values: the last instant with thrust
        obs.event(FlightEvent::burnout, t, y, f, phase);
        const State f_left = f;
        phase.burning = false;
        if (phase.held) throw stuck_on_rail();
        f = rhs(t, y);
        require_finite(t, y, f);
        have_prev = false;  // the thrust jump breaks the multistep history
        if (!phase.on_rail && sys.speed_rate(y, f_left) > 0.0 && sys.speed_rate(y, f) <= 0.0) {
          obs.event(FlightEvent::max_speed, t, y, f, phase);
        }
      }
    }
    obs.step(t, y, f, phase);
  }
}

}  // namespace caliber
