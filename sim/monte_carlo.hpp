#pragma once
// Monte Carlo robustness runs: samples of the design under the uncertainty model, flown with
// the 2DOF or the 6DOF. Each sample's random numbers come from (seed, sample index) only, so
// results are identical bit for bit for any thread count and any split across processes.
#include <array>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lib/environment/turbulence.hpp"
#include "lib/io/config.hpp"
#include "sim/flight2d.hpp"
#include "sim/flight6d.hpp"

namespace caliber {

/// The outputs every sample records, in CSV order.
enum McOutput : int {
  kApogee,
  kApogeeTime,
  kMaxSpeed,
  kMaxAcceleration,
  kRailExitSpeed,
  kApogeeSpeed,
  kApogeeHorizontalSpeed,
  kApogeeDownrange,
  kApogeeCrossrange,
  kMarginRailExit,
  kMarginMin,
  kMarginMax,
  kMaxAlpha,
  kMaxMach,
  kThrustToWeight,  ///< the sample's average thrust over its lift-off weight
  // The landing (simulation.to_landing; NaN otherwise): launch-frame point, time since
  // ignition, the downward speed at impact.
  kLandingDownrange,
  kLandingCrossrange,
  kLandingTime,
  kLandingDescentRate,
  kMcOutputCount
};
/// The first of the outputs that exist only for flights to landing.
inline constexpr int kFirstLandingOutput = kLandingDownrange;

struct McOutputInfo {
  const char* column;  ///< CSV column, unit suffixed ("apogee_m")
  const char* label;   ///< for people
  const char* unit;
  double factor;  ///< SI value times factor = reported value (rad -> deg)
};
const std::array<McOutputInfo, kMcOutputCount>& mc_outputs();

/// One flown sample.
struct McSample {
  std::size_t index = 0;
  bool ok = false;
  std::string reason;                            ///< why it failed, in words
  std::vector<double> inputs;                    ///< sampled values (SI), in input_names() order
  std::array<double, kMcOutputCount> outputs{};  ///< SI; NaN where the flight gave none
};

/// The requirements a Monte Carlo sample is graded on (requirements.*): the one definition that
/// `caliber mc`'s probabilities and the max-probability objective (optimize/robust.hpp) share.
/// Each requirement is one or more scaled margins, >= 0 where it is met: the apogee's distance
/// inside each edge of its band in tolerances, the static margin over the ascent inside its
/// band in calibers, the other limits relative to themselves (rail-exit speed, max Mach, max
/// acceleration, thrust-to-weight). Every requirement of a single flight is graded, so "all
/// requirements together" is what it says; the launch-wind case (a design case, not a flight)
/// and the structure's mass (no sample varies the parts) are not.
class McRequirements {
 public:
  /// The requirements a sample can be graded on.
  enum class Kind {
    apogee,
    static_margin,
    rail_exit_speed,
    max_mach,
    max_acceleration,
    thrust_to_weight
  };
  explicit McRequirements(const RequirementsConfig& requirements);
  /// Requirements, in print order: "apogee within the band", "static margin within the band
  /// over the ascent", "rail-exit speed above the minimum" (when one is required), "max Mach
  /// below the limit", "max acceleration below the limit" and "thrust-to-weight above the
  /// minimum" (when required).
  std::size_t size() const { return names_.size(); }
  /// Where a requirement is in that order; none when it is not required.
  std::optional<std::size_t> index(Kind kind) const;
  const std::string& name(std::size_t i) const { return names_[i]; }
  std::size_t margin_count() const { return owner_.size(); }
  /// The requirement margin k belongs to.
  std::size_t owner(std::size_t k) const { return owner_[k]; }
  /// The margin_count() scaled margins of a successful sample's outputs (SI) into `out`.
  void margins(const std::array<double, kMcOutputCount>& outputs, double* out) const;
  /// Whether requirement i is met by margins from margins(): each of its margins >= 0 (a NaN
  /// margin is not met).
  bool met(std::size_t i, const double* margins) const;

 private:
  RequirementsConfig r_;
  std::vector<std::string> names_;
  std::vector<Kind> kinds_;
  std::vector<std::size_t> owner_;
};

class MonteCarloRunner {
 public:
  /// `design` is the configuration with the study's nominal changes applied. Every sampled
  /// path is found in the configuration schema (lib/io/config_schema.hpp); throws InputError
  /// when one cannot be varied in this design (not a number of it, not sampleable, not in use,
  /// such as aerodynamics.cd of a design whose drag is the build-up or a C_D file, or of a 6DOF
  /// study flying an aerodynamics.tables file).
  MonteCarloRunner(const Config& design, const MonteCarloConfig& study);

