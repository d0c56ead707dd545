#pragma once
// The one configuration type of caliber: read once from YAML, checked once, all SI.
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lib/aero/aero_model.hpp"
#include "lib/aero/aero_tables.hpp"
#include "lib/aero/airframe.hpp"
#include "lib/aero/drag.hpp"
#include "lib/core/integration.hpp"
#include "lib/core/random.hpp"
#include "lib/core/units.hpp"
#include "lib/environment/atmosphere.hpp"
#include "lib/environment/turbulence.hpp"
#include "lib/environment/wind.hpp"
#include "lib/io/atmosphere_file.hpp"
#include "lib/mass/mass_model.hpp"
#include "lib/mass/mass_properties.hpp"
#include "lib/propulsion/motor.hpp"

namespace caliber {

/// A measured atmosphere or wind file (lib/io/atmosphere_file.hpp: a CSV profile or a
/// University of Wyoming sounding) as the design file names it, read once on load.
struct MeasuredFile {
  std::string file;                            ///< absolute path
  std::shared_ptr<const AtmosphereData> data;  ///< its contents (filled on load)
  /// The same when they name the same file: the data follow from it.
  bool operator==(const MeasuredFile& other) const { return file == other.file; }
};

struct SiteConfig {
  double altitude = 0.0;              ///< [m] above mean sea level
  double temperature_offset = 0.0;    ///< [K] ISA + offset (or added to the measured profile)
  double gravity = kStandardGravity;  ///< [m/s^2]
  std::optional<double> latitude;     ///< [rad] geodetic, for maps (KML) only
  std::optional<double> longitude;    ///< [rad] east positive, for maps (KML) only
  /// A measured atmosphere (temperature and pressure against altitude) instead of ISA.
  std::optional<MeasuredFile> atmosphere;
  bool operator==(const SiteConfig&) const = default;
};

struct RailConfig {
  /// [m] the rail's length; without rail guides on the rocket, the travel until it is free
  double length = 0.0;
  double elevation = 0.0;  ///< [rad] above the horizon
  double friction = 0.0;   ///< dynamic friction coefficient
  /// [rad] direction the rail points, clockwise from true north: the launch frame's X axis
  std::optional<double> azimuth;
  bool operator==(const RailConfig&) const = default;
};

/// How the mean wind varies with height (lib/environment/wind.hpp).
enum class WindModelKind { constant, power_law, logarithmic, profile };

/// Continuous turbulence of the Monte Carlo samples (lib/environment/turbulence.hpp).
struct TurbulenceConfig {
  TurbulenceSpectrum spectrum = TurbulenceSpectrum::dryden;
  /// A named intensity, or (when `sigma` is set) that intensity for every component.
  TurbulenceSeverity intensity = TurbulenceSeverity::light;
  std::optional<double> sigma;  ///< [m/s]
  double top = 10000.0;         ///< [m] above the site: the field is generated up to here
  /// The settings of lib/environment for a site altitude [m].
  TurbulenceSettings settings(double site_altitude) const;
  bool operator==(const TurbulenceConfig&) const = default;
};

struct WindConfig {
  WindModelKind model = WindModelKind::constant;
  double speed = 0.0;  ///< [m/s] constant, or at reference_height (power-law, logarithmic)
  /// [rad] direction it blows toward, from the rail direction to the right (when `from` is
  /// not given)
  double heading = 0.0;
  /// [rad] direction it blows FROM, clockwise from true north (needs rail.azimuth)
  std::optional<double> from;
  double reference_height = 10.0;  ///< [m] above the site, where `speed` is measured
  double exponent = 0.0;           ///< power law's a
  double roughness = 0.0;          ///< [m] logarithmic law's z0
  std::optional<double> top;       ///< [m] above the site: the law holds its value above
  MeasuredFile profile;  ///< model profile: speed and direction against height (else empty)
  std::optional<TurbulenceConfig> turbulence;

