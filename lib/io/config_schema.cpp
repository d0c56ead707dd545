#include "lib/io/config_schema.hpp"

#include <cmath>
#include <limits>

#include "lib/core/errors.hpp"
#include "lib/io/motor_catalog.hpp"

namespace caliber {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
using Presence = ConfigVisitor::Presence;

// Ranges, in SI.
Range positive(double max) { return {0.0, max, true, false}; }
Range non_negative(double max) { return {0.0, max, false, false}; }
Range closed(double a, double b) { return {a, b, false, false}; }

const EnumWords<NoseShape> kNoseShapes{
    {NoseShape::conical, {"conical", ""}},
    {NoseShape::ogive, {"ogive", "tangent ogive"}},
    {NoseShape::secant_ogive, {"secant-ogive", "parameter: arc radius / tangent-ogive radius"}},
    {NoseShape::ellipsoid, {"ellipsoid", ""}},
    {NoseShape::von_karman, {"von-karman", "Haack C = 0"}},
    {NoseShape::lv_haack, {"lv-haack", "Haack C = 1/3"}},
    {NoseShape::haack, {"haack", "parameter: C"}},
    {NoseShape::power, {"power", "parameter: exponent n"}},
    {NoseShape::parabolic, {"parabolic", "parameter: K"}},
};
const EnumWords<FinShape> kFinShapes{
    {FinShape::clipped_delta, {"clipped-delta", "root 2D, tip D, span D, 45 deg sweep"}},
    {FinShape::trapezoidal, {"trapezoidal", "root, tip, span and sweep given"}},
    {FinShape::elliptical, {"elliptical", "root chord and span given"}},
};
const EnumWords<FinEdges> kFinEdges{
    {FinEdges::square, {"square", "blunt, as cut"}},
    {FinEdges::rounded, {"rounded", "rounded leading and trailing edges"}},
    {FinEdges::airfoil, {"airfoil", "rounded leading edge, sharp trailing edge"}},
};
const EnumWords<MotorScaling> kMotorScaling{
    {MotorScaling::fixed, {"fixed", "the motor as it is"}},
    {MotorScaling::thrust, {"thrust", "a motor of this shape: thrust scaled, burn time kept"}},
    {MotorScaling::time, {"time", "a motor of this shape: time stretched, thrust kept"}},
};
const EnumWords<Interference> kInterference{
    {Interference::slender_body, {"slender-body", "K_W(B) + K_B(W), NACA Report 1307"}},
    {Interference::classical_barrowman, {"classical-barrowman", "1 + r/(s + r), as OpenRocket"}},
};
const EnumWords<FlightModel> kFlightModels{
    {FlightModel::point_mass_2dof, {"2dof", "point mass in the vertical plane"}},
    {FlightModel::rigid_body_6dof, {"6dof", "rigid body with the 17 coefficient tables"}},
};
const EnumWords<Integrator> kIntegrators{
    {Integrator::rk4, {"rk4", "classical Runge-Kutta, fixed step"}},
    {Integrator::dopri, {"dopri", "adaptive Dormand-Prince 5(4)"}},
    {Integrator::ab2, {"ab2", "Adams-Bashforth 2, fixed step (the framework's)"}},
};
const EnumWords<UnitSystem> kUnitSystems{
    {UnitSystem::si, {"si", "m, kg, m/s, m/s^2, N, N s"}},
    {UnitSystem::imperial, {"imperial", "ft, lb, ft/s, ft/s^2, lbf, lbf s"}},
};

const EnumWords<Objective> kObjectives{
    {Objective::min_impulse, {"min-impulse", "smallest total impulse"}},
    {Objective::min_liftoff_mass, {"min-liftoff-mass", "lightest rocket at lift-off"}},
    {Objective::robust, {"robust", "largest smallest normalised margin"}},
    {Objective::max_probability,
     {"max-probability",
      "highest probability of meeting every requirement under the monte_carlo section's "
      "uncertainty (without parameters there, the framework's everything study): 2DOF samples in "
      "the loop, searched with NLopt COBYLA or BOBYQA (solver "
      "multistart: its first stage from 5 starts)"}},
};
const EnumWords<SolverKind> kSolvers{
    {SolverKind::slsqp, {"slsqp", "NLopt SLSQP"}},
    {SolverKind::cobyla, {"cobyla", "NLopt COBYLA (derivative-free)"}},
    {SolverKind::multistart, {"multistart", "SLSQP from several starts"}},
    {SolverKind::ipopt, {"ipopt", "Ipopt with limited-memory BFGS"}},
};
const EnumWords<Refinement> kRefinements{
    {Refinement::none, {"none", "the 2DOF samples' optimum is the robust design"}},
    {Refinement::six_dof,
     {"6dof",
      "from the 2DOF samples' optimum, the narrowest stage again with refine_samples common "
      "6DOF samples"}},
};
const EnumWords<DistributionKind> kDistributions{
    {DistributionKind::normal, {"normal", "mean (default: the design's value), sd or relative_sd"}},
    {DistributionKind::uniform, {"uniform", "min, max"}},
    {DistributionKind::truncated_normal, {"truncated-normal", "mean, sd or relative_sd, min, max"}},
    {DistributionKind::triangular, {"triangular", "min, mode, max"}},
    {DistributionKind::lognormal, {"lognormal", "median, sigma"}},
};
const std::vector<WordInfo> kBuildUp{{"build-up", "caliber's component drag model"}};
const std::vector<WordInfo> kAft{{"aft", "flush with the aft end of the body"}};

const EnumWords<WindModelKind> kWindModels{
    {WindModelKind::constant, {"constant", "the same wind at every height"}},
    {WindModelKind::power_law, {"power-law", "v_ref (h / reference_height)^exponent"}},
    {WindModelKind::logarithmic,
     {"logarithmic", "v_ref ln(h / roughness) / ln(reference_height / roughness)"}},
    {WindModelKind::profile, {"profile", "speed and direction against height from file"}},
};
const EnumWords<TurbulenceSpectrum> kSpectra{
    {TurbulenceSpectrum::dryden, {"dryden", "MIL-F-8785C Dryden spectra"}},
    {TurbulenceSpectrum::von_karman, {"von-karman", "MIL-F-8785C von Karman spectra"}},
};
const EnumWords<TurbulenceSeverity> kIntensities{
    {TurbulenceSeverity::light, {"light", "W20 = 15 kt, the 1e-2 exceedance curve (MIL-F-8785C)"}},
    {TurbulenceSeverity::moderate, {"moderate", "W20 = 30 kt, the 1e-3 curve"}},
    {TurbulenceSeverity::severe, {"severe", "W20 = 45 kt, the 1e-5 curve"}},
};
const EnumWords<DeployEvent> kDeployEvents{
    {DeployEvent::apogee, {"apogee", "at apogee"}},
    {DeployEvent::delay, {"delay", "delay seconds after apogee"}},
    {DeployEvent::altitude, {"altitude", "descending through altitude above the site"}},
};

void describe_measured_file(ConfigVisitor& v, MeasuredFile& m) {
  v.file_path({"file",
               "CSV profile (height_m or altitude_m, temperature_K/_C, pressure_Pa/_hPa, "
               "wind_speed_mps/_kt with wind_direction_deg) or a University of Wyoming TEXT:LIST "
               "sounding"},
              m.file, true);
}

void describe_site(ConfigVisitor& v, SiteConfig& s) {
  v.quantity({"altitude", "launch site above mean sea level", Quantity::length, "m",
              closed(-500.0, 20000.0), true},
             s.altitude, std::nullopt);
  v.quantity({"temperature_offset", "ISA + offset (hot day > 0), or added to the measured profile",
              Quantity::temperature_difference, "K", closed(-80.0, 80.0), true},
             s.temperature_offset, 0.0);
  v.quantity({"gravity", "constant gravity", Quantity::acceleration, "m/s^2", positive(30.0), true},
             s.gravity, kStandardGravity);
  v.optional_quantity({"latitude", "geodetic latitude, north positive (maps only: KML)",
                       Quantity::angle, "deg", closed(-deg_to_rad(89.9), deg_to_rad(89.9))},
                      s.latitude);
  v.optional_quantity({"longitude", "longitude, east positive (maps only: KML)", Quantity::angle,
                       "deg", closed(-kPi, kPi)},
                      s.longitude);
  v.require(s.latitude.has_value() == s.longitude.has_value(), "latitude",
            "give both latitude and longitude (or neither)");
  optional_section(v,
                   {"atmosphere",
                    "a measured atmosphere (temperature, pressure) instead of ISA; beyond its "
                    "ends the air continues with the ISA lapse rates"},
                   s.atmosphere, describe_measured_file);
}

void describe_rail(ConfigVisitor& v, RailConfig& r) {
  v.quantity({"length",
              "the rail's length: with rocket.rail_buttons or launch_lug the travel is this less "
              "the aft guide's distance from the rocket's aft end; without, the travel",
              Quantity::length, "m", positive(100.0), true},
             r.length, std::nullopt);
  v.quantity({"elevation", "rail angle above the horizon", Quantity::angle, "deg",
              positive(deg_to_rad(90.0)), true},
             r.elevation, std::nullopt);
  v.quantity({"friction", "dynamic friction coefficient of the rail guides",
              Quantity::dimensionless, "", closed(0.0, 2.0), true},
             r.friction, 0.0);
  v.optional_quantity({"azimuth",
                       "direction the rail points, clockwise from true north: the launch frame's "
                       "X (needed by wind.from, wind files and maps)",
                       Quantity::angle, "deg", closed(-2 * kPi, 2 * kPi)},
                      r.azimuth);
}

void describe_turbulence(ConfigVisitor& v, TurbulenceConfig& t) {
  choice(v, {"model", "turbulence spectra"}, t.spectrum, kSpectra, TurbulenceSpectrum::dryden);
  int word = t.sigma ? -1 : kIntensities.index(t.intensity);
  // A given sigma is visited in place (config_numbers hands out its address); a word has none.
  double unset = kNaN;
  double& sigma = t.sigma && !v.reading() ? *t.sigma : unset;
  v.quantity_or_word({"intensity",
                      "MIL-F-8785C's light, moderate or severe, or one sigma for every "
                      "component at every height",
                      Quantity::speed, "m/s", positive(50.0)},
                     sigma, word, kIntensities.words(),
                     std::pair{kNaN, kIntensities.index(TurbulenceSeverity::light)});
  if (v.reading()) {
    t.sigma.reset();
    if (word >= 0) {
      t.intensity = kIntensities.at(word);
    } else if (std::isfinite(sigma)) {
      t.sigma = sigma;
    }
  }
  v.quantity({"top", "height above the site up to which the field is drawn (held above)",
              Quantity::length, "m", closed(10.0, 50000.0)},
             t.top, 10000.0);
}

void describe_wind(ConfigVisitor& v, WindConfig& w) {
  choice(v, {"model", "how the wind varies with height"}, w.model, kWindModels,
         WindModelKind::constant);
  const bool law = w.model != WindModelKind::profile;
  v.when(law, "model is not profile", [&] {
    v.quantity(
        {"speed", "wind parallel to the ground (power-law, logarithmic: at reference_height)",
         Quantity::speed, "m/s", closed(0.0, 100.0), true},
        w.speed, 0.0);
    const FieldInfo heading_info{
        "heading",
        "direction it blows toward, from the rail's direction; 90 deg = to the right (or from)",
        Quantity::angle,
        "deg",
        closed(-2 * kPi, 2 * kPi),
        true};
    const FieldInfo from_info{"from",
                              "direction it blows FROM, clockwise from true north, as weather "
                              "reports give it (or heading; needs rail.azimuth)",
                              Quantity::angle,
                              "deg",
                              closed(-2 * kPi, 2 * kPi),
                              true};
    if (v.reading()) {
      std::optional<double> heading;
      v.optional_quantity(heading_info, heading);
      v.optional_quantity(from_info, w.from);
      v.require(!(heading && w.from), "from",
                "give one of heading (toward, from the rail's direction) and from (the "
                "meteorological direction)");
      w.heading = heading.value_or(0.0);
    } else {
      if (!w.from || v.mode() == ConfigVisitor::Mode::document) {
        v.quantity(heading_info, w.heading, 0.0);
      }
      v.optional_quantity(from_info, w.from);
    }
  });
  const bool shear = w.model == WindModelKind::power_law || w.model == WindModelKind::logarithmic;
  v.when(shear, "model is power-law or logarithmic", [&] {
    v.quantity({"reference_height", "height above the site where speed is measured",
                Quantity::length, "m", positive(1000.0)},
               w.reference_height, 10.0);
    v.optional_quantity({"top", "height above the site where the law stops (held above)",
                         Quantity::length, "m", positive(1e5)},
                        w.top);
  });
  v.when(w.model == WindModelKind::power_law, "model is power-law", [&] {
    v.quantity({"exponent", "a: about 1/7 over open flat land, less over water",
                Quantity::dimensionless, "", closed(0.0, 1.0), true},
               w.exponent, std::nullopt);
  });
  v.when(w.model == WindModelKind::logarithmic, "model is logarithmic", [&] {
    v.quantity({"roughness",
                "roughness length z0: 0.0002 m water, 0.03 m open grass, 0.1 m crops, 1 m "
                "towns",
                Quantity::length, "m", positive(10.0)},
               w.roughness, std::nullopt);
  });
  v.when(w.model == WindModelKind::profile, "model is profile", [&] {
    v.file_path({"file",
                 "wind speed and direction against height: a CSV profile (wind_speed_*, "
                 "wind_direction_deg) or a University of Wyoming sounding"},
                w.profile.file, true);
  });
  optional_section(v,
                   {"turbulence",
                    "continuous turbulence for the Monte Carlo (each sample draws its own field "
                    "from the study's seed); single flights fly the mean wind"},
                   w.turbulence, describe_turbulence);
}

void describe_parachute(ConfigVisitor& v, ParachuteConfig& p) {
  v.text({"name", "unique name (released_by refers to it)"}, p.name, std::nullopt);
  v.quantity({"cd_area", "C_D times the canopy's reference area, fully open", Quantity::area, "m^2",
              positive(1e4), true},
             p.cd_area, std::nullopt);
  choice(v, {"deploy", "what brings it out"}, p.deploy, kDeployEvents, DeployEvent::apogee);
  v.when(p.deploy == DeployEvent::delay, "deploy is delay", [&] {
    v.quantity({"delay", "time after apogee", Quantity::time, "s", non_negative(3600.0), true},
               p.delay, std::nullopt);
  });
  v.when(p.deploy == DeployEvent::altitude, "deploy is altitude", [&] {
    v.quantity({"altitude", "height above the site, descending", Quantity::length, "m",
                positive(1e5), true},
               p.altitude, std::nullopt);
  });
  v.quantity({"opening_time", "deployment to full inflation", Quantity::time, "s",
              non_negative(60.0), true},
             p.opening_time, 0.0);
  v.quantity({"inflation_exponent",
              "n of C_D A (t / opening_time)^n: 6 flat circular, 2 extended skirt, 1 ribbon "
              "(Knacke)",
              Quantity::dimensionless, "", positive(20.0)},
             p.inflation_exponent, 1.0);
  v.text({"released_by", "the parachute whose deployment cuts this one away (empty: none)"},
         p.released_by, std::string());
}

void describe_recovery(ConfigVisitor& v, RecoveryConfig& r) {
  defaulted_section(v, {"body", "the rocket's own drag during the descent"}, r,
                    [](ConfigVisitor& v, RecoveryConfig& r) {
                      v.quantity({"attitude_factor",
                                  "multiplies the body's zero-lift drag area: 1 nose first; "
                                  "side-on about 1.2 L d / (C_D A_ref)",
                                  Quantity::dimensionless, "", positive(1000.0), true},
                                 r.attitude_factor, 1.0);
                    });
  list_of(v, {"parachutes", "the parachutes, each deployed by its own event"}, r.parachutes,
          describe_parachute);
}

void describe_wall(ConfigVisitor& v, WallConfig& w) {
  v.quantity({"thickness", "wall thickness", Quantity::length, "m", positive(0.1)}, w.thickness,
             std::nullopt);
  v.quantity(
      {"density", "material density [kg/m^3]", Quantity::dimensionless, "", positive(30000.0)},
      w.density, std::nullopt);
}

// A part's own mass for the component mass model: a wall over its shape or its mass.
void describe_part_mass(ConfigVisitor& v, std::optional<WallConfig>& wall,
                        std::optional<double>& mass) {
  optional_section(v,
                   {"wall",
                    "its shell of uniform wall over its outer shape (default: the rocket's "
                    "mass.walls)"},
                   wall, describe_wall);
  v.optional_quantity({"mass", "its shell's mass (instead of a wall; its shape spreads it)",
                       Quantity::mass, "kg", non_negative(1e5)},
                      mass);
  v.require(!(wall && mass), "mass", "give the part a wall or a mass, not both");
}

void describe_nose(ConfigVisitor& v, NoseConfig& n) {
  choice(v, {"shape", "nose profile"}, n.shape, kNoseShapes);
  v.quantity({"length", "nose length", Quantity::length, "m", positive(50.0)}, n.length,
             std::nullopt);
  const FieldInfo parameter{"parameter", "the shape's parameter"};
  auto with_range = [&](Range r) {
    FieldInfo f = parameter;
    f.range = r;
    v.quantity(f, n.parameter, std::nullopt);
  };
  v.when(n.shape == NoseShape::secant_ogive, "shape is secant-ogive",
         [&] { with_range(positive(10.0)); });
  v.when(n.shape == NoseShape::haack, "shape is haack", [&] { with_range(closed(0.0, 1.0 / 3)); });
  v.when(n.shape == NoseShape::power, "shape is power", [&] { with_range(positive(1.0)); });
  v.when(n.shape == NoseShape::parabolic, "shape is parabolic",
         [&] { with_range(closed(0.0, 1.0)); });
  describe_part_mass(v, n.wall, n.mass);
}

void describe_fins(ConfigVisitor& v, FinConfig& f) {
  choice(v, {"shape", "fin planform"}, f.shape, kFinShapes);
  v.integer({"count", "number of fins"}, f.count, 3, 8, std::nullopt);
  v.quantity({"thickness", "flat-plate thickness", Quantity::length, "m", positive(0.5)},
             f.thickness, std::nullopt);
  choice(v, {"edges", "edge profile (pressure drag of the edges)"}, f.edges, kFinEdges,
         FinEdges::rounded);
  v.when(f.shape == FinShape::clipped_delta, "shape is clipped-delta", [&] {
    v.quantity({"size", "D: root 2D, tip D, span D, 45 deg leading-edge sweep", Quantity::length,
                "m", positive(10.0)},
               f.size, std::nullopt);
  });
  v.when(f.shape == FinShape::trapezoidal, "shape is trapezoidal", [&] {
    v.quantity({"root_chord", "root chord", Quantity::length, "m", positive(10.0)}, f.root_chord,
               std::nullopt);
    v.quantity({"tip_chord", "tip chord", Quantity::length, "m", non_negative(10.0)}, f.tip_chord,
               std::nullopt);
    v.quantity({"span", "exposed semi-span, root to tip", Quantity::length, "m", positive(10.0)},
               f.span, std::nullopt);
    const FieldInfo length_info{"sweep_length",
                                "leading-edge offset of the tip chord aft of the root's (or "
                                "sweep_angle)",
                                Quantity::length, "m", closed(-10.0, 10.0)};
    const FieldInfo angle_info{"sweep_angle", "leading-edge sweep (or sweep_length)",
                               Quantity::angle, "deg", closed(-deg_to_rad(80.0), deg_to_rad(80.0))};
    if (v.reading()) {
      // Two spellings of one value: exactly one is given; the length is kept.
      std::optional<double> length, angle;
      v.optional_quantity(length_info, length);
      v.optional_quantity(angle_info, angle);
      v.require(length.has_value() != angle.has_value(), "sweep_length",
                "give exactly one of sweep_length (leading-edge offset of the tip chord) and "
                "sweep_angle (leading-edge sweep)");
      f.sweep_length = length ? *length : angle ? f.span * std::tan(*angle) : kNaN;
    } else {
      v.quantity(length_info, f.sweep_length, std::nullopt);
      if (v.mode() == ConfigVisitor::Mode::document) {
        std::optional<double> angle;
        v.optional_quantity(angle_info, angle);
      }
    }
  });
  v.when(f.shape == FinShape::elliptical, "shape is elliptical", [&] {
    v.quantity({"root_chord", "root chord", Quantity::length, "m", positive(10.0)}, f.root_chord,
               std::nullopt);
    v.quantity({"span", "exposed semi-span, root to tip", Quantity::length, "m", positive(10.0)},
               f.span, std::nullopt);
  });
  int word = f.flush_aft ? 0 : -1;
  v.quantity_or_word({"position",
                      "root leading edge aft of the nose tip, or aft: the root's trailing edge at "
                      "the aft end of the last tube",
                      Quantity::length, "m", positive(50.0)},
                     f.position, word, kAft, std::nullopt);
  if (v.reading()) f.flush_aft = word == 0;
  v.quantity({"cant", "incidence of every fin; positive rolls the rocket clockwise seen from aft",
              Quantity::angle, "deg", closed(-deg_to_rad(15.0), deg_to_rad(15.0))},
             f.cant, 0.0);
  v.optional_quantity({"density",
                       "plate material density [kg/m^3]: the set's mass from its planform "
                       "(default: rocket.mass.fin_density)",
                       Quantity::dimensionless, "", positive(30000.0)},
                      f.density);
  v.optional_quantity(
      {"mass", "the whole set's mass (instead of a density; spread over the plates)",
       Quantity::mass, "kg", positive(1e5)},
      f.mass);
  v.require(!(f.density && f.mass), "mass", "give the fin set a density or a mass, not both");
}

const EnumWords<EmptyMassAdjust> kAdjust{
    {EmptyMassAdjust::structure, {"structure", "the structure parts are scaled"}},
    {EmptyMassAdjust::ballast, {"ballast", "ballast at ballast_position makes up the difference"}},
};
const EnumWords<MassRole> kRoles{
    {MassRole::structure, {"structure", "airframe parts: scaled by an empty-mass change"}},
    {MassRole::payload, {"payload", ""}},
    {MassRole::equipment, {"equipment", "recovery, avionics and other fixed items"}},
    {MassRole::ballast, {"ballast", ""}},
};
const EnumWords<ComponentShape> kComponentShapes{
    {ComponentShape::point, {"point", "a point mass at position"}},
    {ComponentShape::cylinder, {"cylinder", "solid cylinder from position aft"}},
    {ComponentShape::hollow_cylinder, {"hollow-cylinder", "with inner_diameter"}},
    {ComponentShape::tube, {"tube", "thin-walled tube"}},
};

void describe_state(ConfigVisitor& v, StateConfig& s) {
  const Range r = positive(1e6);
  v.optional_quantity({"roll", "about the rocket's axis", Quantity::inertia, "kg m^2", r, true},
                      s.roll);
  v.optional_quantity(
      {"pitch", "about a transverse axis through the CG", Quantity::inertia, "kg m^2", r, true},
      s.pitch);
  v.optional_quantity(
      {"yaw", "about the other transverse axis", Quantity::inertia, "kg m^2", r, true}, s.yaw);
}

void describe_component(ConfigVisitor& v, MassComponentConfig& c) {
  v.text({"name", "what it is"}, c.name, std::nullopt);
  choice(v, {"role", "what it is for the design rules"}, c.role, kRoles, MassRole::equipment);
  v.quantity({"mass", "its mass", Quantity::mass, "kg", non_negative(1e5)}, c.mass, std::nullopt);
  choice(v, {"shape", "how its mass is spread"}, c.shape, kComponentShapes, ComponentShape::point);
  v.quantity({"position", "fore end aft of the nose tip (a point: its CG)", Quantity::length, "m",
              closed(0.0, 50.0)},
             c.position, std::nullopt);
  v.when(c.shape != ComponentShape::point, "shape is not point", [&] {
    v.quantity({"length", "its length", Quantity::length, "m", positive(50.0)}, c.length,
               std::nullopt);
    v.quantity({"diameter", "its outer diameter", Quantity::length, "m", positive(2.0)}, c.diameter,
               std::nullopt);
  });
  v.when(c.shape == ComponentShape::hollow_cylinder, "shape is hollow-cylinder", [&] {
    v.quantity({"inner_diameter", "its inner diameter", Quantity::length, "m", non_negative(2.0)},
               c.inner_diameter, std::nullopt);
    v.require(c.inner_diameter < c.diameter, "inner_diameter", "must be less than diameter");
  });
  v.optional_quantity({"roll_inertia", "its moment about the rocket axis (instead of its shape's)",
                       Quantity::inertia, "kg m^2", non_negative(1e6)},
                      c.roll_inertia);
  v.optional_quantity({"pitch_inertia",
                       "its moment about a transverse axis through its CG, yaw alike (instead of "
                       "its shape's)",
                       Quantity::inertia, "kg m^2", non_negative(1e6)},
                      c.pitch_inertia);
}

void describe_mass(ConfigVisitor& v, MassConfig& m) {
  // At least a gram: lighter than any rocket that carries a motor, and far from the
  // vanishing masses (1e-300 kg) whose accelerations overflow.
  v.computed_quantity({"empty", "everything but the propellant, payload and motor case included",
                       Quantity::mass, "kg", closed(1e-3, 1e5), true},
                      m.empty, "the sum of the parts");
  choice(v, {"adjust", "what a change of the empty mass moves (the optimizer's variable)"},
         m.adjust, kAdjust, EmptyMassAdjust::structure);
  v.when(m.adjust == EmptyMassAdjust::ballast, "adjust is ballast", [&] {
    v.quantity({"ballast_position", "CG of the ballast", Quantity::length, "m", closed(0.0, 50.0)},
               m.ballast_position, std::nullopt);
  });
  bool walls = m.nose_wall || m.body_wall;
  v.section({"walls", "the airframe as shells of uniform wall over its outer shape"},
            ConfigVisitor::Presence::optional, walls, [&] {
              optional_section(v, {"nose", "the nose cone's wall"}, m.nose_wall, describe_wall);
              optional_section(v, {"body", "the body sections' wall"}, m.body_wall, describe_wall);
            });
  v.optional_quantity({"fin_density", "fin material density [kg/m^3]: fins from their planform",
                       Quantity::dimensionless, "", positive(30000.0)},
                      m.fin_density);
  list_of(v, {"components", "the other dry parts: payload, recovery, avionics, motor mount..."},
          m.components, describe_component);
  defaulted_section(
      v, {"cg", "given centres of gravity aft of the nose tip (override the parts)"}, m,
      [](ConfigVisitor& v, MassConfig& m) {
        v.optional_quantity({"loaded", "at ignition", Quantity::length, "m", positive(50.0), true},
                            m.loaded.cg);
        v.optional_quantity({"empty", "at burnout", Quantity::length, "m", positive(50.0), true},
                            m.dry.cg);
      });
  defaulted_section(v, {"inertia", "given principal moments about the CG (override the parts)"}, m,
                    [](ConfigVisitor& v, MassConfig& m) {
                      defaulted_section(v, {"loaded", "at ignition"}, m.loaded, describe_state);
                      defaulted_section(v, {"empty", "at burnout"}, m.dry, describe_state);
                    });
}

void describe_body_part(ConfigVisitor& v, BodyPartConfig& p) {
  bool tube = !p.transition, transition = p.transition;
  v.section({"tube", "a cylindrical body tube"}, Presence::optional, tube, [&] {
    v.text({"name", "what it is (default: tube and its place)"}, p.name, std::string());
    v.quantity({"length", "tube length", Quantity::length, "m", positive(50.0)}, p.length,
               std::nullopt);
    v.computed_quantity({"diameter", "outer diameter", Quantity::length, "m", positive(2.0)},
                        p.fore_diameter, "the diameter before it (the first part must give it)");
    describe_part_mass(v, p.wall, p.mass);
  });
  v.section(
      {"transition", "a conical transition: a shoulder or a boattail"}, Presence::optional,
      transition, [&] {
        v.text({"name", "what it is (default: transition and its place)"}, p.name, std::string());
        v.quantity({"length", "transition length", Quantity::length, "m", positive(50.0)}, p.length,
                   std::nullopt);
        v.computed_quantity(
            {"fore_diameter", "diameter at its fore end", Quantity::length, "m", positive(2.0)},
            p.fore_diameter, "the diameter before it");
        v.quantity(
            {"aft_diameter", "diameter at its aft end", Quantity::length, "m", positive(2.0)},
            p.aft_diameter, std::nullopt);
        describe_part_mass(v, p.wall, p.mass);
      });
  if (v.reading()) {
    v.require(tube != transition, "tube",
              "each item of body is one part: tube: {length, diameter} or transition: {length, "
              "aft_diameter}");
    p.transition = transition;
  }
}

void describe_guides(ConfigVisitor& v, RailGuidesConfig& g, bool lug) {
  v.quantity(
      {"fore", lug ? "the lug's front aft of the nose tip" : "fore button aft of the nose tip",
       Quantity::length, "m", positive(50.0)},
      g.fore, std::nullopt);
  v.quantity({"aft",
              lug ? "the lug's rear aft of the nose tip: it leaves the rail last"
                  : "aft button aft of the nose tip: it leaves the rail last",
              Quantity::length, "m", positive(50.0)},
             g.aft, std::nullopt);
  v.require(g.aft > g.fore, "aft", "the aft guide must lie aft of the fore one");
  if (!lug) {
    v.optional_quantity({"height", "how far a button stands off the body (for its drag)",
                         Quantity::length, "m", positive(0.5)},
                        g.height);
  }
  v.optional_quantity({"diameter",
                       lug ? "the lug's outer diameter (for its drag; absent: no drag)"
                           : "button diameter (for its drag; absent, with height: no drag)",
                       Quantity::length, "m", positive(0.5)},
                      g.diameter);
  if (!lug) {
    v.require(g.height.has_value() == g.diameter.has_value(), "diameter",
              "give both height and diameter of the buttons (for their drag) or neither");
  }
}

void describe_rocket(ConfigVisitor& v, RocketConfig& r) {
  list_of(v,
          {"body",
           "the general form: the body parts aft of the nose, tubes and conical transitions of "
           "any diameter, in order (absent: the simple form of diameter, length and boattail)"},
          r.body, describe_body_part);
  const bool general = r.general_form();
  v.when(!general, "rocket.body is not given (the simple form)", [&] {
    // At least 5 mm, below the smallest body tube flown (13.8 mm, Estes BT-5); a vanishing
    // diameter (1e-300 m) would make the reference area and every static margin NaN.
    v.quantity({"diameter", "body tube outer diameter (the reference length)", Quantity::length,
                "m", closed(5e-3, 2.0)},
               r.diameter, std::nullopt);
    v.quantity({"length", "nose tip to aft end", Quantity::length, "m", positive(50.0)}, r.length,
               std::nullopt);
  });
  v.quantity({"roughness", "surface roughness for skin friction", Quantity::length, "m",
              closed(0.0, 1e-2)},
             r.roughness, 20e-6);
  required_section(
      v, {"nose", "the nose cone (general form: its base is the first part's fore diameter)"},
      r.nose, describe_nose);
  v.when(!general, "rocket.body is not given (the simple form)", [&] {
    required_section(v, {"fins", "one set of identical flat fins"}, r.fins, describe_fins);
    bool boattail = r.boattail_length > 0.0;
    v.section({"boattail", "conical boattail at the aft end"}, Presence::optional, boattail, [&] {
      v.quantity({"length", "boattail length", Quantity::length, "m", positive(50.0)},
                 r.boattail_length, std::nullopt);
      v.quantity({"aft_diameter", "diameter at the aft end", Quantity::length, "m", positive(2.0)},
                 r.boattail_aft_diameter, std::nullopt);
    });
    if (v.reading() && !boattail) r.boattail_length = r.boattail_aft_diameter = 0.0;
  });
  v.when(general, "rocket.body is given (the general form)", [&] {
    // Read: as many as the file lists (none when it lists none); otherwise the design's.
    std::size_t sets = v.reading() ? 0 : 1 + r.more_fins.size();
    v.list(
        {"fin_sets",
         "the general form's fin sets, each where its position puts it (the first is the one "
         "the optimizer sizes)"},
        sets,
        [&](std::size_t n) {
          sets = n;
          r.more_fins.resize(n > 0 ? n - 1 : 0);
        },
        [&](std::size_t i) {
          FinConfig& f = i == 0 ? r.fins : r.more_fins[i - 1];
          v.text({"name", "what it is (default: fins, fins 2, ...)"}, f.name, std::string());
          describe_fins(v, f);
        });
    if (v.reading()) {
      v.require(sets >= 1, "fin_sets", "the general form needs at least one fin set");
    }
  });
  optional_section(v, {"rail_buttons", "two rail buttons (or launch_lug)"}, r.rail_buttons,
                   [](ConfigVisitor& v, RailGuidesConfig& g) { describe_guides(v, g, false); });
  optional_section(v, {"launch_lug", "a launch lug (or rail_buttons)"}, r.launch_lug,
                   [](ConfigVisitor& v, RailGuidesConfig& g) { describe_guides(v, g, true); });
  v.require(!(r.rail_buttons && r.launch_lug), "launch_lug",
            "give rail_buttons or launch_lug, not both");
  required_section(v, {"mass", "mass properties: parts, or the given values of the framework"},
                   r.mass, describe_mass);
}

void describe_motor(ConfigVisitor& v, MotorConfig& m) {
  v.file_path({"file", "RASP .eng thrust curve (instead of constant thrust)"}, m.file, false);
  v.optional_quantity({"thrust", "constant thrust (two of thrust, burn_time, total_impulse)",
                       Quantity::force, "N", positive(1e7), true},
                      m.thrust);
  v.optional_quantity(
      {"burn_time", "constant-thrust burn time", Quantity::time, "s", positive(1000.0), true},
      m.burn_time);
  v.optional_quantity({"total_impulse",
                       "constant thrust: with thrust or burn_time; a curve with scaling thrust or "
                       "time is scaled to it",
                       Quantity::impulse, "N s", positive(1e8), true},
                      m.total_impulse);
  v.optional_quantity(
      {"propellant_mass", "propellant mass (or isp)", Quantity::mass, "kg", positive(1e5), true},
      m.propellant_mass);
  v.optional_quantity({"isp", "specific impulse: propellant = impulse / (isp g0)", Quantity::time,
                       "s", positive(1000.0)},
                      m.isp);
  choice(v, {"scaling", "whether a curve from a file may be rescaled to another impulse"},
         m.scaling, kMotorScaling, MotorScaling::fixed);
  v.quantity({"nozzle_exit_diameter", "fills part of the base while burning (less base drag)",
              Quantity::length, "m", non_negative(2.0)},
             m.nozzle_exit_diameter, 0.0);
  int aft = m.position_aft ? 0 : -1;
  v.quantity_or_word({"position", "the motor's aft end (nozzle exit) aft of the nose tip",
                      Quantity::length, "m", positive(50.0)},
                     m.position, aft, kAft, std::pair{0.0, 0});
  if (v.reading()) m.position_aft = aft == 0;
  bool has_case = m.case_mass || m.case_length || m.case_diameter;
  v.section(
      {"case", "the motor's dry part (a file's header gives it)"},
      ConfigVisitor::Presence::optional, has_case, [&] {
        v.optional_quantity(
            {"mass", "dry mass: case, closures, nozzle", Quantity::mass, "kg", non_negative(1e5)},
            m.case_mass);
        v.optional_quantity({"length", "overall length", Quantity::length, "m", positive(50.0)},
                            m.case_length);
        v.optional_quantity({"diameter", "outer diameter", Quantity::length, "m", positive(2.0)},
                            m.case_diameter);
      });
  optional_section(
      v,
      {"grain",
       "a hollow cylindrical grain burning out radially (default: a solid "
       "grain filling the case)"},
      m.grain, [](ConfigVisitor& v, GrainConfig& g) {
        v.quantity({"outer_diameter", "grain outer diameter", Quantity::length, "m", positive(2.0)},
                   g.outer_diameter, std::nullopt);
        v.quantity({"core_diameter", "core diameter at ignition", Quantity::length, "m",
                    non_negative(2.0)},
                   g.core_diameter, 0.0);
        v.quantity({"length", "grain length", Quantity::length, "m", positive(50.0)}, g.length,
                   std::nullopt);
        v.quantity({"aft_offset", "grain aft face ahead of the motor's aft end", Quantity::length,
                    "m", non_negative(50.0)},
                   g.aft_offset, 0.0);
        v.require(g.core_diameter < g.outer_diameter, "core_diameter",
                  "must be less than outer_diameter");
      });
  v.optional_quantity({"structural_ratio",
                       "case / (case + propellant) of a motor to be designed: the case mass "
                       "follows the propellant",
                       Quantity::dimensionless,
                       "",
                       {0.0, 1.0, false, true}},
                      m.structural_ratio);
  optional_section(
      v,
      {"catalog",
       "choose a commercial motor: optimize and design fly every motor of the catalog that fits "
       "and rank them (the motor above stays the motor to be designed of derive)"},
      m.catalog, [](ConfigVisitor& v, MotorCatalogConfig& k) {
        v.file_path({"folder",
                     "folder of RASP .eng / RockSim .rse files (default: the catalog "
                     "shipped with caliber)"},
                    k.folder, false);
        v.text({"class", "impulse classes considered: L, K..M, K.., ..M (default: all)"}, k.classes,
               std::string());
        v.text({"impulse", "total impulse range: 4000..8000Ns, 5000.. (default: any)"}, k.impulse,
               std::string());
        v.optional_quantity({"diameter",
                             "motor mount diameter; motors within 1.5 mm fit "
                             "(default: any motor narrower than the body)",
                             Quantity::length, "m", positive(2.0)},
                            k.diameter);
        v.optional_quantity({"max_length",
                             "longest motor the mount takes (default: the body aft "
                             "of the nose)",
                             Quantity::length, "m", positive(50.0)},
                            k.max_length);
        v.integer({"top", "best motors flown in the 6DOF and reported in full"}, k.top, 1, 100, 1);
        if (v.reading()) {
          try {
            if (!k.classes.empty()) parse_class_range(k.classes);
          } catch (const InputError& e) {
            v.require(false, "class", e.what());
          }
          try {
            if (!k.impulse.empty()) parse_impulse_range(k.impulse);
          } catch (const InputError& e) {
            v.require(false, "impulse", e.what());
          }
        }
      });
}

void describe_grid(ConfigVisitor& v, AeroGridSpec& g) {
  v.integer({"alpha_points", "angles of attack in [-alpha_max, alpha_max]"}, g.alpha_points, 2, 200,
            20);
  v.quantity(
      {"alpha_max", "largest angle of attack", Quantity::angle, "deg", positive(deg_to_rad(30.0))},
      g.alpha_max, deg_to_rad(20.0));
  v.integer({"beta_points", "sideslip angles in [-beta_max, beta_max] (1: beta 0 only)"},
            g.beta_points, 1, 200, 30);
  v.quantity(
      {"beta_max", "largest sideslip angle", Quantity::angle, "deg", positive(deg_to_rad(30.0))},
      g.beta_max, deg_to_rad(20.0));
  // Empty: the envelope the design can fly, 1.2 x requirements.max_mach and at least Mach 2
  // (default_mach_axis, lib/aero/aero_tables.hpp), filled in when the file is resolved.
  v.quantity_list({"mach",
                   "Mach numbers of the tables, increasing (default: from 0.05 to 1.2 x "
                   "requirements.max_mach and at least 2, dense through Mach 1)",
                   Quantity::dimensionless, "", positive(SemiEmpiricalAero::kMaxMach)},
                  g.mach, std::vector<double>{});
  if (v.reading()) {
    bool increasing = true;
    for (std::size_t i = 1; i < g.mach.size(); ++i) increasing &= g.mach[i] > g.mach[i - 1];
    v.require(increasing, "mach", "Mach numbers must increase");
  }
}

void describe_aero(ConfigVisitor& v, AeroConfig& a) {
  const FieldInfo cd_info{"cd",
                          "constant zero-lift drag coefficient, or build-up (or cd_file instead)",
                          Quantity::dimensionless,
                          "",
                          positive(5.0),
                          true};
  const FieldInfo file_info{"cd_file", "C_D(Mach) CSV (RASAero, OpenRocket exports) instead of cd"};
  if (v.reading()) {
    double cd = kNaN;
    int word = -2;  // -2: absent
    v.quantity_or_word(cd_info, cd, word, kBuildUp, std::pair{kNaN, -2});
    v.file_path(file_info, a.cd_file, false);
    v.require((word != -2) != !a.cd_file.empty(), "cd",
              "give exactly one of cd (a number, or 'build-up' for caliber's drag model) and "
              "cd_file (a C_D(Mach) CSV)");
    if (!a.cd_file.empty()) {
      a.drag_source = DragSource::file;
    } else if (word == 0) {
      a.drag_source = DragSource::build_up;
    } else {
      a.drag_source = DragSource::constant;
      a.cd = cd;
    }
  } else {
    int word = a.drag_source == DragSource::build_up ? 0 : -1;
    if (a.drag_source != DragSource::file || v.mode() == ConfigVisitor::Mode::document) {
      v.quantity_or_word(cd_info, a.cd, word, kBuildUp, std::nullopt);
    }
    v.file_path(file_info, a.cd_file, false);
  }
  choice(v, {"interference", "fin-body interference of the normal force"}, a.interference,
         kInterference, Interference::slender_body);
  v.computed_quantity({"moment_reference", "the tables' moment centre aft of the nose tip",
                       Quantity::length, "m", positive(50.0)},
                      a.moment_reference, "the empty CG");
  v.file_path({"tables", "17-table file from `caliber aero` for the 6DOF (default: computed)"},
              a.tables_file, false);
  defaulted_section(v, {"grid", "the grid of the 17 coefficient tables"}, a.grid_spec,
                    describe_grid);
}

const EnumWords<RulePreset> kPresets{
    {RulePreset::framework, {"framework", "the published framework: 1 to 2 cal over the ascent"}},
    {RulePreset::spaceport_america_cup,
     {"spaceport-america-cup",
      "Spaceport America Cup: >= 2 cal nominal over the ascent, >= 1.5 cal at rail departure "
      "in the launch wind, rail exit >= 30.5 m/s (100 ft/s), thrust-to-weight >= 5"}},
    {RulePreset::launch_canada,
     {"launch-canada", "Launch Canada: >= max(1.5 cal, 10 % of the length) and <= 6 cal"}},
    {RulePreset::none, {"none", "no rules: static_margin_min is required"}},
};

void describe_requirements(ConfigVisitor& v, RequirementsConfig& r) {
  choice(v, {"preset", "rules for the static margin and the launch; keys given override them"},
         r.preset, kPresets, RulePreset::framework);
  v.quantity(
      {"apogee", "target apogee above the launch site", Quantity::length, "m", positive(1e5)},
      r.apogee, 3000.0);
  v.quantity(
      {"apogee_tolerance", "the band is apogee +- tolerance", Quantity::length, "m", positive(1e5)},
      r.apogee_tolerance, 100.0);
  v.computed_quantity({"static_margin_min",
                       "smallest static margin over the ascent, rail exit to apogee, linear "
                       "(alpha -> 0) centre of pressure at the Mach flown [calibers]",
                       Quantity::dimensionless, "", closed(0.0, 20.0)},
                      r.static_margin_min, "the preset's");
  v.optional_quantity({"static_margin_max",
                       "largest static margin over the ascent [calibers] (default: the "
                       "preset's; none for spaceport-america-cup and none)",
                       Quantity::dimensionless, "", closed(0.0, 20.0)},
                      r.static_margin_max);
  v.computed_quantity({"launch_wind_margin",
                       "smallest margin at rail exit at the launch wind's angle of attack "
                       "[calibers]: defines the launch-wind limit",
                       Quantity::dimensionless, "", closed(0.0, 20.0)},
                      r.launch_wind_margin,
                      "1.5 for spaceport-america-cup, else static_margin_min");
  v.optional_quantity({"min_launch_wind",
                       "the launch-wind limit must reach this cross wind (absent: the limit is "
                       "reported, not required)",
                       Quantity::speed, "m/s", positive(50.0)},
                      r.min_launch_wind);
  v.optional_quantity({"min_rail_exit_speed", "smallest rail-exit speed (default: the preset's)",
                       Quantity::speed, "m/s", positive(1000.0)},
                      r.min_rail_exit_speed);
  v.optional_quantity({"min_thrust_to_weight",
                       "smallest average thrust over lift-off weight (default: the preset's)",
                       Quantity::dimensionless, "", positive(1000.0)},
                      r.min_thrust_to_weight);
  v.quantity({"max_mach", "highest Mach of the ascent", Quantity::dimensionless, "", positive(3.0)},
             r.max_mach, 0.8);
  v.optional_quantity(
      {"max_acceleration", "largest acceleration", Quantity::acceleration, "m/s^2", positive(1e4)},
      r.max_acceleration);
  v.quantity({"min_probability",
              "probability of meeting every requirement the Monte Carlo check must show",
              Quantity::dimensionless,
              "",
              {0.0, 1.0, true, false}},
             r.min_probability, 0.9);
  v.quantity({"payload_mass", "carried payload (part of the empty mass)", Quantity::mass, "kg",
              non_negative(1e5)},
             r.payload_mass, 0.0);
  v.optional_quantity({"landing_radius",
                       "landing area: the Monte Carlo reports P(landing within this distance of "
                       "the site)",
                       Quantity::length, "m", positive(1e6)},
                      r.landing_radius);
}

void describe_range(ConfigVisitor& v, VariableRange& r, Quantity q, std::string_view unit,
                    std::string_view min_default, std::string_view max_default) {
  v.computed_quantity({"min", "lower bound", q, unit, positive(kInf)}, r.min, min_default);
  v.computed_quantity({"max", "upper bound", q, unit, positive(kInf)}, r.max, max_default);
  v.flag({"frozen", "keep the variable at the design's value"}, r.frozen, false);
  v.require(!(r.max <= r.min), "max", "must be greater than min");
}

void describe_levels(ConfigVisitor& v, ProbabilityLevels& p, const OptimizationConfig& o,
                     const RequirementsConfig& r) {
  // A probability level: strictly between 0 and 1 (0 asks nothing, 1 no finite sample proves).
  const Range level{0.0, 1.0, true, true};
  v.optional_quantity(
      {"apogee", "P(apogee within the band) at least", Quantity::dimensionless, "", level},
      p.apogee);
  v.optional_quantity({"static_margin", "P(static margin within the band over the ascent) at least",
                       Quantity::dimensionless, "", level},
                      p.static_margin);
  v.optional_quantity(
      {"rail_exit_speed", "P(rail-exit speed above requirements.min_rail_exit_speed) at least",
       Quantity::dimensionless, "", level},
      p.rail_exit_speed);
  v.optional_quantity(
      {"all", "P(every requirement together) at least", Quantity::dimensionless, "", level}, p.all);
  v.require(!p.rail_exit_speed || r.min_rail_exit_speed.has_value(), "rail_exit_speed",
            "the requirements set no min_rail_exit_speed whose probability it could bound");
  // Reported at the first level given.
  const char* given = p.apogee            ? "apogee"
                      : p.static_margin   ? "static_margin"
                      : p.rail_exit_speed ? "rail_exit_speed"
                                          : "all";
  v.require(!p.any() || o.objective == Objective::min_impulse ||
                o.objective == Objective::min_liftoff_mass,
            given,
            "chance constraints go with the objective min-impulse or min-liftoff-mass (what they "
            "minimise); max-probability and robust have no place for them");
}

void describe_optimization(ConfigVisitor& v, OptimizationConfig& o, const RequirementsConfig& r) {
  choice(v, {"objective", "what the optimizer minimises"}, o.objective, kObjectives,
         Objective::min_impulse);
  choice(v, {"solver", "optimization back end"}, o.solver, kSolvers, SolverKind::slsqp);
  defaulted_section(v, {"impulse", "bounds of the motor's total impulse"}, o.impulse,
                    [](ConfigVisitor& v, VariableRange& r) {
                      describe_range(v, r, Quantity::impulse, "N s", "half the motor's",
                                     "twice the motor's");
                    });
  defaulted_section(v, {"empty_mass", "bounds of the empty mass"}, o.empty_mass,
                    [](ConfigVisitor& v, VariableRange& r) {
                      describe_range(v, r, Quantity::mass, "kg", "0.7 x the design's",
                                     "1.3 x the design's");
                    });
  defaulted_section(v, {"fin_size", "bounds of the fin size (clipped-delta D; trapezoidal: span)"},
                    o.fin_size, [](ConfigVisitor& v, VariableRange& r) {
                      describe_range(v, r, Quantity::length, "m", "half the design's",
                                     "twice the design's");
                    });
  optional_section(v,
                   {"elevation",
                    "bounds of the rail elevation as a design variable (absent: rail.elevation "
                    "stays as given); max-probability then starts its first stage from 5 "
                    "points, as multistart"},
                   o.elevation, [](ConfigVisitor& v, VariableRange& r) {
                     // As rail.elevation: above the horizon, at most vertical.
                     v.quantity({"min", "lowest rail elevation", Quantity::angle, "deg",
                                 positive(deg_to_rad(90.0))},
                                r.min, std::nullopt);
                     v.quantity({"max", "highest rail elevation", Quantity::angle, "deg",
                                 positive(deg_to_rad(90.0))},
                                r.max, std::nullopt);
                     // A fixed elevation is rail.elevation: a range of none is no variable.
                     v.require(r.max > r.min, "max", "must be greater than min");
                   });
  v.computed_quantity({"design_wind",
                       "cross wind of the launch-wind check reported at the design (the "
                       "requirement is requirements.min_launch_wind)",
                       Quantity::speed, "m/s", closed(0.0, 50.0)},
                      o.design_wind, "wind.speed");
  v.integer({"samples",
             "common Monte Carlo samples (2DOF) per candidate design of the max-probability "
             "objective"},
            o.samples, 10, 1000000, 2000);
  defaulted_section(v,
                    {"chance_constraints",
                     "chance constraints: minimise the objective (min-impulse or "
                     "min-liftoff-mass) subject to P(requirement met) >= each level given, under "
                     "the monte_carlo section, with optimization.samples common 2DOF samples"},
                    o.chance_constraints,
                    [&](ConfigVisitor& v, ProbabilityLevels& p) { describe_levels(v, p, o, r); });
  choice(v, {"refine", "fidelity ladder of max-probability and chance_constraints"}, o.refine,
         kRefinements, Refinement::none);
  v.integer({"refine_samples", "common 6DOF samples per candidate of refine: 6dof"},
            o.refine_samples, 10, 100000, 300);
  if (v.reading()) {
    // Limits that moved to the requirements: named where they now live, never ignored.
    for (const auto& [key, quantity] : {std::pair{"min_rail_exit_speed", Quantity::speed},
                                        std::pair{"max_mach", Quantity::dimensionless},
                                        std::pair{"max_acceleration", Quantity::acceleration}}) {
      std::optional<double> old;
      v.optional_quantity({key, "", quantity, ""}, old);
      v.require(!old, key,
                std::string("moved: it is a requirement now; write it as requirements.") + key);
    }
  }
}

void describe_simulation(ConfigVisitor& v, SimulationConfig& s) {
  choice(v, {"model", "flight model of `caliber sim`"}, s.model, kFlightModels,
         FlightModel::point_mass_2dof);
  choice(v, {"integrator", "integration method"}, s.integrator, kIntegrators, Integrator::rk4);
  v.quantity({"step", "fixed step; dopri's first step", Quantity::time, "s", closed(1e-6, 1.0)},
             s.step, 0.01);
  v.quantity({"tolerance", "dopri's relative error tolerance per step", Quantity::dimensionless, "",
              closed(1e-14, 1e-2)},
             s.tolerance, 1e-8);
  v.quantity({"max_time", "give up if apogee is not reached by then", Quantity::time, "s",
              closed(1.0, 36000.0)},
             s.max_time, 300.0);
  v.quantity(
      {"output_interval", "spacing of trajectory rows", Quantity::time, "s", closed(1e-4, 100.0)},
      s.output_interval, 0.05);
  v.flag({"to_landing",
          "fly on after apogee to landing: the descent under the recovery section's parachutes "
          "(absent: on the body's drag) in the wind"},
         s.to_landing, false);
}

// One distribution; `value` gives the quantity and unit of its parameters.
void describe_distribution(ConfigVisitor& v, Distribution& d, const FieldInfo& value) {
  choice(v, {"distribution", "the distribution's family"}, d.kind, kDistributions);
  auto q = [&](std::string_view key, std::string_view help, double& x, Range r = Range::any()) {
    FieldInfo f{key, help, value.quantity, value.unit, r};
    v.quantity(f, x, std::nullopt);
  };
  const bool normal =
      d.kind == DistributionKind::normal || d.kind == DistributionKind::truncated_normal;
  v.when(normal, "distribution is normal or truncated-normal", [&] {
    std::optional<double> mean;
    if (!d.mean_is_nominal) mean = d.a;
    v.optional_quantity({"mean", "mean (default: the design's value)", value.quantity, value.unit},
                        mean);
    std::optional<double> sd, relative;
    (d.sd_is_relative ? relative : sd) = d.b;
    v.optional_quantity({"sd", "standard deviation (or relative_sd)", value.quantity, value.unit,
                         non_negative(kInf)},
                        sd);
    v.optional_quantity({"relative_sd", "standard deviation as a fraction of the mean (or sd)",
                         Quantity::dimensionless, "", non_negative(10.0)},
                        relative);
    if (v.reading()) {
      d.mean_is_nominal = !mean;
      d.a = mean.value_or(0.0);
      v.require(sd.has_value() != relative.has_value(), "sd",
                "give exactly one of sd and relative_sd");
      d.sd_is_relative = relative.has_value();
      d.b = sd ? *sd : relative.value_or(kNaN);
    }
  });
  v.when(d.kind == DistributionKind::truncated_normal, "distribution is truncated-normal", [&] {
    q("min", "lower truncation", d.c);
    q("max", "upper truncation", d.d);
    v.require(d.d > d.c, "max", "must be greater than min");
  });
  v.when(d.kind == DistributionKind::uniform, "distribution is uniform", [&] {
    // Absolute ends, or ends relative to the design's value (-0.18 and 0.17: from 18 % below
    // it to 17 % above).
    std::optional<double> lo, hi, rlo, rhi;
    (d.bounds_are_relative ? rlo : lo) = d.a;
    (d.bounds_are_relative ? rhi : hi) = d.b;
    v.optional_quantity({"min", "lower end (or relative_min)", value.quantity, value.unit}, lo);
    v.optional_quantity({"max", "upper end (or relative_max)", value.quantity, value.unit}, hi);
    v.optional_quantity({"relative_min",
                         "lower end as a fraction of the design's value, added to 1 (-0.18: 18 % "
                         "below it; or min)",
                         Quantity::dimensionless, "", closed(-10.0, 10.0)},
                        rlo);
    v.optional_quantity({"relative_max", "upper end as a fraction of the design's value (or max)",
                         Quantity::dimensionless, "", closed(-10.0, 10.0)},
                        rhi);
    if (v.reading()) {
      const bool absolute = lo || hi, relative = rlo || rhi;
      v.require(absolute != relative && (absolute ? lo && hi : rlo && rhi), "min",
                "give min and max, or relative_min and relative_max");
      d.bounds_are_relative = relative;
      d.a = absolute ? lo.value_or(kNaN) : rlo.value_or(kNaN);
      d.b = absolute ? hi.value_or(kNaN) : rhi.value_or(kNaN);
      v.require(d.b >= d.a, d.bounds_are_relative ? "relative_max" : "max",
                d.bounds_are_relative ? "must not be less than relative_min"
                                      : "must not be less than min");
    }
  });
  v.when(d.kind == DistributionKind::triangular, "distribution is triangular", [&] {
    q("min", "lower end", d.a);
    q("mode", "most likely value", d.b);
    q("max", "upper end", d.c);
    v.require(d.a <= d.b && d.b <= d.c && d.c > d.a, "mode",
              "expected min <= mode <= max and min < max");
  });
  v.when(d.kind == DistributionKind::lognormal, "distribution is lognormal", [&] {
    q("median", "median", d.a, positive(kInf));
    v.quantity({"sigma", "standard deviation of the logarithm", Quantity::dimensionless, "",
                non_negative(10.0)},
               d.b, std::nullopt);
  });
}

}  // namespace