  /// Names of the sampled inputs ("wind.speed", ..., "aero_error.C_X" ...).
  const std::vector<std::string>& input_names() const { return input_names_; }
  /// Report units and SI factors of the inputs.
  const std::vector<std::string>& input_units() const { return input_units_; }
  const std::vector<double>& input_factors() const { return input_factors_; }

  /// The configuration of sample i (for --replay) and its aerodynamic error factors (1 + e).
  Config sample_config(std::size_t index, std::vector<double>& inputs,
                       std::array<double, 6>& aero) const;
  /// Flies sample i. Thread-safe; never throws for a failed flight (the sample records why).
  McSample run_sample(std::size_t index) const;
  /// The 6DOF vehicle of a sample configuration: its mass properties, wind and launch, the
  /// aerodynamic error factors on C_X..C_n, and a sampled C_D as the axial force (the tables'
  /// C_A is the design's constant C_D, so the factor C_D / C_D,design on C_X gives exactly the
  /// sampled C_D). With the sample's index its wind carries the sample's turbulence
  /// (wind.turbulence); without it, the mean wind.
  RigidBodyVehicle vehicle_6dof(const Config& sample, const std::array<double, 6>& aero,
                                std::optional<std::size_t> index = std::nullopt) const;
  /// The 2DOF vehicle of a sample configuration: its mass, drag, wind and launch. Of the
  /// aerodynamic error only C_X's factor applies (a point mass has no other coefficient): the
  /// drag curve is scaled by it. The index as for vehicle_6dof.
  PointMassVehicle vehicle_2dof(const Config& sample, const std::array<double, 6>& aero,
                                std::optional<std::size_t> index = std::nullopt) const;
  Flight6DOptions options_6dof() const { return options6_; }
  Flight2DOptions options_2dof() const { return options2_; }
  /// The wind of a sample configuration: its mean wind plus, with an index and
  /// wind.turbulence, the field of that sample (seeded by the study's seed and the index).
  std::shared_ptr<const WindModel> sample_wind(const Config& sample,
                                               std::optional<std::size_t> index) const;

  /// Flies the given sample indices on `threads` OpenMP threads (0: all), calling
  /// `on_done` (serialised) as each finishes. Results come back in the order of `indices`.
  /// An exception thrown by `on_done` (an output that cannot be written) stops the run: the
  /// samples not yet started are skipped and the exception is rethrown.
  std::vector<McSample> run(const std::vector<std::size_t>& indices, int threads,
                            const std::function<void(const McSample&)>& on_done) const;
  /// The same without keeping the samples: each is handed to `on_done` only (memory does
  /// not grow with the number of samples).
  void run_each(const std::vector<std::size_t>& indices, int threads,
                const std::function<void(const McSample&)>& on_done) const;

  const MonteCarloConfig& study() const { return study_; }
  const Config& design() const { return design_; }

 private:
  /// How one sampled parameter reaches a sample.
  enum class Target {
    number,           ///< a number of the design file, set through its address
    optional_number,  ///< an optional one (a given CG or inertia of the mass model)
    motor_thrust,
    motor_impulse,
    motor_burn_time,
    motor_propellant
  };
  struct Sampled {
    Target target = Target::number;
    std::size_t field = 0;  ///< index into config_numbers() (same for every copy of design_)
    double nominal = 0.0;   ///< the design's value, the mean of a distribution without one
  };
  /// A configuration to draw samples into and the addresses of its sampled numbers, resolved
  /// once per thread: finding the paths in the schema costs about a tenth of a 6DOF flight.
  struct Scratch;
  /// Draws sample `index` into the scratch configuration: every sampled number is set, the
  /// motor rebuilt when a motor value is sampled, the drag when C_D is.
  void draw(std::size_t index, Scratch& scratch, std::vector<double>& inputs,
            std::array<double, 6>& aero) const;
  McSample fly(std::size_t index, Scratch& scratch) const;
  /// run and run_each: keeps the results in `keep` (by position in indices) when given.
  void run_samples(const std::vector<std::size_t>& indices, int threads,
                   const std::function<void(const McSample&)>& on_done,
                   std::vector<McSample>* keep) const;

  Config design_;
  MonteCarloConfig study_;
  RigidBodyVehicle nominal6_;
  PointMassVehicle nominal2_;
  Flight6DOptions options6_;
  Flight2DOptions options2_;
  std::shared_ptr<const TurbulenceModel> turbulence_;  ///< built once per run (wind.turbulence)
  std::vector<Sampled> sampled_;                       ///< in the order of study_.parameters
  bool cd_sampled_ = false;
  std::vector<std::string> input_names_, input_units_;
  std::vector<double> input_factors_;
};

}  // namespace caliber
