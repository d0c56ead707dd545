#include "sim/flight6d.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "lib/core/errors.hpp"
#include "lib/core/units.hpp"
#include "sim/frames.hpp"

namespace caliber {
namespace {

using State13 = Eigen::Matrix<double, 13, 1>;  // r_I (0-2), v_B (3-5), q_BI (6-9), w_B (10-12)

// Air data and loads at one instant, shared by the equations of motion and the outputs.
struct AirData {
  Eigen::Matrix3d t_bi;
  Eigen::Vector3d v_air;  // [m/s] air-relative velocity, body axes
  double speed, alpha, beta, mach, dynamic_pressure, height;
};

class RigidBody6D {
 public:
  using State = State13;

  RigidBody6D(const RigidBodyVehicle& v, bool free_flight, TableRangePolicy policy)
      : v_(v),
        policy_(policy),
        ref_(v.tables->reference()),
        cos_el_(std::cos(v.launch.rail_elevation)),
        sin_el_(std::sin(v.launch.rail_elevation)),
        rail_dir_(std::cos(v.launch.rail_heading) * std::cos(v.launch.rail_elevation),
                  std::sin(v.launch.rail_heading) * std::cos(v.launch.rail_elevation),
                  -std::sin(v.launch.rail_elevation)) {
    if (!free_flight) {
      if (v.motor.is_constant_thrust()) {
        breakpoints_.push_back(v.motor.burn_time());
      } else {
        for (const ThrustPoint& p : v.motor.points()) {
          if (p.time > 0.0) breakpoints_.push_back(p.time);
        }
      }
    }
  }

  AirData air_data(const State& y) const {
    AirData a;
    const Quaternion q = y.segment<4>(6);
    a.t_bi = dcm_from_quaternion(q);
    a.height = -y[2];
    const Eigen::Vector3d wind_b =
        v_.wind ? Eigen::Vector3d(a.t_bi * v_.wind->velocity(a.height)) : Eigen::Vector3d::Zero();
    a.v_air = y.segment<3>(3) - wind_b;
    a.speed = a.v_air.norm();
    // alpha = atan2(w_a, u_a), beta = asin(v_a / V) (docs/models.md).
    a.alpha = std::atan2(a.v_air.z(), a.v_air.x());
    a.beta = a.speed > 0.0 ? std::asin(std::clamp(a.v_air.y() / a.speed, -1.0, 1.0)) : 0.0;
    const AirState air = v_.launch.atmosphere.at(v_.launch.site_altitude + a.height);
    a.mach = a.speed / air.speed_of_sound;
    a.dynamic_pressure = 0.5 * air.density * a.speed * a.speed;
    return a;
  }

  MassState mass_at(double t, const Phase& phase) const {
    return v_.mass.at(phase.burning || !breakpoints_.empty() ? v_.motor.burned_fraction(t) : 1.0);
  }