const EnumWords<FlightModel>& flight_model_words() { return kFlightModels; }
const EnumWords<Integrator>& integrator_words() { return kIntegrators; }
const EnumWords<Objective>& objective_words() { return kObjectives; }
const EnumWords<UnitSystem>& unit_system_words() { return kUnitSystems; }
const EnumWords<SolverKind>& solver_words() { return kSolvers; }
const EnumWords<NoseShape>& nose_shape_words() { return kNoseShapes; }
const EnumWords<FinShape>& fin_shape_words() { return kFinShapes; }
const EnumWords<DistributionKind>& distribution_words() { return kDistributions; }

void describe(ConfigVisitor& v, MonteCarloConfig& mc) {
  v.text({"name", "the study's name (in outputs)"}, mc.name, std::string("monte-carlo"));
  v.integer({"samples", "number of flights"}, mc.samples, 1, 100000000, 1000);
  int seed = static_cast<int>(mc.seed);
  v.integer({"seed", "random seed: the same seed gives the same samples"}, seed, 0, 2147483647, 1);
  mc.seed = static_cast<std::uint64_t>(seed);
  choice(v, {"model", "flight model of the samples"}, mc.model, kFlightModels,
         FlightModel::rigid_body_6dof);
  choice(v, {"integrator", "integration method of the samples"}, mc.integrator, kIntegrators,
         Integrator::dopri);
  // 1e-5: on the example's 6DOF with its 5 m/s wind, 2.4x fewer steps than 1e-7 for an
  // apogee within 3 mm (2 cm across) of the converged flight, far below any Monte Carlo spread
  // (docs/notes/integrator-tolerance.md has the measured curve).
  v.quantity(
      {"tolerance", "dopri's relative tolerance", Quantity::dimensionless, "", closed(1e-14, 1e-2)},
      mc.tolerance, 1e-5);
  std::vector<std::string> keys;
  for (const auto& [k, value] : mc.nominal) keys.push_back(k);
  v.keyed(
      {"nominal",
       "changes to the design for this study, as --set path: value (e.g. wind.speed: 0)"},
      keys, [&](std::size_t n) { mc.nominal.resize(n); },
      [&](std::size_t i) {
        mc.nominal[i].first = keys[i];
        v.keyed_text(mc.nominal[i].second);
      });
  keys.clear();
  for (const UncertainParameter& p : mc.parameters) keys.push_back(p.path);
  v.keyed(
      {"parameters", "what varies: a design-file key path and its distribution"}, keys,
      [&](std::size_t n) { mc.parameters.resize(n); },
      [&](std::size_t i) {
        UncertainParameter& p = mc.parameters[i];
        p.path = keys[i];
        if (v.reading()) {
          // The path must name a number the study may vary; its quantity and unit follow.
          Config scratch;
          bool found = false;
          for (const SchemaField& f : config_numbers(scratch)) {
            if (f.path != p.path) continue;
            found = true;
            v.require(f.info.sampleable, "distribution",
                      "'" + p.path +
                          "' cannot be varied: a study varies site, rail, wind, mass "
                          "properties, motor and aerodynamics.cd (a geometry change would "
                          "rebuild the aerodynamic tables for every sample)");
            p.quantity = f.info.quantity;
            p.unit = std::string(f.info.unit);
          }
          v.require(found, "distribution", "'" + p.path + "' is not a number of the design file");
        }
        const FieldInfo value{p.path, "", p.quantity, p.unit};
        describe_distribution(v, p.distribution, value);
      });
  optional_section(v,
                   {"aero_error",
                    "the framework's aerodynamic error: C_X, C_Y, C_Z, C_l, C_m, C_n each times "
                    "its own (1 + e) per sample"},
                   mc.aero_error, [](ConfigVisitor& v, Distribution& d) {
                     describe_distribution(v, d, {"e", "", Quantity::dimensionless, ""});
                     // e has no design value to be relative to.
                     if (v.reading()) {
                       v.require(!d.bounds_are_relative, "relative_min",
                                 "the aerodynamic error is a fraction already: give min and max");
                       v.require(!d.mean_is_nominal && !d.sd_is_relative, "mean",
                                 "the aerodynamic error has no design value: give mean and sd");
                     }
                   });
}

