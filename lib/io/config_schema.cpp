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
const EnumWords<Objective> kObjectives{
    {Objective::min_impulse, {"min-impulse", "smallest total impulse"}},
    {Objective::min_liftoff_mass, {"min-liftoff-mass", "lightest rocket at lift-off"}},
    {Objective::robust, {"robust", "largest smallest normalised margin"}},
};
const EnumWords<SolverKind> kSolvers{
    {SolverKind::slsqp, {"slsqp", "NLopt SLSQP"}},
    {SolverKind::cobyla, {"cobyla", "NLopt COBYLA (derivative-free)"}},
    {SolverKind::multistart, {"multistart", "SLSQP from several starts"}},
    {SolverKind::ipopt, {"ipopt", "Ipopt with limited-memory BFGS"}},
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

void describe_site(ConfigVisitor& v, SiteConfig& s) {
  v.quantity({"altitude", "launch site above mean sea level", Quantity::length, "m",
              closed(-500.0, 20000.0), true},
             s.altitude, std::nullopt);
  v.quantity({"temperature_offset", "ISA + offset (hot day > 0)", Quantity::temperature_difference,
              "K", closed(-80.0, 80.0), true},
             s.temperature_offset, 0.0);
  v.quantity({"gravity", "constant gravity", Quantity::acceleration, "m/s^2", positive(30.0), true},
             s.gravity, kStandardGravity);
}

void describe_rail(ConfigVisitor& v, RailConfig& r) {
  v.quantity({"length", "travel along the rail until the rocket is free", Quantity::length, "m",
              positive(100.0), true},
             r.length, std::nullopt);
  v.quantity({"elevation", "rail angle above the horizon", Quantity::angle, "deg",
              positive(deg_to_rad(90.0)), true},
             r.elevation, std::nullopt);
  v.quantity({"friction", "dynamic friction coefficient of the rail guides",
              Quantity::dimensionless, "", closed(0.0, 2.0), true},
             r.friction, 0.0);
}

void describe_wind(ConfigVisitor& v, WindConfig& w) {
  v.quantity({"speed", "constant wind parallel to the ground", Quantity::speed, "m/s",
              closed(0.0, 100.0), true},
             w.speed, 0.0);
  v.quantity(
      {"heading", "direction it blows toward, from the rail's direction; 90 deg = to the right",
       Quantity::angle, "deg", closed(-2 * kPi, 2 * kPi), true},
      w.heading, 0.0);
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
  int word = f.flush_aft ? 0 : -1;
  v.quantity_or_word(
      {"position", "root leading edge aft of the nose tip", Quantity::length, "m", positive(50.0)},
      f.position, word, kAft, std::nullopt);
  if (v.reading()) f.flush_aft = word == 0;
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

void describe_wall(ConfigVisitor& v, WallConfig& w) {
  v.quantity({"thickness", "wall thickness", Quantity::length, "m", positive(0.1)}, w.thickness,
             std::nullopt);
  v.quantity(
      {"density", "material density [kg/m^3]", Quantity::dimensionless, "", positive(30000.0)},
      w.density, std::nullopt);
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
}

void describe_mass(ConfigVisitor& v, MassConfig& m) {
  v.computed_quantity({"empty", "everything but the propellant, payload and motor case included",
                       Quantity::mass, "kg", positive(1e5), true},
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

void describe_rocket(ConfigVisitor& v, RocketConfig& r) {
  v.quantity({"diameter", "body tube outer diameter (the reference length)", Quantity::length, "m",
              positive(2.0)},
             r.diameter, std::nullopt);
  v.quantity({"length", "nose tip to aft end", Quantity::length, "m", positive(50.0)}, r.length,
             std::nullopt);
  v.quantity({"roughness", "surface roughness for skin friction", Quantity::length, "m",
              closed(0.0, 1e-2)},
             r.roughness, 20e-6);
  required_section(v, {"nose", "the nose cone"}, r.nose, describe_nose);
  required_section(v, {"fins", "one set of identical flat fins"}, r.fins, describe_fins);
  bool boattail = r.boattail_length > 0.0;
  v.section({"boattail", "conical boattail at the aft end"}, Presence::optional, boattail, [&] {
    v.quantity({"length", "boattail length", Quantity::length, "m", positive(50.0)},
               r.boattail_length, std::nullopt);
    v.quantity({"aft_diameter", "diameter at the aft end", Quantity::length, "m", positive(2.0)},
               r.boattail_aft_diameter, std::nullopt);
  });
  if (v.reading() && !boattail) r.boattail_length = r.boattail_aft_diameter = 0.0;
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
  // Empty: the envelope the design can fly, 1.2 x optimization.max_mach and at least Mach 2
  // (default_mach_axis, lib/aero/aero_tables.hpp), filled in when the file is resolved.
  v.quantity_list({"mach",
                   "Mach numbers of the tables, increasing (default: from 0.05 to 1.2 x "
                   "optimization.max_mach and at least 2, dense through Mach 1)",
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

void describe_requirements(ConfigVisitor& v, RequirementsConfig& r) {
  v.quantity(
      {"apogee", "target apogee above the launch site", Quantity::length, "m", positive(1e5)},
      r.apogee, 3000.0);
  v.quantity(
      {"apogee_tolerance", "the band is apogee +- tolerance", Quantity::length, "m", positive(1e5)},
      r.apogee_tolerance, 100.0);
  v.quantity({"static_margin_min", "smallest static margin over the ascent [calibers]",
              Quantity::dimensionless, "", closed(0.0, 10.0)},
             r.static_margin_min, 1.0);
  v.quantity({"static_margin_max", "largest static margin over the ascent [calibers]",
              Quantity::dimensionless, "", closed(0.0, 10.0)},
             r.static_margin_max, 2.0);
  v.require(!(r.static_margin_max <= r.static_margin_min), "static_margin_max",
            "must be greater than static_margin_min");
  v.quantity({"payload_mass", "carried payload (part of the empty mass)", Quantity::mass, "kg",
              non_negative(1e5)},
             r.payload_mass, 0.0);
}

void describe_range(ConfigVisitor& v, VariableRange& r, Quantity q, std::string_view unit,
                    std::string_view min_default, std::string_view max_default) {
  v.computed_quantity({"min", "lower bound", q, unit, positive(kInf)}, r.min, min_default);
  v.computed_quantity({"max", "upper bound", q, unit, positive(kInf)}, r.max, max_default);
  v.flag({"frozen", "keep the variable at the design's value"}, r.frozen, false);
  v.require(!(r.max <= r.min), "max", "must be greater than min");
}

void describe_optimization(ConfigVisitor& v, OptimizationConfig& o) {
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
  v.computed_quantity({"design_wind", "cross wind for the static margin at rail exit",
                       Quantity::speed, "m/s", closed(0.0, 50.0)},
                      o.design_wind, "wind.speed");
  v.optional_quantity(
      {"min_rail_exit_speed", "smallest rail-exit speed", Quantity::speed, "m/s", positive(1000.0)},
      o.min_rail_exit_speed);
  v.quantity({"max_mach", "highest Mach of the ascent", Quantity::dimensionless, "", positive(0.9)},
             o.max_mach, 0.8);
  v.optional_quantity(
      {"max_acceleration", "largest acceleration", Quantity::acceleration, "m/s^2", positive(1e4)},
      o.max_acceleration);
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
    q("min", "lower end", d.a);
    q("max", "upper end", d.b);
    v.require(d.b >= d.a, "max", "must not be less than min");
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
  v.quantity(
      {"tolerance", "dopri's relative tolerance", Quantity::dimensionless, "", closed(1e-14, 1e-2)},
      mc.tolerance, 1e-7);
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
                   });
}

void describe(ConfigVisitor& v, Config& c) {
  v.text({"name", "the design's name (in outputs)"}, c.name, std::string("unnamed"));
  required_section(v, {"site", "the launch site"}, c.site, describe_site);
  required_section(v, {"rail", "the launch rail"}, c.rail, describe_rail);
  defaulted_section(v, {"wind", "constant wind (absent: calm)"}, c.wind, describe_wind);
  required_section(v, {"rocket", "the airframe and its mass properties"}, c.rocket,
                   describe_rocket);
  required_section(v,
                   {"motor",
                    "constant thrust (two of thrust, burn_time, total_impulse; one "
                    "of propellant_mass, isp) or a thrust curve in file"},
                   c.motor_spec, describe_motor);
  required_section(v, {"aerodynamics", "drag, interference and the 17 tables"}, c.aero,
                   describe_aero);
  defaulted_section(v, {"requirements", "what the design must meet"}, c.requirements,
                    describe_requirements);
  defaulted_section(v, {"optimization", "`caliber optimize` and `caliber derive`"}, c.optimization,
                    describe_optimization);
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
      {"aerodynamics.cd_file", {"aerodynamics.cd"}},
      {"aerodynamics.cd", {"aerodynamics.cd_file"}},
  };
  return r;
}

}  // namespace caliber