  // The equations of motion of docs/models.md: aerodynamics from the 17 tables with the
  // moment transfer from the tables' reference centre to the current CG, thrust along body
  // x, gravity along inertial +Z, Euler's equations for principal axes.
  State derivative(double t, const State& y, Phase phase) const {
    const AirData a = air_data(y);
    const MassState m = mass_at(t, phase);
    const double thrust = phase.burning ? v_.motor.thrust(t) : 0.0;
    const Eigen::Vector3d v = y.segment<3>(3);
    const Eigen::Vector3d w = y.segment<3>(10);
    const Eigen::Vector3d g_b = v_.launch.gravity * a.t_bi.col(2);
    const Quaternion q = y.segment<4>(6);
    State dy;
    dy.segment<3>(0) = a.t_bi.transpose() * v;
    const double qs = a.dynamic_pressure * ref_.area;
    MachSlopes sl;
    const CoefficientSet c = v_.tables->evaluate(a.alpha, a.beta, a.mach, sl);
    const double ca = c[kCA] - (phase.burning ? v_.tables->power_on_ca_reduction(a.mach) : 0.0);
    if (phase.on_rail) {
      // Attitude frozen on the rail: only the along-rail acceleration, with dynamic friction,
      // and no sliding back while the thrust is below the weight along the rail.
      const double fx = -qs * ca * v_.aero_factor[0];
      // The driver holds the rocket at rest while this is not positive (Phase::held).
      const double accel = (fx + thrust) / m.mass - v_.launch.gravity * sin_el_ -
                           v_.launch.rail_friction * v_.launch.gravity * cos_el_;
      dy.segment<3>(3) << accel, 0.0, 0.0;
      dy.segment<4>(6).setZero();
      dy.segment<3>(10).setZero();
      return dy;
    }
    check_range(t, a);
    const double V = std::max(a.speed, 1e-9);
    const double k_long = 0.5 * ref_.length / V, k_lat = 0.5 * ref_.lateral_length / V;
    const double damp = v_.damping ? 1.0 : 0.0;
    const double p_hat = w.x() * k_lat * damp, q_hat = w.y() * k_long * damp,
                 r_hat = w.z() * k_lat * damp;
    // The tables hold moments and rate derivatives about their reference centre x_R, with the
    // angles of attack of the air data at the CG. Moving to the CG (docs/models.md, the
    // moment transfer): the static moment takes the force's lever arm, CLM + CN d, d =
    // (x_CG - x_R)/c; a pitch rate is a different local angle at x_R than at the CG,
    // alpha_R = alpha_CG - 2 d q_hat, so with the static slopes CN_a, CLM_a at alpha = 0:
    //   CN_q,CG = CN_q - 2 d CN_a,   CLM_q,CG = CLM_q + d CN_q - 2 d CLM_a - 2 d^2 CN_a,
    //   CLM_ad,CG = CLM_ad + d CN_ad,
    // and the yaw plane alike with CY_b = -CN_a, CLN_b = -CLM_a c/l (axial symmetry). The
    // flight is then the same for any table reference centre.
    const double arm_long = (m.cg - ref_.moment_reference) / ref_.length;
    const double arm_lat = (m.cg - ref_.moment_reference) / ref_.lateral_length;
    const double cn_q = c[kCNq] - 2.0 * arm_long * sl.cn_alpha;
    const double clm_q = c[kCLMq] + arm_long * c[kCNq] - 2.0 * arm_long * sl.clm_alpha -
                         2.0 * arm_long * arm_long * sl.cn_alpha;
    const double clm_ad = c[kCLMad] + arm_long * c[kCNad];
    const double cln_b = -sl.clm_alpha * ref_.length / ref_.lateral_length;
    const double cy_r = c[kCYr] - 2.0 * arm_lat * sl.cn_alpha;
    const double cln_r = c[kCLNr] + arm_lat * c[kCYr] + 2.0 * arm_lat * cln_b -
                         2.0 * arm_lat * arm_lat * sl.cn_alpha;
    const auto& f = v_.aero_factor;
    const double cx = -(ca + c[kCAq] * q_hat) * f[0];
    const double cz0 = -(c[kCN] + cn_q * q_hat);
    const double cy0 = c[kCY] + c[kCYp] * p_hat + cy_r * r_hat;
    // alpha-dot needs the current u-dot and w-dot, which depend on alpha-dot through the
    // CN_alphadot term: w-dot = w-dot_0 + k alpha-dot is linear, so
    // alpha-dot = (u_a w-dot_a0 - w_a u-dot_a) / (u_a^2 + w_a^2 - u_a k) exactly, with the
    // air-relative rates v-dot_a = v-dot + w x wind_B (a constant wind turns in body axes).
    // The mirrored sideslip rate, beta-dot = (u_a v-dot_a - v_a u-dot_a) / (u_a^2 + v_a^2),
    // is solved the same way from v-dot.
    const Eigen::Vector3d wind_b = v - a.v_air;
    // d/dt of T_BI W(h): the body's rotation (-w x wind_B) and, for a wind that varies with
    // height (shear, a profile, turbulence), T_BI dW/dh times the climb rate.
    Eigen::Vector3d wind_rate = w.cross(wind_b);
    if (v_.wind) wind_rate -= a.t_bi * (v_.wind->gradient(a.height) * -dy[2]);
    const double u_dot = w.z() * v.y() - w.y() * v.z() + (qs * cx + thrust) / m.mass + g_b.x();
    const double ua = a.v_air.x(), va = a.v_air.y(), wa = a.v_air.z();
    const double w_dot0 = w.y() * v.x() - w.x() * v.y() + qs * cz0 * f[2] / m.mass + g_b.z();
    const double k_w = -qs * f[2] * c[kCNad] * k_long * damp / m.mass;
    const double den_a = ua * ua + wa * wa - ua * k_w;
    const double alpha_dot =
        std::abs(den_a) > 1e-9
            ? (ua * (w_dot0 + wind_rate.z()) - wa * (u_dot + wind_rate.x())) / den_a
            : 0.0;
    const double ad_hat = alpha_dot * k_long * damp;
    double bd_hat = 0.0;
    if (v_.betadot_by_symmetry) {
      const double v_dot0 = w.x() * v.z() - w.z() * v.x() + qs * cy0 * f[1] / m.mass + g_b.y();
      const double k_v = -qs * f[1] * c[kCNad] * k_lat * damp / m.mass;
      const double den_b = ua * ua + va * va - ua * k_v;
      const double beta_dot =
          std::abs(den_b) > 1e-9
              ? (ua * (v_dot0 + wind_rate.y()) - va * (u_dot + wind_rate.x())) / den_b
              : 0.0;
      bd_hat = beta_dot * k_lat * damp;
    }
    const double cz = (cz0 - c[kCNad] * ad_hat) * f[2];
    const double cy = (cy0 - c[kCNad] * bd_hat) * f[1];
    const double cl =
        (c[kCLL] + c[kCLLp] * p_hat + c[kCLLr] * r_hat + sl.cll_delta * v_.cant_offset) * f[3];
    const double cm = (c[kCLM] + c[kCN] * arm_long + clm_q * q_hat + clm_ad * ad_hat) * f[4];
    const double cn = (c[kCLN] + c[kCY] * arm_lat + c[kCLNp] * p_hat + cln_r * r_hat -
                       (c[kCLMad] + arm_lat * c[kCNad]) * bd_hat) *
                      f[5];
    const double L = qs * ref_.lateral_length * cl;
    const double M = qs * ref_.length * cm;
    const double N = qs * ref_.lateral_length * cn;
    dy[3] = u_dot;
    dy[4] = w.x() * v.z() - w.z() * v.x() + qs * cy / m.mass + g_b.y();
    dy[5] = w.y() * v.x() - w.x() * v.y() + qs * cz / m.mass + g_b.z();
    const double p = w.x(), qq = w.y(), r = w.z();
    dy[6] = 0.5 * (-p * q[1] - qq * q[2] - r * q[3]);
    dy[7] = 0.5 * (p * q[0] + r * q[2] - qq * q[3]);
    dy[8] = 0.5 * (qq * q[0] - r * q[1] + p * q[3]);
    dy[9] = 0.5 * (r * q[0] + qq * q[1] - p * q[2]);
    const Eigen::Vector3d& I = m.inertia;
    dy[10] = ((I.y() - I.z()) * qq * r + L) / I.x();
    dy[11] = ((I.z() - I.x()) * p * r + M) / I.y();
    dy[12] = ((I.x() - I.y()) * p * qq + N) / I.z();
    return dy;
  }