  /// [rad] the launch-frame heading (blowing toward, from X toward Y) for a rail azimuth.
  double launch_heading(std::optional<double> rail_azimuth) const;
  bool operator==(const WindConfig&) const = default;
};

/// What brings a parachute out (sim/descent.hpp DeploymentTrigger).
enum class DeployEvent { apogee, delay, altitude };

struct ParachuteConfig {
  std::string name;
  double cd_area = 0.0;  ///< [m^2] C_D times the canopy's reference area, fully open
  DeployEvent deploy = DeployEvent::apogee;
  double delay = 0.0;               ///< [s] after apogee (deploy: delay)
  double altitude = 0.0;            ///< [m] above the site, descending (deploy: altitude)
  double opening_time = 0.0;        ///< [s] deployment to full inflation
  double inflation_exponent = 1.0;  ///< n of the inflation law (Knacke)
  std::string released_by;          ///< the parachute whose deployment cuts this one away
  bool operator==(const ParachuteConfig&) const = default;
};

/// Recovery: the parachutes and the body's own drag during the descent (sim/descent.hpp).
struct RecoveryConfig {
  double attitude_factor = 1.0;  ///< multiplies the body's zero-lift drag area
  std::vector<ParachuteConfig> parachutes;
  bool operator==(const RecoveryConfig&) const = default;
};

/// A uniform wall of the airframe's shells.
struct WallConfig {
  double thickness = 0.0;  ///< [m]
  double density = 0.0;    ///< [kg/m^3]
  bool operator==(const WallConfig&) const = default;
};

struct NoseConfig {
  NoseShape shape = NoseShape::ogive;
  double length = 0.0;             ///< [m]
  double parameter = 0.0;          ///< shape parameter where the shape has one (see NoseShape)
  std::optional<WallConfig> wall;  ///< its shell's wall (default: rocket.mass.walls.nose)
  std::optional<double> mass;      ///< [kg] its shell's mass instead of a wall
  bool operator==(const NoseConfig&) const = default;
};

/// A set of identical flat fins, resolved to trapezoidal dimensions.
struct FinConfig : FinSet {
  bool flush_aft = false;  ///< position follows the aft end of the last tube (written as 'aft')
  std::optional<double> density;  ///< [kg/m^3] plate material (default: rocket.mass.fin_density)
  std::optional<double> mass;     ///< [kg] the whole set, instead of a density
  bool operator==(const FinConfig&) const = default;
};

/// One body part of the general form: a tube or a conical transition.
struct BodyPartConfig {
  bool transition = false;
  std::string name;
  double length = 0.0;             ///< [m]
  double fore_diameter = 0.0;      ///< [m] a tube's diameter; default: the diameter before it
  double aft_diameter = 0.0;       ///< [m] a transition's (a tube's: its diameter)
  std::optional<WallConfig> wall;  ///< its shell's wall (default: rocket.mass.walls.body)
  std::optional<double> mass;      ///< [kg] its shell's mass instead of a wall
  bool operator==(const BodyPartConfig&) const = default;
};

/// Rail buttons or a launch lug: the aft one sets the rail travel; with their size they add
/// their drag.
struct RailGuidesConfig {
  double fore = 0.0;               ///< [m] fore button (lug front) aft of the nose tip
  double aft = 0.0;                ///< [m] aft button (lug rear) aft of the nose tip
  std::optional<double> height;    ///< [m] how far a button stands off the body
  std::optional<double> diameter;  ///< [m] button (or lug) outer diameter
  bool operator==(const RailGuidesConfig&) const = default;
};

/// How a component's mass is spread (lib/mass/shapes.hpp).
enum class ComponentShape { point, cylinder, hollow_cylinder, tube };

/// One dry part of the mass budget as the design file gives it.
struct MassComponentConfig {
  std::string name;
  MassRole role = MassRole::equipment;
  double mass = 0.0;  ///< [kg]
  ComponentShape shape = ComponentShape::point;
  double position = 0.0;               ///< [m] fore end aft of the nose tip (point: its CG)
  double length = 0.0;                 ///< [m] (not for points)
  double diameter = 0.0;               ///< [m] outer (not for points)
  double inner_diameter = 0.0;         ///< [m] hollow cylinder only
  std::optional<double> roll_inertia;  ///< [kg m^2] about its CG, instead of its shape's
  std::optional<double>
      pitch_inertia;  ///< [kg m^2] about its CG (yaw alike), instead of its shape's
  bool operator==(const MassComponentConfig&) const = default;
};

/// Given values of one mass state (the published framework's inputs); absent ones follow from
/// the components.
struct StateConfig {
  std::optional<double> cg;     ///< [m] aft of the nose tip
  std::optional<double> roll;   ///< [kg m^2]
  std::optional<double> pitch;  ///< [kg m^2] about the CG
  std::optional<double> yaw;    ///< [kg m^2] about the CG
  bool operator==(const StateConfig&) const = default;
};

/// The mass model's inputs (lib/mass/mass_model.hpp has the rules).
struct MassConfig {
  double empty = 0.0;  ///< [kg] everything but the propellant (default: the parts' sum)
  EmptyMassAdjust adjust = EmptyMassAdjust::structure;
  double ballast_position = 0.0;                   ///< [m] adjust: ballast
  std::optional<WallConfig> nose_wall, body_wall;  ///< shells from the airframe's shape
  std::optional<double> fin_density;               ///< [kg/m^3] fins from their planform
  std::vector<MassComponentConfig> components;
  StateConfig loaded, dry;  ///< given values at ignition and at burnout
  bool operator==(const MassConfig&) const = default;
};

/// The airframe in one of two forms. The simple form: one body diameter, the overall length,
/// the nose, one fin set and an optional boattail. The general form (`body` given): the nose,
/// body parts of any diameter (tubes and conical transitions) and several fin sets (the first
/// is `fins`, the others `more_fins`). Both resolve `diameter` (the largest: the reference
/// length), `length` and `boattail_length` (what lies aft of the last tube, so that the fins'
/// 'aft' position is the aft end of the last tube in both).
struct RocketConfig {
  double diameter = 0.0;  ///< [m] body outer diameter, the reference length
  double length = 0.0;    ///< [m] nose tip to aft end
  NoseConfig nose;
  FinConfig fins;                      ///< the first fin set: the one the optimizer sizes
  double boattail_length = 0.0;        ///< [m] 0 = none (general form: aft of the last tube)
  double boattail_aft_diameter = 0.0;  ///< [m] (general form: the aft diameter)
  std::vector<BodyPartConfig> body;    ///< the general form's body parts (empty: simple form)
  std::vector<FinConfig> more_fins;    ///< the general form's fin sets after the first
  std::optional<RailGuidesConfig> rail_buttons, launch_lug;  ///< at most one of them
  double roughness = 20e-6;  ///< [m] equivalent sand roughness of the surface
  MassConfig mass;