void describe(ConfigVisitor& v, Config& c) {
  v.text({"name", "the design's name (in outputs)"}, c.name, std::string("unnamed"));
  choice(v,
         {"units",
          "units of the printed text and the report's tables (CSV and JSON files stay SI, the "
          "unit in each column's name); --units overrides it"},
         c.units, kUnitSystems, UnitSystem::si);
  required_section(v, {"site", "the launch site"}, c.site, describe_site);
  required_section(v, {"rail", "the launch rail"}, c.rail, describe_rail);
  defaulted_section(v, {"wind", "the mean wind and turbulence (absent: calm)"}, c.wind,
                    describe_wind);
  required_section(v, {"rocket", "the airframe and its mass properties"}, c.rocket,
                   describe_rocket);
  required_section(v,
                   {"motor",
                    "constant thrust (two of thrust, burn_time, total_impulse; one "
                    "of propellant_mass, isp) or a thrust curve in file"},
                   c.motor_spec, describe_motor);
  required_section(v, {"aerodynamics", "drag, interference and the 17 tables"}, c.aero,
                   describe_aero);
  optional_section(
      v, {"recovery", "parachutes and the body's drag during the descent (simulation.to_landing)"},
      c.recovery, describe_recovery);
  defaulted_section(v, {"requirements", "what the design must meet"}, c.requirements,
                    describe_requirements);
  defaulted_section(v, {"optimization", "`caliber optimize` and `caliber derive`"}, c.optimization,
                    [&](ConfigVisitor& v, OptimizationConfig& o) {
                      describe_optimization(v, o, c.requirements);
                    });
  defaulted_section(v, {"simulation", "how flights are integrated"}, c.simulation,
                    describe_simulation);
  optional_section(v, {"monte_carlo", "the design file's own Monte Carlo study"}, c.monte_carlo,
                   [](ConfigVisitor& v, MonteCarloConfig& mc) { describe(v, mc); });
}