  double rail_travel(const State& y) const { return y.segment<3>(0).dot(rail_dir_); }
  // Body x lies along the rail while the attitude is frozen on it.
  double rail_speed(const State& y) const { return y[3]; }
  double rail_length() const { return v_.launch.rail_length; }
  std::string_view model_name() const { return "6DOF"; }
  std::string_view quantity_name(int i) const {
    static constexpr const char* kNames[] = {
        "the north position",    "the east position",     "the down position",
        "the body-x velocity u", "the body-y velocity v", "the body-z velocity w",
        "the quaternion's q0",   "the quaternion's q1",   "the quaternion's q2",
        "the quaternion's q3",   "the roll rate p",       "the pitch rate q",
        "the yaw rate r"};
    return kNames[i];
  }
  double climb_rate(const State& y) const {
    return -(dcm_from_quaternion(y.segment<4>(6)).transpose() * y.segment<3>(3)).z();
  }
  double speed_rate(const State& y, const State& dy) const {
    return y.segment<3>(3).dot(dy.segment<3>(3));  // d|v|^2/dt / 2: rotation adds nothing
  }
  std::span<const double> breakpoints() const { return breakpoints_; }
  void normalise(State& y) const {
    const double n = y.segment<4>(6).norm();
    drift_ = std::max(drift_, std::abs(n - 1.0));
    y.segment<4>(6) /= n;
  }
  double quaternion_drift() const { return drift_; }
  void check(double t, const State& y) const {
    if (!y.allFinite())
      throw SimulationError("the 6DOF state became non-finite (NaN or infinity)", t);
    if (v_.launch.site_altitude - y[2] > Atmosphere::kMaxAltitude) {
      throw SimulationError("the rocket climbed above the top of the standard atmosphere model", t);
    }
  }