  bool general_form() const { return !body.empty(); }
  double reference_area() const;  ///< [m^2] pi d^2 / 4
  /// The outer shape as the physics takes it: nose, body sections, fin sets, rail guides.
  Airframe airframe() const;
  /// The rail guides, if any (buttons or lug).
  const RailGuidesConfig* guides() const {
    return rail_buttons ? &*rail_buttons : launch_lug ? &*launch_lug : nullptr;
  }
  bool operator==(const RocketConfig&) const = default;
};

/// Whether a motor's curve may be rescaled to another total impulse.
enum class MotorScaling {
  fixed,   ///< the motor as it is (a commercial motor from a file)
  thrust,  ///< a motor to be designed of this curve's shape: thrust scaled, burn time kept
  time,    ///< a motor to be designed of this curve's shape: time axis stretched, thrust kept
};

/// A hollow cylindrical grain as the design file gives it.
struct GrainConfig {
  double outer_diameter = 0.0;  ///< [m]
  double core_diameter = 0.0;   ///< [m] at ignition
  double length = 0.0;          ///< [m]
  double aft_offset = 0.0;      ///< [m] grain aft face ahead of the motor's aft end
  bool operator==(const GrainConfig&) const = default;
};

/// A commercial motor to be chosen from a catalog (motor.catalog): which folder, which motors
/// the team considers and what fits the airframe. The design's own motor stays the "motor to
/// be designed" of the requirement derivation.
struct MotorCatalogConfig {
  std::string folder;              ///< a folder of .eng/.rse files; empty: the shipped catalog
  std::string classes;             ///< impulse classes, "K..M" (empty: every class)
  std::string impulse;             ///< total impulse range, "4000..8000Ns" (empty: any)
  std::optional<double> diameter;  ///< [m] the motor mount's diameter (absent: any that fits)
  /// [m] longest motor the mount takes (absent: the body aft of the nose)
  std::optional<double> max_length;
  int top = 1;  ///< candidates flown in the 6DOF (the winner and runners-up)
  bool operator==(const MotorCatalogConfig&) const = default;
};

/// How the motor was specified, so that it can be rebuilt for a new impulse and written back.
struct MotorConfig {
  std::string file;                 ///< RASP .eng file (absolute path), empty for constant thrust
  std::optional<double> thrust;     ///< [N] constant thrust, as given
  std::optional<double> burn_time;  ///< [s]
  std::optional<double> total_impulse;         ///< [N s] (a curve from a file is scaled to it)
  std::optional<double> propellant_mass;       ///< [kg]
  std::optional<double> isp;                   ///< [s]
  MotorScaling scaling = MotorScaling::fixed;  ///< a curve from a file; constant thrust scales
  double nozzle_exit_diameter = 0.0;           ///< [m] fills part of the base while burning
  double position = 0.0;              ///< [m] the motor's aft end (nozzle exit) aft of the nose tip
  bool position_aft = true;           ///< position follows the rocket's aft end
  std::optional<double> case_mass;    ///< [kg] dry mass (file: total - propellant of its header)
  std::optional<double> case_length;  ///< [m] (file: its header)
  std::optional<double> case_diameter;     ///< [m] (file: its header)
  std::optional<GrainConfig> grain;        ///< (default: a solid grain filling the case)
  std::optional<double> structural_ratio;  ///< case / (case + propellant) of a motor to design
  /// Choose a commercial motor instead (optimize, design).
  std::optional<MotorCatalogConfig> catalog;