std::vector<SchemaField> config_numbers(Config& config) {
  std::vector<SchemaField> all = schema_numbers([&](ConfigVisitor& v) { describe(v, config); });
  std::vector<SchemaField> out;
  for (SchemaField& f : all) {
    if (f.path.rfind("monte_carlo.", 0) != 0) out.push_back(std::move(f));
  }
  return out;
}

UncertainParameter uncertain_parameter(const std::string& path, const Distribution& d) {
  Config scratch;
  for (const SchemaField& f : config_numbers(scratch)) {
    if (f.path != path) continue;
    if (!f.info.sampleable) {
      throw InputError("'" + path + "' cannot be varied by a Monte Carlo study");
    }
    return {path, d, f.info.quantity, std::string(f.info.unit)};
  }
  throw InputError("'" + path + "' is not a number of the design file");
}

std::string config_reference_markdown() {
  Config scratch;
  return document_schema(
      [&](ConfigVisitor& v) { describe(v, scratch); }, "caliber design file reference",
      "Generated from caliber's configuration schema (lib/io/config_schema.cpp) by `caliber "
      "config-reference`; a test keeps this file equal to the schema. Every number may carry a "
      "unit (`5 in`, `10000 ft`, `83 deg`); a plain number is in the unit shown. Keys marked "
      "\"Monte Carlo may vary it\" can be given a distribution in a study's `parameters`.");
}

const std::vector<OverrideReplacement>& override_replacements() {
  static const std::vector<OverrideReplacement> r{
      {"motor.file",
       {"motor.thrust", "motor.burn_time", "motor.isp", "motor.total_impulse",
        "motor.propellant_mass"}},
      {"motor.thrust", {"motor.file"}},
      {"motor.burn_time", {"motor.file"}},
      {"motor.isp", {"motor.propellant_mass"}},
      {"motor.propellant_mass", {"motor.isp"}},
      {"rocket.fins.sweep_length", {"rocket.fins.sweep_angle"}},
      {"rocket.fins.sweep_angle", {"rocket.fins.sweep_length"}},
      {"wind.file", {"wind.speed", "wind.heading", "wind.from"}},
      {"wind.heading", {"wind.from"}},
      {"wind.from", {"wind.heading"}},
      {"aerodynamics.cd_file", {"aerodynamics.cd"}},
      {"aerodynamics.cd", {"aerodynamics.cd_file"}},
  };
  return r;
}

}  // namespace caliber