  const RigidBodyVehicle& vehicle() const { return v_; }

  // Counts a right-hand side beyond the tables' grid (or stops the flight, by the policy).
  // Inside a Dormand-Prince trial the 'fail' policy waits for the step to be accepted: a
  // rejected trial may pass through states the flight never reaches (issue 13).
  void check_range(double t, const AirData& a) const {
    const AeroTables::Excursion e = v_.tables->excursion(a.alpha, a.beta, a.mach);
    if (!e.any()) return;
    if (policy_ == TableRangePolicy::fail) {
      if (!in_trial_) throw SimulationError(range_message(a.alpha, a.beta, a.mach), t);
      if (!pending_) pending_ = PendingExcursion{t, a.alpha, a.beta, a.mach};
      return;
    }
    ++range_.evaluations;
    range_.alpha = std::max(range_.alpha, e.alpha);
    range_.beta = std::max(range_.beta, e.beta);
    if (e.mach > 0.0) range_.mach = std::max(range_.mach, a.mach);
  }
  std::string range_message(double alpha, double beta, double mach) const {
    std::ostringstream msg;
    msg << "the flight left the aerodynamic tables (alpha " << rad_to_deg(alpha) << " deg, beta "
        << rad_to_deg(beta) << " deg, Mach " << mach << "; the grid covers alpha "
        << rad_to_deg(v_.tables->alpha().front()) << " to " << rad_to_deg(v_.tables->alpha().back())
        << " deg, beta " << rad_to_deg(v_.tables->beta().front()) << " to "
        << rad_to_deg(v_.tables->beta().back()) << " deg, Mach up to " << v_.tables->mach().back()
        << "); the table-range policy is 'fail'";
    return msg.str();
  }
  struct RangeCount {
    long evaluations = 0;
    double alpha = 0.0, beta = 0.0, mach = 0.0;
  };
  const RangeCount& range() const { return range_; }
  // Dormand-Prince trials (sim/flight_driver.hpp): a rejected one leaves no count behind, an
  // accepted one that left the tables stops a flight under the 'fail' policy.
  void begin_trial() const {
    range_before_trial_ = range_;
    pending_.reset();
    in_trial_ = true;
  }
  void reject_trial() const {
    range_ = range_before_trial_;
    pending_.reset();
    in_trial_ = false;
  }
  void accept_trial() const {
    in_trial_ = false;
    if (!pending_) return;
    const PendingExcursion p = *pending_;
    pending_.reset();
    throw SimulationError(range_message(p.alpha, p.beta, p.mach), p.t);
  }

 private:
  const RigidBodyVehicle& v_;
  TableRangePolicy policy_;
  mutable RangeCount range_;  // diagnostics only; one system per flight
  mutable RangeCount range_before_trial_;
  struct PendingExcursion {
    double t, alpha, beta, mach;
  };
  mutable std::optional<PendingExcursion> pending_;  // 'fail' inside a trial, not yet accepted
  mutable bool in_trial_ = false;
  AeroReference ref_;
  double cos_el_, sin_el_;
  Eigen::Vector3d rail_dir_;
  std::vector<double> breakpoints_;
  mutable double drift_ = 0.0;  // diagnostics only; one system per flight, not shared
};

class Recorder6D {
 public:
  Recorder6D(const RigidBody6D& sys, const Flight6DOptions& o, std::vector<Trajectory6DSample>& out)
      : sys_(sys), options_(o), out_(out) {}