  /// A motor whose total impulse the design may choose: constant thrust, or a curve with
  /// scaling thrust or time.
  bool designable() const { return file.empty() || scaling != MotorScaling::fixed; }
  bool operator==(const MotorConfig&) const = default;
};

/// Where the zero-lift drag coefficient comes from.
enum class DragSource {
  constant,  ///< aerodynamics.cd: a number
  build_up,  ///< aerodynamics.cd: build-up (caliber's component drag model)
  file,      ///< aerodynamics.cd_file: a C_D(Mach) CSV (RASAero, OpenRocket exports)
};

/// The grid of the 17 tables as the design file gives it (symmetric alpha and beta ranges).
struct AeroGridSpec {
  int alpha_points = 20;
  double alpha_max = deg_to_rad(20.0);  ///< [rad]
  int beta_points = 30;
  double beta_max = deg_to_rad(20.0);  ///< [rad]
  std::vector<double> mach;            ///< increasing
  /// The grid: alpha and beta equally spaced in [-max, max] (beta 0 alone for one point).
  AeroGrid grid() const;
  bool operator==(const AeroGridSpec&) const = default;
};

struct AeroConfig {
  DragSource drag_source = DragSource::constant;
  double cd = 0.3;                            ///< the constant C_D (drag_source constant)
  std::string cd_file;                        ///< absolute path when drag_source == file
  DragCurve drag = DragCurve::constant(0.3);  ///< resolved for the constant and file sources
  Interference interference = Interference::slender_body;
  double moment_reference = 0.0;  ///< [m] aft of the nose tip; the tables' CRM
  std::string tables_file;        ///< 17-table file for the 6DOF (empty: computed)
  AeroGridSpec grid_spec;
  AeroGrid grid;  ///< resolved from grid_spec
  bool operator==(const AeroConfig&) const = default;
};

/// A competition's or the framework's rules for the static margin and the launch
/// (requirements.preset); the keys given in the file override the preset's values.
enum class RulePreset {
  framework,              ///< the published framework: 1 to 2 cal over the ascent
  spaceport_america_cup,  ///< >= 2 cal nominal, >= 1.5 cal from rail departure, 30.5 m/s, T/W 5
  launch_canada,          ///< >= max(1.5 cal, 10 % of the length), <= 6 cal
  none,                   ///< only what the file gives
};

struct RequirementsConfig {
  RulePreset preset = RulePreset::framework;
  double apogee = 3000.0;           ///< [m] above the site
  double apogee_tolerance = 100.0;  ///< [m]
  /// [calibers] the linear (alpha -> 0) margin over the ascent, rail exit to apogee, stays
  /// within [static_margin_min, static_margin_max] (no upper limit when absent).
  double static_margin_min = 1.0;
  std::optional<double> static_margin_max = 2.0;
  /// [calibers] the margin at rail exit at the launch wind's angle of attack must stay above
  /// this (the wind case; default: static_margin_min).
  double launch_wind_margin = 1.0;
  /// [m/s] the launch-wind limit (largest cross wind keeping the rail-exit margin above
  /// launch_wind_margin) must reach this; absent: computed and reported, not required.
  std::optional<double> min_launch_wind;
  std::optional<double> min_rail_exit_speed;   ///< [m/s]
  std::optional<double> min_thrust_to_weight;  ///< average thrust over the lift-off weight
  double max_mach = 0.8;                       ///< at most 3 (the default tables reach 1.2x it)
  std::optional<double> max_acceleration;      ///< [m/s^2]
  /// Probability of meeting every requirement the Monte Carlo check must show.
  double min_probability = 0.9;
  double payload_mass = 0.0;             ///< [kg]
  std::optional<double> landing_radius;  ///< [m] P(landing within it of the site) is reported
  bool operator==(const RequirementsConfig&) const = default;
};

/// Which flight model a command flies.
enum class FlightModel { point_mass_2dof, rigid_body_6dof };

struct SimulationConfig {
  FlightModel model = FlightModel::point_mass_2dof;
  Integrator integrator = Integrator::rk4;
  double step = 0.01;             ///< [s]
  double tolerance = 1e-8;        ///< relative, per step (dopri)
  double max_time = 300.0;        ///< [s]
  double output_interval = 0.05;  ///< [s]
  bool to_landing = false;        ///< fly the descent after apogee (recovery, wind) to landing
  /// The integrator settings of a flight with these values.
  IntegratorSettings integrator_settings() const;
  bool operator==(const SimulationConfig&) const = default;
};

enum class Objective { min_impulse, min_liftoff_mass, robust, max_probability };
enum class SolverKind { slsqp, cobyla, multistart, ipopt };
enum class Refinement { none, six_dof };

/// Bounds of one design variable; frozen variables stay at the design's nominal value.
struct VariableRange {
  double min = 0.0, max = 0.0;  ///< SI; default from the nominal design
  bool frozen = false;
  bool operator==(const VariableRange&) const = default;
};

/// Chance constraints (optimization.chance_constraints): the lowest probability, under the
/// monte_carlo section's uncertainty, of meeting each requirement (McRequirements' grading;
/// `all`: every requirement together) that the design must reach. Any level turns the
/// min-impulse or min-liftoff-mass objective into its chance-constrained form
/// (optimize/robust.hpp).
struct ProbabilityLevels {
  std::optional<double> apogee, static_margin, rail_exit_speed, all;
  bool any() const { return apogee || static_margin || rail_exit_speed || all; }
  bool operator==(const ProbabilityLevels&) const = default;
};

/// The design problem's settings (optimization section). Requirements come from
/// RequirementsConfig.
struct OptimizationConfig {
  Objective objective = Objective::min_impulse;
  SolverKind solver = SolverKind::slsqp;
  VariableRange impulse;     ///< [N s]
  VariableRange empty_mass;  ///< [kg]
  VariableRange fin_size;    ///< [m] clipped-delta D (trapezoidal: the span, all dimensions scaled)
  /// [rad] bounds of the rail elevation when it is a design variable (absent: rail.elevation
  /// stays as given).
  std::optional<VariableRange> elevation;
  /// [m/s] cross wind of the launch-wind check reported at the design (the framework's 5 m/s
  /// case); the requirement itself is requirements.min_launch_wind.
  double design_wind = 0.0;
  /// Common Monte Carlo samples of the max-probability objective (optimize/robust.hpp).
  int samples = 2000;
  ProbabilityLevels chance_constraints;
  /// The robust search's last stage again on 6DOF samples (the fidelity ladder's top).
  Refinement refine = Refinement::none;
  int refine_samples = 300;  ///< common 6DOF samples of that stage
  bool operator==(const OptimizationConfig&) const = default;
};

/// A configuration value that varies.
struct UncertainParameter {
  std::string path;  ///< config key path, e.g. "rocket.mass.empty"
  Distribution distribution;
  Quantity quantity = Quantity::dimensionless;
  std::string unit;  ///< the unit values are reported in ("m/s", "deg")
  bool operator==(const UncertainParameter&) const = default;
};

/// A Monte Carlo study: what varies, how many samples, and with which model.
struct MonteCarloConfig {
  std::string name = "monte-carlo";
  int samples = 1000;
  std::uint64_t seed = 1;
  FlightModel model = FlightModel::rigid_body_6dof;
  Integrator integrator = Integrator::dopri;
  double tolerance = 1e-5;
  std::vector<UncertainParameter> parameters;
  /// The framework's aerodynamic error: each of C_X, C_Y, C_Z, C_l, C_m, C_n times its own
  /// (1 + e), e drawn from this distribution per run.
  std::optional<Distribution> aero_error;
  std::vector<std::pair<std::string, std::string>>
      nominal;  ///< changes to the design for this study (e.g. no wind)
  bool operator==(const MonteCarloConfig&) const = default;
};

struct Config {
  std::string source;  ///< where it was read from
  std::string name;
  SiteConfig site;
  RailConfig rail;
  WindConfig wind;
  RocketConfig rocket;
  MotorConfig motor_spec;
  Motor motor = Motor::constant(1.0, 1.0, 1.0);  ///< built from motor_spec on load
  /// What the motor file's header says of the motor's dry part (resolved, not in the schema).
  struct MotorFileFacts {
    std::optional<double> case_mass, length, diameter;  ///< [kg], [m], [m]
    bool operator==(const MotorFileFacts&) const = default;
  } motor_facts;
  AeroConfig aero;
  std::optional<RecoveryConfig> recovery;  ///< parachutes; absent: a ballistic descent
  RequirementsConfig requirements;
  OptimizationConfig optimization;
  SimulationConfig simulation;
  std::optional<MonteCarloConfig> monte_carlo;  ///< the design file's own study, if any
  /// The units printed and reported values are shown in (CSV and JSON stay SI).
  UnitSystem units = UnitSystem::si;