  double margin(double t, const AirData& a, const Phase& phase) const {
    const RigidBodyVehicle& v = sys_.vehicle();
    if (v.stability.empty()) return NAN;
    const double alpha_t = std::acos(std::clamp(std::cos(a.alpha) * std::cos(a.beta), -1.0, 1.0));
    const double burned =
        phase.burning || !sys_.breakpoints().empty() ? v.motor.burned_fraction(t) : 1.0;
    return v.stability.at(alpha_t, a.mach, burned);
  }

  // [rad/s] Natural frequency of the pitch oscillation at this instant with frozen
  // coefficients, omega^2 = q S CN_alpha (x_cp - x_cg) / I_y, the corrective moment per radian
  // over the transverse inertia (Mandell, Caporaso & Bengen, "Topics in Advanced Model
  // Rocketry", 1973, ch. 3); 0 where the design is not statically stable or unknown.
  double pitch_frequency(double t, const AirData& a, const Phase& phase) const {
    const RigidBodyVehicle& v = sys_.vehicle();
    if (v.stability.empty()) return 0.0;
    const double burned =
        phase.burning || !sys_.breakpoints().empty() ? v.motor.burned_fraction(t) : 1.0;
    const double arm = v.stability.at(0.0, a.mach, burned) * v.diameter;  // [m]
    const double k = a.dynamic_pressure * v.tables->reference().area *
                     v.tables->slopes(a.mach).cn_alpha * arm / v.mass.at(burned).inertia.y();
    return k > 0.0 ? std::sqrt(k) : 0.0;
  }

  void step(double t, const State13& y, const State13& dy, const Phase& phase) {
    const AirData a = sys_.air_data(y);
    FlightResult& f = r.flight;
    const double speed = y.segment<3>(3).norm();
    if (speed > f.max_speed) {
      f.max_speed = speed;
      f.max_speed_time = t;
    }
    f.max_mach = std::max(f.max_mach, a.mach);
    // Kinematic acceleration magnitude: v-dot_B + w x v_B.
    const Eigen::Vector3d accel = dy.segment<3>(3) + y.segment<3>(10).cross(y.segment<3>(3));
    f.max_acceleration = std::max(f.max_acceleration, accel.norm());
    if (phase.on_rail) return;
    const double alpha_t = std::acos(std::clamp(std::cos(a.alpha) * std::cos(a.beta), -1.0, 1.0));
    r.max_alpha = std::max(r.max_alpha, alpha_t);
    const double sm = margin(t, a, phase);
    if (!std::isnan(sm)) {
      f.static_margin_min = std::min(f.static_margin_min, sm);
      f.static_margin_max = std::max(f.static_margin_max, sm);
    }
    // A fixed step longer than 2/omega (a third of the period) does not resolve the pitch
    // oscillation: RK4 is unstable beyond |h omega| = 2.83 on the imaginary axis and AB2
    // everywhere on it (Hairer & Wanner II, IV.2), so a growth after that is the integrator's.
    // The first such instant is kept: later states may already be the instability's.
    const IntegratorSettings& s = options_.integrator;
    if (s.method != Integrator::dopri && unresolved_time_ < 0.0) {
      const double omega = pitch_frequency(t, a, phase);
      if (s.step * omega > 2.0) {
        unresolved_time_ = t;
        unresolved_omega_ = omega;
      }
    }
    if (a.speed > 15.0 && alpha_t > options_.tumble_alpha) {
      std::ostringstream msg;
      if (unresolved_time_ >= 0.0) {
        msg << "the integration became unstable, not the rocket: its angle of attack reached "
            << rad_to_deg(alpha_t) << " deg at " << a.speed
            << " m/s, but from t = " << unresolved_time_ << " s on the fixed step of " << s.step
            << " s is too long for its pitch oscillation (natural period "
            << 2.0 * kPi / unresolved_omega_ << " s there; a step below " << 2.0 / unresolved_omega_
            << " s keeps the integration stable, a tenth of the period makes it accurate): "
               "use a shorter simulation.step or the dopri integrator";
        throw SimulationError(msg.str(), t);
      }
      msg << "the rocket tumbles: its angle of attack reached " << rad_to_deg(alpha_t) << " deg at "
          << a.speed << " m/s";
      if (!std::isnan(sm)) msg << " (static margin " << sm << " calibers there";
      if (!std::isnan(sm) && sm < 0.0)
        msg << ": the centre of pressure is ahead of the CG, the design is statically unstable";
      if (!std::isnan(sm)) msg << ")";
      throw SimulationError(msg.str(), t);
    }
  }

  void event(FlightEvent e, double t, const State13& y, const State13& dy, const Phase& phase) {
    FlightResult& f = r.flight;
    const Eigen::Vector3d v_i = dcm_from_quaternion(y.segment<4>(6)).transpose() * y.segment<3>(3);
    switch (e) {
      case FlightEvent::rail_exit: {
        f.rail_exit_time = t;
        f.rail_exit_speed = y.segment<3>(3).norm();
        const AirData a = sys_.air_data(y);
        f.rail_exit_alpha = std::acos(std::clamp(std::cos(a.alpha) * std::cos(a.beta), -1.0, 1.0));
        f.static_margin_rail_exit = margin(t, a, phase);
        f.static_margin_min = f.static_margin_max = f.static_margin_rail_exit;
        break;
      }
      case FlightEvent::burnout:
        f.burnout_time = t;
        f.burnout_altitude = -y[2];
        f.burnout_speed = y.segment<3>(3).norm();
        f.static_margin_burnout = margin(t, sys_.air_data(y), phase);
        break;
      case FlightEvent::max_speed:
        step(t, y, dy, phase);
        break;
      case FlightEvent::apogee:
        step(t, y, dy, phase);
        f.apogee = -y[2];
        f.apogee_time = t;
        f.apogee_speed = v_i.norm();
        f.apogee_downrange = y[0];
        r.apogee_crossrange = y[1];
        r.apogee_horizontal_speed = std::hypot(v_i.x(), v_i.y());
        r.apogee_position = y.segment<3>(0);
        r.apogee_velocity = v_i;
        break;
    }
  }

  void sample(double t, const State13& y, const State13&, const Phase& phase) {
    if (!options_.record_trajectory) return;
    const AirData a = sys_.air_data(y);
    const EulerAngles e = euler_from_quaternion(y.segment<4>(6));
    out_.push_back({t, y.segment<3>(0), a.t_bi.transpose() * y.segment<3>(3), e.psi, e.theta, e.phi,
                    y.segment<3>(10), a.alpha, a.beta, a.mach, a.dynamic_pressure,
                    margin(t, a, phase), phase.on_rail});
  }

  Flight6DResult r;