  /// The mass model's inputs: components, fin sets, motor case and grain, given values.
  /// Throws InputError when the file does not say enough (e.g. no grain where no loaded value
  /// is given).
  MassModelParameters mass_parameters() const;
  /// Mass, CG and inertia along the burn (lib/mass/mass_model.hpp).
  MassModel mass_model() const;
  /// [m] how far the rocket travels along the rail until it is free: the rail's length less
  /// the aft rail guide's distance from the rocket's aft end (the rocket standing at the rail's
  /// foot), or the rail's length without guides.
  double rail_travel() const;
  /// [m] height above the site of the rail's top end (of the travel).
  double rail_top_height() const { return rail_travel() * std::sin(rail.elevation); }
  /// The air: the measured profile (with the temperature offset) or ISA + offset.
  Atmosphere atmosphere() const;
  /// The mean wind in the launch frame; null for calm.
  std::shared_ptr<const WindModel> wind_model() const;
  /// [m/s] the mean wind's speed at the rail's top (the design wind's default).
  double rail_top_wind_speed() const;
  /// Equal in every value (the file it came from aside).
  bool same_values(const Config& other) const;
  bool operator==(const Config&) const = default;
};

struct CatalogMotor;
/// The design flying a catalog motor as it is (scaling fixed): the file's curve, propellant,
/// case mass (total less propellant) and dimensions; the motor's own keys and the catalog
/// choice removed. Throws InputError when the mass model cannot be built with it (a motor
/// longer than the rocket).
Config with_catalog_motor(const Config& design, const CatalogMotor& motor);

/// The aerodynamic model's options from a configuration: its interference option, site,
/// nozzle; the classical option also integrates the MAC as OpenRocket does.
AeroModelOptions aero_model_options(const Config& config);
/// The semi-empirical aerodynamic model of the configured airframe.
SemiEmpiricalAero aero_model(const Config& config);

/// One `--set path=value` override.
struct Override {
  std::string path;
  std::string value;
};

/// Parses "path=value"; throws InputError on a malformed override.
Override parse_override(const std::string& text);

/// The text of a configuration and where it came from, so that it can be loaded again with
/// other overrides (sweeps, Monte Carlo, the optimizer's design file).
struct ConfigSource {
  std::string text;      ///< YAML
  std::string name;      ///< file name (or the built-in example's name) for messages
  std::string base_dir;  ///< relative paths inside are taken from here