 private:
  const RigidBody6D& sys_;
  const Flight6DOptions& options_;
  std::vector<Trajectory6DSample>& out_;
  double unresolved_time_ = -1.0;  // [s] first instant the fixed step exceeds 2 / omega
  double unresolved_omega_ = 0.0;  // [rad/s] omega there
};

void check_vehicle(const RigidBodyVehicle& v) {
  if (!v.tables) throw SimulationError("the 6DOF needs aerodynamic tables", 0.0);
  if (!(v.mass.empty().mass > 0.0) || !(v.mass.loaded().mass > 0.0)) {
    throw SimulationError("the mass must be positive", 0.0);
  }
  if (!(v.mass.loaded().inertia.minCoeff() > 0.0) || !(v.mass.empty().inertia.minCoeff() > 0.0)) {
    throw SimulationError("the moments of inertia must be positive", 0.0);
  }
}

// Integrates from y and collects the outputs; common to rail launches and free flights.
Flight6DOutput integrate(const RigidBody6D& sys, const State13& y, const Flight6DOptions& options,
                         bool free_flight) {
  Flight6DOutput out;
  Recorder6D rec(sys, options, out.trajectory);
  IntegratorSettings s = options.integrator;
  s.free_flight = free_flight;
  if (!options.record_trajectory) s.output_interval = 0.0;
  IntegrationStats stats;
  integrate_flight(sys, y, s, rec, &stats);
  out.result = rec.r;
  out.result.flight.steps = stats.steps;
  out.result.quaternion_drift = sys.quaternion_drift();
  out.result.max_mach_beyond_tables = sys.range().mach;
  out.result.max_alpha_beyond_tables = sys.range().alpha;
  out.result.max_beta_beyond_tables = sys.range().beta;
  out.result.table_range_evaluations = sys.range().evaluations;
  return out;
}

}  // namespace

RigidBodyVehicle RigidBodyVehicle::from_config(const Config& c) {
  RigidBodyVehicle v;
  v.motor = c.motor;
  v.mass = c.mass_model();
  v.diameter = c.rocket.diameter;
  if (!c.aero.tables_file.empty()) {
    v.tables = std::make_shared<const AeroTables>(AeroTables::read(c.aero.tables_file));
    v.stability = StaticMarginModel(*v.tables, c.rocket.diameter, v.mass);
  } else {
    const SemiEmpiricalAero aero = aero_model(c);
    // The axial force follows the configured drag (a constant C_D or a C_D(Mach) file), as in
    // the 2DOF; with `cd: build-up` it is the model's own drag build-up.
    const DragCurve* axial = c.aero.drag_source == DragSource::build_up ? nullptr : &c.aero.drag;
    v.tables = std::make_shared<const AeroTables>(
        aero.tables(c.aero.grid, c.aero.moment_reference, axial));
    v.stability = StaticMarginModel(aero, v.mass);
  }
  v.wind = c.wind_model();
  v.launch = LaunchConditions::from_config(c);
  // The body's drag in the descent: the configured power-off C_D(Mach), or the build-up's.
  const DragCurve body =
      c.aero.drag_source == DragSource::build_up ? aero_model(c).drag_curve() : c.aero.drag;
  v.recovery = recovery_from_config(c, std::make_shared<const DragCurve>(body));
  return v;
}

Flight6DOptions Flight6DOptions::from_config(const SimulationConfig& sim) {
  Flight6DOptions o;
  o.integrator = sim.integrator_settings();
  o.to_landing = sim.to_landing;
  return o;
}

Flight6DOutput fly_6dof(const RigidBodyVehicle& vehicle, const Flight6DOptions& options) {
  check_vehicle(vehicle);
  vehicle.launch.require_liftoff(vehicle.motor.max_thrust(), vehicle.mass.loaded().mass);
  RigidBody6D sys(vehicle, false, options.table_range);
  State13 y = State13::Zero();
  y.segment<4>(6) =
      quaternion_from_euler(vehicle.launch.rail_heading, vehicle.launch.rail_elevation, 0.0);
  Flight6DOutput out = integrate(sys, y, options, false);
  Flight6DResult& r = out.result;
  r.flight.liftoff_mass = vehicle.mass.loaded().mass;
  require_finite_result(r.flight, "6DOF", !vehicle.stability.empty());
  r.above_atmosphere_data = height_above_atmosphere_data(vehicle.launch, r.flight.apogee);
  r.above_wind_data = height_above_wind_data(vehicle.wind.get(), r.flight.apogee);
  if (options.to_landing) {
    if (!vehicle.recovery) {
      throw SimulationError("the flight to landing needs the vehicle's recovery system",
                            r.flight.apogee_time);
    }
    DescentStart start;
    start.time = r.flight.apogee_time;
    start.position = r.apogee_position;
    start.velocity = r.apogee_velocity;
    start.mass = vehicle.mass.at(vehicle.motor.burned_fraction(start.time)).mass;
    DescentOutput d = fly_to_landing(*vehicle.recovery, vehicle.launch, vehicle.wind, start,
                                     options.integrator, options.record_trajectory);
    r.descent = d.result;
    out.descent_track = std::move(d.track);
  }
  return out;
}

Flight6DOutput fly_6dof_free(const RigidBodyVehicle& vehicle, const Flight6DOptions& options,
                             const FreeFlightStart& start) {
  check_vehicle(vehicle);
  RigidBody6D sys(vehicle, true, options.table_range);
  State13 y = State13::Zero();
  y[2] = -start.altitude;
  y.segment<3>(3) << start.speed * std::cos(start.alpha) * std::cos(start.beta),
      start.speed * std::sin(start.beta),
      start.speed * std::sin(start.alpha) * std::cos(start.beta);
  y.segment<4>(6) << 1.0, 0.0, 0.0, 0.0;
  y.segment<3>(10) = start.rates;
  return integrate(sys, y, options, true);
}

}  // namespace caliber