  /// Reads a file; throws InputError when it cannot be read.
  static ConfigSource file(const std::string& path);
  /// The built-in example (examples/irec-3km.yaml).
  static ConfigSource example();
  /// Parses and checks with overrides; throws InputError.
  Config load(const std::vector<Override>& overrides = {}) const;
};

/// Reads a Monte Carlo study file: YAML with a `monte_carlo` section (as in a design file).
/// Errors name file, line, key and what was expected. Throws InputError.
MonteCarloConfig load_study_file(const std::string& path);

/// Reads a configuration file, applies the overrides, checks everything and converts to SI.
/// Throws InputError listing every problem with file:line:col, key path, found and expected.
Config load_config_file(const std::string& path, const std::vector<Override>& overrides = {});

/// The same for YAML text; `source` names it in messages, relative file paths in it are taken
/// from `base_dir`.
Config load_config_text(std::string_view yaml, const std::string& source,
                        const std::string& base_dir, const std::vector<Override>& overrides = {});

/// The built-in example (examples/irec-3km.yaml) with overrides.
Config load_example_config(const std::vector<Override>& overrides = {});

/// The configuration as complete YAML in SI units, every value explicit: it loads back to the
/// same Config. Written next to every output so results trace back to their inputs.
std::string resolved_config_yaml(const Config& config);

}  // namespace caliber
