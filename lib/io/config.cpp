#include "lib/io/config.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "lib/aero/geometry.hpp"
#include "lib/core/errors.hpp"
#include "lib/core/numbers.hpp"
#include "lib/core/units.hpp"
#include "lib/environment/rail.hpp"
#include "lib/io/config_schema.hpp"
#include "lib/io/drag_file.hpp"
#include "lib/io/example_config.hpp"
#include "lib/io/motor_catalog.hpp"
#include "lib/io/motor_file.hpp"
#include "lib/io/yaml_reader.hpp"
#include "lib/mass/airframe_mass.hpp"
#include "lib/mass/mass_design.hpp"
#include "lib/mass/shapes.hpp"

namespace caliber {
namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A key path split at dots; "grid.mach[2]" gives "grid", "mach", "[2]".
std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  std::string current;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const char c = path[i];
    if (c == '.') {
      parts.push_back(current);
      current.clear();
    } else if (c == '[') {
      parts.push_back(current);
      current = "[";
    } else {
      current.push_back(c);
      if (c == ']') {
        parts.push_back(current);
        current.clear();
        if (i + 1 < path.size() && path[i + 1] == '.') ++i;
      }
    }
  }
  if (!current.empty() || parts.empty()) parts.push_back(current);
  return parts;
}

std::optional<std::size_t> list_index(const std::string& part) {
  if (part.size() < 3 || part.front() != '[' || part.back() != ']') return std::nullopt;
  const auto i = try_parse_number(part.substr(1, part.size() - 2));
  if (!i || *i < 0 || *i != std::floor(*i) || *i > 1e6) return std::nullopt;
  return static_cast<std::size_t>(*i);
}

void remove_path(YAML::Node root, const std::string& path) {
  const auto parts = split_path(path);
  YAML::Node node = root;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    if (!node.IsMap()) return;
    YAML::Node next = lookup(node, parts[i]);
    if (!next.IsDefined()) return;
    node.reset(next);
  }
  if (node.IsMap() && lookup(node, parts.back()).IsDefined()) node.remove(parts.back());
}

bool has_path(const YAML::Node& root, const std::string& path) {
  YAML::Node node = root;
  for (const std::string& part : split_path(path)) {
    if (!node.IsMap()) return false;
    YAML::Node next = lookup(node, part);
    if (!next.IsDefined()) return false;
    node.reset(next);
  }
  return true;
}

// The value of a --set: a list or a mapping when it is written as one ("[0.1, 0.5]",
// "{min: 1, max: 2}"), otherwise the text as a scalar ("5 in").
YAML::Node override_value(const Override& o) {
  const std::string_view v = trim_blanks(o.value);
  if (!v.empty() && (v.front() == '[' || v.front() == '{')) {
    try {
      return YAML::Load(std::string(v));
    } catch (const YAML::ParserException& e) {
      throw InputError("--set " + o.path + ": not a valid YAML list or mapping: " + e.msg);
    }
  }
  return YAML::Node(std::string(v));
}

// Puts one --set value into the document, creating mappings on the way; "list[i]" addresses an
// existing item of a list.
void set_override(YAML::Node root, const Override& o) {
  const auto parts = split_path(o.path);
  YAML::Node node = root;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const bool last = i + 1 == parts.size();
    if (const auto index = list_index(parts[i])) {
      if (!node.IsSequence() || *index >= node.size()) {
        throw InputError("--set " + o.path + ": there is no item " + std::to_string(*index) +
                         " of " + (i > 0 ? parts[i - 1] : std::string("the document")));
      }
      if (last) {
        node[*index] = override_value(o);
        return;
      }
      YAML::Node item = node[*index];
      node.reset(item);
      continue;
    }
    if (last) {
      node[parts[i]] = override_value(o);
      return;
    }
    const YAML::Node child = lookup(node, parts[i]);
    const bool into_list = list_index(parts[i + 1]).has_value();
    if (!child.IsDefined() || (!into_list && !child.IsMap())) {
      node[parts[i]] = YAML::Node(YAML::NodeType::Map);
    }
    YAML::Node next = node[parts[i]];
    node.reset(next);
  }
}

// Applies --set overrides to the document before it is read, so that the values are checked
// like any other (and reported as "--set path" instead of a line). Setting one spelling of a
// value removes the other (override_replacements(): motor.file replaces constant thrust).
void apply_overrides(YAML::Node root, const std::vector<Override>& overrides) {
  std::set<std::string> set_paths;
  for (const Override& o : overrides) set_paths.insert(o.path);
  for (const Override& o : overrides) {
    for (const OverrideReplacement& r : override_replacements()) {
      if (r.path != o.path) continue;
      for (const std::string& p : r.replaces) {
        if (!set_paths.count(p)) remove_path(root, p);
      }
    }
  }
  // Constant thrust takes two of thrust, burn time and impulse: a --set of one replaces the one
  // not set, keeping the burn time when possible (the framework's rule for a new impulse).
  if (!has_path(root, "motor.file") && !set_paths.count("motor.file")) {
    const std::array<std::string, 3> triple{"motor.thrust", "motor.total_impulse",
                                            "motor.burn_time"};
    bool any_set = false;
    int present = 0;
    for (const auto& k : triple) {
      any_set |= set_paths.count(k) > 0;
      present += has_path(root, k) || set_paths.count(k);
    }
    for (const auto& k : triple) {
      if (!any_set || present <= 2) break;
      if (!set_paths.count(k) && has_path(root, k)) {
        remove_path(root, k);
        --present;
      }
    }
  }
  for (const Override& o : overrides) set_override(root, o);
}

std::string with_unit(double value, std::string_view unit) {
  return unit.empty() ? format_number(value) : format_number(value) + " " + std::string(unit);
}

YAML::Node parse_document(std::string_view yaml, const std::string& source) {
  YAML::Node document;
  try {
    document = YAML::Load(std::string(yaml));
  } catch (const YAML::ParserException& e) {
    throw InputError(source + ":" + std::to_string(e.mark.line + 1) + ":" +
                     std::to_string(e.mark.column + 1) + ": not valid YAML: " + e.msg);
  }
  if (!document.IsDefined() || document.IsNull()) document = YAML::Node(YAML::NodeType::Map);
  return document;
}

// After reading: the values that follow from others (the motor, the drag curve, the table
// grid, fin dimensions, defaults that depend on the design), and the checks between values.
// Each value was valid alone; together they must make a rocket.
class Resolver {
 public:
  Resolver(YamlReader& reader, const YAML::Node& document, Config& config)
      : reader_(reader), document_(document), c_(config) {}

  void run() {
    resolve_geometry();
    resolve_environment();
    resolve_motor();
    resolve_aero();
    check_shape();
    if (!reader_.errors().empty()) return;
    resolve_mass();
    if (!reader_.errors().empty()) return;
    resolve_optimization();
    resolve_requirements();
    check_physics();
  }

 private:
  // Records a problem at a key path, located at that key's line when the document has it.
  void bad(const std::string& path, const std::string& message) {
    YAML::Node node = document_;
    for (const std::string& part : split_path(path)) {
      if (!node.IsMap() || !lookup(node, part).IsDefined()) break;
      YAML::Node next = lookup(node, part);
      node.reset(next);
    }
    reader_.error(node, path, message);
  }

  // Fin dimensions of the shapes given by fewer numbers; the name of an unnamed set.
  static void resolve_fins(FinConfig& f, const std::string& name) {
    if (f.name.empty()) f.name = name;
    if (f.shape == FinShape::clipped_delta) {
      // The framework's family: root 2D, tip D, span D, 45 deg leading-edge sweep.
      f.root_chord = 2.0 * f.size;
      f.tip_chord = f.size;
      f.span = f.size;
      f.sweep_length = f.size;
    } else {
      f.size = 0.0;
    }
    if (f.shape == FinShape::elliptical) f.tip_chord = f.sweep_length = 0.0;
  }

  void resolve_geometry() {
    RocketConfig& r = c_.rocket;
    if (r.nose.shape == NoseShape::lv_haack) r.nose.parameter = 1.0 / 3.0;
    if (r.nose.shape == NoseShape::conical || r.nose.shape == NoseShape::ogive ||
        r.nose.shape == NoseShape::ellipsoid || r.nose.shape == NoseShape::von_karman) {
      r.nose.parameter = 0.0;
    }
    if (r.general_form()) {
      // Each part starts at the diameter before it unless it says otherwise; a step in
      // diameter would be a surface the aerodynamic model does not see.
      double before = kNaN, x = r.nose.length, last_tube_end = r.nose.length, largest = 0.0;
      for (std::size_t i = 0; i < r.body.size(); ++i) {
        BodyPartConfig& p = r.body[i];
        const std::string path =
            "rocket.body[" + std::to_string(i) + "]." + (p.transition ? "transition" : "tube");
        if (p.name.empty()) {
          p.name = std::string(p.transition ? "transition " : "tube ") + std::to_string(i + 1);
        }
        if (std::isnan(p.fore_diameter)) {
          if (i == 0) {
            bad(path + (p.transition ? ".fore_diameter" : ".diameter"),
                "missing: the first body part gives the diameter the nose's base joins");
            return;
          }
          p.fore_diameter = before;
        }
        if (!p.transition) p.aft_diameter = p.fore_diameter;
        // Joints within 1 % (a nose a little narrower than its tube, as drawn) are joints.
        if (i > 0 && std::abs(p.fore_diameter - before) > 1e-2 * before) {
          bad(path + (p.transition ? ".fore_diameter" : ".diameter"),
              "a step from " + with_unit(before, "m") + " to " + with_unit(p.fore_diameter, "m") +
                  " at " + with_unit(x, "m") +
                  ": join different diameters with a transition (the aerodynamic model has no "
                  "steps)");
        }
        x += p.length;
        if (!p.transition) last_tube_end = x;
        largest = std::max({largest, p.fore_diameter, p.aft_diameter});
        before = p.aft_diameter;
      }
      r.length = x;
      r.diameter = largest;
      r.boattail_length = x - last_tube_end;
      r.boattail_aft_diameter = before;
    }
    resolve_fins(r.fins, "fins");
    for (std::size_t i = 0; i < r.more_fins.size(); ++i) {
      resolve_fins(r.more_fins[i], "fins " + std::to_string(i + 2));
    }
    auto flush = [&](FinConfig& f) {
      if (f.flush_aft) f.position = r.length - r.boattail_length - f.root_chord;
    };
    flush(r.fins);
    for (FinConfig& f : r.more_fins) flush(f);
  }

  // The measured atmosphere and wind files, read once; the directions that need the rail's
  // azimuth.
  void resolve_environment() {
    auto load = [&](MeasuredFile& m, const std::string& key) {
      try {
        m.data = std::make_shared<const AtmosphereData>(read_atmosphere_file(m.file));
      } catch (const InputError& e) {
        bad(key, e.what());
      }
    };
    SiteConfig& site = c_.site;
    if (site.atmosphere) {
      load(*site.atmosphere, "site.atmosphere.file");
      if (site.atmosphere->data) {
        if (!site.atmosphere->data->has_atmosphere()) {
          bad("site.atmosphere.file",
              site.atmosphere->file +
                  " has no temperature or pressure (a wind-only file belongs in wind.file)");
        } else {
          try {
            site.atmosphere->data->profile(site.altitude);
          } catch (const InputError& e) {
            bad("site.atmosphere.file", e.what());
          }
        }
      }
    }
    WindConfig& w = c_.wind;
    const bool azimuth = c_.rail.azimuth.has_value();
    if (w.from && !azimuth) {
      bad("wind.from",
          "a meteorological direction needs rail.azimuth (the rail's direction from north) to "
          "place the wind in the launch frame");
    }
    if (site.latitude && !azimuth) {
      bad("site.latitude",
          "a map of the flight needs rail.azimuth (the rail's direction from north)");
    }
    if (w.model == WindModelKind::profile) {
      load(w.profile, "wind.file");
      if (w.profile.data && !w.profile.data->has_wind()) {
        bad("wind.file", w.profile.file + " has no wind speed and direction");
        w.profile.data.reset();
      }
      if (!azimuth) {
        bad("wind.file",
            "a wind file's directions are meteorological: it needs rail.azimuth (the rail's "
            "direction from north)");
      }
    }
    if (!reader_.errors().empty()) return;
    try {
      c_.wind_model();
    } catch (const InputError& e) {
      bad("wind", e.what());
    }
    if (c_.recovery) {
      const std::vector<ParachuteConfig>& p = c_.recovery->parachutes;
      for (std::size_t i = 0; i < p.size(); ++i) {
        const std::string path = "recovery.parachutes[" + std::to_string(i) + "]";
        if (p[i].name.empty()) bad(path + ".name", "a parachute needs a name");
        for (std::size_t k = 0; k < i; ++k) {
          if (p[k].name == p[i].name) bad(path + ".name", "'" + p[i].name + "' is named twice");
        }
        if (p[i].released_by.empty()) continue;
        bool found = false;
        for (std::size_t k = 0; k < p.size(); ++k) found |= k != i && p[k].name == p[i].released_by;
        if (!found) {
          bad(path + ".released_by",
              "'" + p[i].released_by + "' is not the name of another parachute");
        }
      }
    }
  }

  void resolve_motor() {
    MotorConfig& spec = c_.motor_spec;
    try {
      if (!spec.file.empty()) {
        if (spec.thrust || spec.burn_time || spec.isp) {
          bad("motor.file",
              "a thrust curve defines its own thrust and burn time: remove thrust, burn_time and "
              "isp, or remove file");
          return;
        }
        if (spec.total_impulse && spec.scaling == MotorScaling::fixed) {
          bad("motor.total_impulse",
              "a motor from a file is used as it is: remove total_impulse, or set scaling: "
              "thrust (or time) to design a motor of this curve's shape");
          return;
        }
        // Any format (RASP .eng with or without header, RockSim .rse, thrust CSV); the design
        // file's propellant mass wins over the file's.
        const MotorFile file = read_motor_file(spec.file);
        Motor motor = file.motor(spec.propellant_mass);
        // The dry part is the loaded motor less the propellant that burns.
        std::optional<double> dry = file.case_mass();
        if (file.total_mass && spec.propellant_mass) {
          dry = *file.total_mass - *spec.propellant_mass;
          if (*dry < 0.0) {
            bad("motor.propellant_mass", "is more than the motor's total mass in its file (" +
                                             format_number(*file.total_mass) + " kg)");
            return;
          }
        }
        c_.motor_facts = {dry, file.length, file.diameter};
        if (spec.total_impulse) {
          motor = motor.scaled_to_impulse(*spec.total_impulse, spec.scaling == MotorScaling::time
                                                                   ? ImpulseScaling::time
                                                                   : ImpulseScaling::thrust);
        }
        c_.motor = motor;
        return;
      }
      const int given =
          spec.thrust.has_value() + spec.burn_time.has_value() + spec.total_impulse.has_value();
      if (given != 2) {
        bad("motor.thrust",
            "a constant-thrust motor needs exactly two of thrust, burn_time and total_impulse "
            "(got " +
                std::to_string(given) + "), or a thrust curve in file");
        return;
      }
      if (spec.propellant_mass.has_value() == spec.isp.has_value()) {
        bad("motor.propellant_mass", "give exactly one of propellant_mass and isp");
        return;
      }
      const double thrust = spec.thrust ? *spec.thrust : *spec.total_impulse / *spec.burn_time;
      const double burn_time =
          spec.burn_time ? *spec.burn_time : *spec.total_impulse / *spec.thrust;
      // m_p = I / (Isp g0) (docs/models.md, "Propulsion and mass").
      const double propellant = spec.propellant_mass
                                    ? *spec.propellant_mass
                                    : thrust * burn_time / (*spec.isp * kStandardGravity);
      if (!std::isfinite(thrust) || !std::isfinite(burn_time) || !std::isfinite(propellant)) {
        return;  // an invalid value, already reported
      }
      c_.motor = Motor::constant(thrust, burn_time, propellant);
    } catch (const InputError& e) {
      bad(spec.file.empty() ? "motor.thrust" : "motor.file", e.what());
    }
  }

  void resolve_aero() {
    AeroConfig& a = c_.aero;
    switch (a.drag_source) {
      case DragSource::constant:
        if (std::isfinite(a.cd)) a.drag = DragCurve::constant(a.cd);
        break;
      case DragSource::file:
        try {
          a.drag = read_drag_csv(a.cd_file).curve;
        } catch (const InputError& e) {
          bad("aerodynamics.cd_file", e.what());
        }
        break;
      case DragSource::build_up:
        break;  // computed by the aerodynamic model where it is needed
    }
    // Default Mach axis of the tables: the envelope the design can fly, 1.2 times the
    // requirement's Mach bound and at least Mach 2 (lib/aero/aero_tables.hpp).
    if (a.grid_spec.mach.empty()) {
      a.grid_spec.mach = default_mach_axis(1.2 * c_.requirements.max_mach);
    }
    a.grid = a.grid_spec.grid();
  }

  // The motor's place and the mass model: the empty mass defaults to the parts' sum; the model
  // must build (every part physical, enough given to know the propellant's CG).
  void resolve_mass() {
    MotorConfig& m = c_.motor_spec;
    if (m.position_aft) m.position = c_.rocket.length;
    MassConfig& mass = c_.rocket.mass;
    try {
      if (std::isnan(mass.empty)) {
        Config parts = c_;
        parts.rocket.mass.empty = kNaN;
        MassModelParameters p = parts.mass_parameters();
        p.empty_mass.reset();
        mass.empty = MassModel::build(p).empty().mass;
      }
      const MassModel model = c_.mass_model();
      if (std::isnan(c_.aero.moment_reference)) c_.aero.moment_reference = model.empty().cg;
    } catch (const InputError& e) {
      bad("rocket.mass", e.what());
    }
  }

  // Bounds that default to the nominal design's values.
  void resolve_optimization() {
    OptimizationConfig& o = c_.optimization;
    const double impulse = c_.motor.total_impulse();
    const double mass = c_.rocket.mass.empty;
    const FinConfig& f = c_.rocket.fins;
    const double size = f.shape == FinShape::clipped_delta ? f.size : f.span;
    auto fill = [](VariableRange& r, double lo, double hi) {
      if (std::isnan(r.min)) r.min = lo;
      if (std::isnan(r.max)) r.max = hi;
    };
    fill(o.impulse, 0.5 * impulse, 2.0 * impulse);
    fill(o.empty_mass, 0.7 * mass, 1.3 * mass);
    fill(o.fin_size, 0.5 * size, 2.0 * size);
    for (const auto& [key, r] :
         {std::pair{"impulse", &o.impulse}, std::pair{"empty_mass", &o.empty_mass},
          std::pair{"fin_size", &o.fin_size}}) {
      if (!(r->max > r->min)) {
        bad(std::string("optimization.") + key + ".max",
            "must be greater than min (" + format_number(r->min) + ")");
      }
    }
    if (std::isnan(o.design_wind)) o.design_wind = c_.rail_top_wind_speed();
  }

  // The rule preset's values where the file gives none (requirements.preset).
  void resolve_requirements() {
    RequirementsConfig& r = c_.requirements;
    const bool min_given = !std::isnan(r.static_margin_min);
    switch (r.preset) {
      case RulePreset::framework:
        // docs/models.md: 1 <= static margin <= 2 calibers during the whole ascent.
        if (!min_given) r.static_margin_min = 1.0;
        if (!r.static_margin_max) r.static_margin_max = 2.0;
        break;
      case RulePreset::spaceport_america_cup:
        // Design, Test & Evaluation Guide: at least 1.5 calibers at launch-rail departure
        // (here with the launch wind's angle of attack), designed to 2 nominally; a rail
        // departure speed of at least 100 ft/s; thrust-to-weight at least 5:1.
        if (!min_given) r.static_margin_min = 2.0;
        if (std::isnan(r.launch_wind_margin)) r.launch_wind_margin = 1.5;
        if (!r.min_rail_exit_speed) r.min_rail_exit_speed = 100.0 * 0.3048;
        if (!r.min_thrust_to_weight) r.min_thrust_to_weight = 5.0;
        break;
      case RulePreset::launch_canada:
        // At least 1.5 calibers or 10 % of the rocket's length, whichever is more; at most 6.
        if (!min_given) {
          r.static_margin_min = std::max(1.5, 0.1 * c_.rocket.length / c_.rocket.diameter);
        }
        if (!r.static_margin_max) r.static_margin_max = 6.0;
        break;
      case RulePreset::none:
        if (!min_given) {
          bad("requirements.static_margin_min",
              "required with preset none (the smallest static margin over the ascent, in "
              "calibers)");
          return;
        }
        break;
    }
    if (std::isnan(r.launch_wind_margin)) r.launch_wind_margin = r.static_margin_min;
    if (r.static_margin_max && !(*r.static_margin_max > r.static_margin_min)) {
      bad("requirements.static_margin_max", "must be greater than static_margin_min (" +
                                                format_number(r.static_margin_min) + " cal)");
    }
  }

  // What the mass model's shells need before they are built: a body aft of the nose.
  void check_shape() {
    const RocketConfig& r = c_.rocket;
    if (r.nose.length >= r.length) {
      bad("rocket.nose.length", "the nose (" + with_unit(r.nose.length, "m") +
                                    ") must be shorter than the rocket (" +
                                    with_unit(r.length, "m") + ")");
    }
  }

  void check_physics() {
    RocketConfig& r = c_.rocket;
    const bool general = r.general_form();
    const double nose_base = general ? r.body.front().fore_diameter : r.diameter;
    if (r.nose.shape == NoseShape::secant_ogive) {
      const double min_ratio = 0.5 * nose_base / std::hypot(r.nose.length, 0.5 * nose_base);
      if (r.nose.parameter < min_ratio) {
        bad("rocket.nose.parameter", "a secant ogive's arc radius ratio must be at least " +
                                         format_number(min_ratio) +
                                         " (the arc must reach the base)");
      }
    }
    if (!general && r.boattail_length > 0.0) {
      if (r.boattail_aft_diameter >= r.diameter) {
        bad("rocket.boattail.aft_diameter",
            "a boattail narrows the body: the aft diameter must be less than the body diameter " +
                with_unit(r.diameter, "m"));
      }
      if (r.nose.length + r.boattail_length >= r.length) {
        bad("rocket.boattail.length", "nose and boattail together are longer than the rocket");
      }
    }
    const double base_diameter = r.airframe().aft_diameter();
    if (c_.motor_spec.nozzle_exit_diameter > base_diameter) {
      bad("motor.nozzle_exit_diameter",
          "the nozzle exit is wider than the base (" + with_unit(base_diameter, "m") + ")");
    }
    auto check_fins = [&](const FinConfig& f, const std::string& path) {
      if (f.position < r.nose.length || f.position + f.root_chord > r.length + 1e-12) {
        bad(path + ".position",
            "the fin root (" + with_unit(f.position, "m") + " to " +
                with_unit(f.position + f.root_chord, "m") +
                " aft of the nose tip) must lie on the body between the nose base and the aft "
                "end (" +
                with_unit(r.nose.length, "m") + " to " + with_unit(r.length, "m") + ")");
      }
    };
    check_fins(r.fins, general ? "rocket.fin_sets[0]" : "rocket.fins");
    for (std::size_t i = 0; i < r.more_fins.size(); ++i) {
      check_fins(r.more_fins[i], "rocket.fin_sets[" + std::to_string(i + 1) + "]");
    }
    if (const RailGuidesConfig* g = r.guides()) {
      const std::string key = r.rail_buttons ? "rocket.rail_buttons" : "rocket.launch_lug";
      if (g->aft > r.length) {
        bad(key + ".aft", "the aft guide (" + with_unit(g->aft, "m") +
                              ") lies behind the rocket's aft end (" + with_unit(r.length, "m") +
                              ")");
      } else if (!(c_.rail_travel() > 0.0)) {
        bad("rail.length", "the rail (" + with_unit(c_.rail.length, "m") +
                               ") is no longer than the aft rail guide's distance from the "
                               "rocket's aft end (" +
                               with_unit(r.length - g->aft, "m") +
                               "): the rocket would be free before it moves");
      }
    }
    const MassModel model = c_.mass_model();
    for (const auto& [key, cg] :
         {std::pair{"loaded", model.loaded().cg}, std::pair{"empty", model.empty().cg}}) {
      if (!(cg > 0.0 && cg < r.length)) {
        bad(std::string("rocket.mass.cg.") + key, "the CG (" + with_unit(cg, "m") +
                                                      ") must lie on the rocket (length " +
                                                      with_unit(r.length, "m") + ")");
      }
    }
    // A motor may stand out of its mount behind the airframe (OpenRocket's overhang), but its
    // fore end must be inside the rocket.
    const double case_length =
        c_.motor_spec.case_length.value_or(c_.motor_facts.length.value_or(0.0));
    if (c_.motor_spec.position - case_length > r.length + 1e-9) {
      bad("motor.position", "the motor's aft end (" + with_unit(c_.motor_spec.position, "m") +
                                ") lies more than its length (" + with_unit(case_length, "m") +
                                ") behind the rocket's (" + with_unit(r.length, "m") + ")");
    }
    const double liftoff_mass = model.loaded().mass;
    if (const auto why = liftoff_problem(c_.motor.max_thrust(), liftoff_mass, c_.site.gravity,
                                         c_.rail.elevation, c_.rail.friction)) {
      bad("motor", *why);
    }
  }

  YamlReader& reader_;
  YAML::Node document_;
  Config& c_;
};

}  // namespace

AeroGrid AeroGridSpec::grid() const {
  auto linspace = [](double a, double b, int n) {
    std::vector<double> v(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) v[static_cast<std::size_t>(i)] = a + (b - a) * i / (n - 1);
    return v;
  };
  AeroGrid g;
  g.alpha = linspace(-alpha_max, alpha_max, alpha_points);
  g.beta = beta_points == 1 ? std::vector<double>{0.0} : linspace(-beta_max, beta_max, beta_points);
  g.mach = mach;
  return g;
}

IntegratorSettings SimulationConfig::integrator_settings() const {
  IntegratorSettings s;
  s.method = integrator;
  s.step = step;
  s.tolerance = tolerance;
  s.max_time = max_time;
  s.output_interval = output_interval;
  return s;
}

double RocketConfig::reference_area() const { return 0.25 * kPi * diameter * diameter; }

Airframe RocketConfig::airframe() const {
  Airframe a;
  if (general_form()) {
    a.nose = {nose.shape, nose.length, body.front().fore_diameter, nose.parameter};
    for (const BodyPartConfig& p : body) {
      a.sections.push_back({p.name, p.length, p.fore_diameter, p.aft_diameter});
    }
  } else {
    a.nose = {nose.shape, nose.length, diameter, nose.parameter};
    const double tube = length - nose.length - boattail_length;
    a.sections.push_back({"body tube", tube, diameter, diameter});
    if (boattail_length > 0.0) {
      a.sections.push_back({"boattail", boattail_length, diameter, boattail_aft_diameter});
    }
  }
  a.fin_sets.push_back(static_cast<const FinSet&>(fins));
  for (const FinConfig& f : more_fins) a.fin_sets.push_back(static_cast<const FinSet&>(f));
  if (rail_buttons) {
    a.guides.kind = RailGuides::Kind::buttons;
    a.guides.height = rail_buttons->height.value_or(0.0);
    a.guides.width = rail_buttons->diameter.value_or(0.0);
  } else if (launch_lug) {
    a.guides.kind = RailGuides::Kind::lug;
    a.guides.height = a.guides.width = launch_lug->diameter.value_or(0.0);
  }
  if (const RailGuidesConfig* g = guides()) {
    a.guides.fore_position = g->fore;
    a.guides.aft_position = g->aft;
  }
  a.roughness = roughness;
  return a;
}

MassModelParameters Config::mass_parameters() const {
  const MassConfig& m = rocket.mass;
  MassModelParameters p;
  const Airframe a = rocket.airframe();
  // The shells: each part's own wall or mass, else the airframe's walls (mass.walls); a part
  // with neither has no shell (its mass is among the components).
  auto check_wall = [](const WallConfig& w, const std::string& what) {
    if (!(w.thickness > 0.0 && w.density > 0.0)) {
      throw InputError(what + ": a wall needs a thickness > 0 m and a density > 0 kg/m^3");
    }
  };
  const std::optional<WallConfig> nose_wall = rocket.nose.wall ? rocket.nose.wall : m.nose_wall;
  if (rocket.nose.mass || nose_wall) {
    // Every Monte Carlo sample rebuilds its mass model from the same nose (a sample varies
    // masses, never the geometry), and the nose's profile and shell integrals were 70 % of a
    // 2DOF sample's time: the last nose's shell is kept per thread, computed from the same
    // inputs, so the same numbers.
    struct NoseShell {
      Nose nose;
      std::optional<double> mass;
      std::optional<WallConfig> wall;
      MassComponent shell;
    };
    thread_local std::optional<NoseShell> last;
    if (!(last && last->nose == a.nose && last->mass == rocket.nose.mass &&
          last->wall == nose_wall)) {
      const NoseGeometry nose = make_nose_geometry(a.nose);
      double mass = 0.0;
      if (rocket.nose.mass) {
        mass = *rocket.nose.mass;
      } else {
        check_wall(*nose_wall, "the nose");
        mass = shell_area(nose.x, nose.r) * nose_wall->thickness * nose_wall->density;
      }
      last = NoseShell{a.nose, rocket.nose.mass, nose_wall,
                       shell_of_revolution({"nose"}, mass, nose.x, nose.r)};
    }
    p.components.push_back(last->shell);
  }
  for (std::size_t i = 0; i < a.sections.size(); ++i) {
    const BodySection& s = a.sections[i];
    const BodyPartConfig* part = rocket.general_form() ? &rocket.body[i] : nullptr;
    std::optional<WallConfig> wall = part && part->wall ? part->wall : m.body_wall;
    const std::optional<double> own = part ? part->mass : std::nullopt;
    if (!own && !wall) continue;
    const double x0 = a.section_start(i), r0 = 0.5 * s.fore_diameter, r1 = 0.5 * s.aft_diameter;
    double mass = 0.0;
    if (own) {
      mass = *own;
    } else {
      check_wall(*wall, s.name);
      const double area = s.is_tube() ? tube_area(s.length, r0) : frustum_area(s.length, r0, r1);
      mass = area * wall->thickness * wall->density;
    }
    p.components.push_back(s.is_tube() ? thin_tube({s.name}, mass, x0, s.length, r0)
                                       : conical_shell({s.name}, mass, x0, s.length, r0, r1));
  }
  // Fin sets from their planform: the set's own density or mass, else mass.fin_density.
  for (std::size_t i = 0; i < a.fin_sets.size(); ++i) {
    const FinConfig& f = i == 0 ? rocket.fins : rocket.more_fins[i - 1];
    std::optional<double> density = f.density ? f.density : m.fin_density;
    if (f.mass) {
      const double plates =
          f.count * planform_moments(fin_planform(a.fin_sets[i])).area * f.thickness;
      density = *f.mass / plates;
    }
    if (density) p.fin_sets.push_back(airframe_fin_mass(a, i, *density));
  }
  for (const MassComponentConfig& c : m.components) {
    const PartLabel label{c.name, c.role};
    switch (c.shape) {
      case ComponentShape::point:
        p.components.push_back(point_mass(label, c.mass, c.position));
        break;
      case ComponentShape::cylinder:
        p.components.push_back(
            solid_cylinder(label, c.mass, c.position, c.length, 0.5 * c.diameter));
        break;
      case ComponentShape::hollow_cylinder:
        p.components.push_back(hollow_cylinder(label, c.mass, c.position, c.length,
                                               0.5 * c.diameter, 0.5 * c.inner_diameter));
        break;
      case ComponentShape::tube:
        p.components.push_back(thin_tube(label, c.mass, c.position, c.length, 0.5 * c.diameter));
        break;
    }
    MassComponent& added = p.components.back();
    if (c.roll_inertia) added.inertia.x() = *c.roll_inertia;
    if (c.pitch_inertia) added.inertia.y() = added.inertia.z() = *c.pitch_inertia;
  }
  if (std::isfinite(m.empty)) p.empty_mass = m.empty;
  p.adjust = m.adjust;
  p.ballast_position = m.ballast_position;
  p.empty = {m.dry.cg, m.dry.roll, m.dry.pitch, m.dry.yaw};
  p.loaded = {m.loaded.cg, m.loaded.roll, m.loaded.pitch, m.loaded.yaw};
  // The motor: its dry part from the design file, else from its file's header; the grain as
  // given, else a solid grain filling the case.
  const MotorConfig& spec = motor_spec;
  MotorMass& mm = p.motor;
  mm.name = motor.name();
  mm.aft_position = spec.position;
  mm.propellant_mass = motor.propellant_mass();
  mm.case_length = spec.case_length.value_or(motor_facts.length.value_or(0.0));
  mm.case_diameter = spec.case_diameter.value_or(motor_facts.diameter.value_or(0.0));
  mm.case_mass = spec.case_mass.value_or(motor_facts.case_mass.value_or(0.0));
  if (spec.structural_ratio && spec.designable()) {
    mm.case_mass = case_mass_for_ratio(mm.propellant_mass, *spec.structural_ratio);
  }
  if (spec.grain) {
    mm.grain = GrainGeometry{0.5 * spec.grain->outer_diameter, 0.5 * spec.grain->core_diameter,
                             spec.grain->length};
    mm.grain_aft_offset = spec.grain->aft_offset;
  } else if (mm.case_length > 0.0 && mm.case_diameter > 0.0) {
    mm.grain = GrainGeometry{0.5 * mm.case_diameter, 0.0, mm.case_length};
  }
  return p;
}

MassModel Config::mass_model() const { return MassModel::build(mass_parameters()); }

double Config::rail_travel() const {
  const RailGuidesConfig* g = rocket.guides();
  return g ? rail.length - (rocket.length - g->aft) : rail.length;
}

Atmosphere Config::atmosphere() const {
  if (site.atmosphere && site.atmosphere->data) {
    return Atmosphere::from_profile(site.atmosphere->data->profile(site.altitude),
                                    site.temperature_offset);
  }
  return Atmosphere(site.temperature_offset);
}

double WindConfig::launch_heading(std::optional<double> rail_azimuth) const {
  if (!from) return heading;
  if (!rail_azimuth) {
    throw InputError("wind.from: a meteorological direction needs rail.azimuth");
  }
  return launch_frame_heading(*from, *rail_azimuth);
}

TurbulenceSettings TurbulenceConfig::settings(double site_altitude) const {
  TurbulenceSettings s = TurbulenceSettings::for_severity(intensity, spectrum);
  if (sigma) s.sigma = *sigma;
  s.site_altitude = site_altitude;
  s.top = top;
  return s;
}

std::shared_ptr<const WindModel> Config::wind_model() const {
  const WindConfig& w = wind;
  constexpr double kNoCap = std::numeric_limits<double>::infinity();
  switch (w.model) {
    case WindModelKind::constant:
      if (w.speed == 0.0) return nullptr;
      return std::make_shared<const ConstantWind>(w.speed, w.launch_heading(rail.azimuth));
    case WindModelKind::power_law:
      if (w.speed == 0.0) return nullptr;
      return std::make_shared<const PowerLawWind>(w.speed, w.launch_heading(rail.azimuth),
                                                  w.reference_height, w.exponent,
                                                  w.top.value_or(kNoCap));
    case WindModelKind::logarithmic:
      if (w.speed == 0.0) return nullptr;
      return std::make_shared<const LogarithmicWind>(w.speed, w.launch_heading(rail.azimuth),
                                                     w.reference_height, w.roughness,
                                                     w.top.value_or(kNoCap));
    case WindModelKind::profile:
      if (!w.profile.data) throw InputError("wind.file: the wind profile was not read");
      if (!rail.azimuth) throw InputError("wind.file: a wind profile needs rail.azimuth");
      return w.profile.data->wind(site.altitude, *rail.azimuth);
  }
  return nullptr;
}

double Config::rail_top_wind_speed() const {
  const std::shared_ptr<const WindModel> w = wind_model();
  if (!w) return 0.0;
  const Eigen::Vector3d v = w->velocity(rail_top_height());
  return std::hypot(v.x(), v.y());
}

Config with_catalog_motor(const Config& design, const CatalogMotor& motor) {
  Config c = design;
  MotorConfig& spec = c.motor_spec;
  // What the catalog file says replaces what the design said of its own motor; where the motor
  // sits (position, nozzle) stays the airframe's.
  spec.file = motor.file;
  spec.thrust.reset();
  spec.burn_time.reset();
  spec.total_impulse.reset();
  spec.propellant_mass.reset();
  spec.isp.reset();
  spec.scaling = MotorScaling::fixed;
  spec.case_mass.reset();
  spec.case_length.reset();
  spec.case_diameter.reset();
  spec.grain.reset();
  spec.structural_ratio.reset();
  spec.catalog.reset();
  c.motor = motor.motor;
  c.motor_facts = {motor.total_mass - motor.propellant_mass, motor.length, motor.diameter};
  c.mass_model();  // throws for a motor the airframe cannot hold
  return c;
}

bool Config::same_values(const Config& other) const {
  Config a = *this, b = other;
  a.source = b.source = "";
  return a == b;
}

AeroModelOptions aero_model_options(const Config& c) {
  AeroModelOptions o;
  o.interference = c.aero.interference;
  o.mac = c.aero.interference == Interference::classical_barrowman
              ? MacIntegration::openrocket_strips
              : MacIntegration::exact;
  o.site_altitude = c.site.altitude;
  o.temperature_offset = c.site.temperature_offset;
  o.nozzle_exit_diameter = c.motor_spec.nozzle_exit_diameter;
  return o;
}

SemiEmpiricalAero aero_model(const Config& c) {
  return SemiEmpiricalAero(c.rocket.airframe(), aero_model_options(c));
}

Override parse_override(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError("--set " + text + ": expected path=value, e.g. rail.elevation=85");
  }
  Override o{text.substr(0, eq), text.substr(eq + 1)};
  for (const std::string& part : split_path(o.path)) {
    if (part.empty()) throw InputError("--set " + text + ": empty key in path '" + o.path + "'");
  }
  return o;
}

Config load_config_text(std::string_view yaml, const std::string& source,
                        const std::string& base_dir, const std::vector<Override>& overrides) {
  YAML::Node document = parse_document(yaml, source);
  std::set<std::string> set_paths;
  for (const Override& o : overrides) set_paths.insert(o.path);
  if (document.IsMap()) apply_overrides(document, overrides);
  YamlReader reader(source, set_paths);
  Config config;
  config.source = source;
  read_with_schema(reader, document, base_dir, [&](ConfigVisitor& v) { describe(v, config); });
  reader.throw_if_errors();
  Resolver(reader, document, config).run();
  reader.throw_if_errors();
  return config;
}

ConfigSource ConfigSource::file(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    throw InputError(path + ": is a folder; expected a design file (YAML)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path + ": cannot read the file");
  return {text.str(), path, fs::absolute(fs::path(path)).parent_path().string()};
}

ConfigSource ConfigSource::example() {
  return {std::string(example_config_yaml()), std::string(kExampleConfigName),
          fs::current_path().string()};
}

Config ConfigSource::load(const std::vector<Override>& overrides) const {
  return load_config_text(text, name, base_dir, overrides);
}

MonteCarloConfig load_study_file(const std::string& path) {
  const ConfigSource source = ConfigSource::file(path);
  YAML::Node document = parse_document(source.text, path);
  YamlReader reader(path, {});
  std::optional<MonteCarloConfig> study;
  read_with_schema(reader, document, source.base_dir, [&](ConfigVisitor& v) {
    optional_section(v, {"monte_carlo", "the study"}, study,
                     [](ConfigVisitor& v, MonteCarloConfig& mc) { describe(v, mc); });
  });
  if (!study)
    reader.error(document, "monte_carlo", "missing; a study file holds a monte_carlo section");
  reader.throw_if_errors();
  return *study;
}

Config load_config_file(const std::string& path, const std::vector<Override>& overrides) {
  return ConfigSource::file(path).load(overrides);
}

Config load_example_config(const std::vector<Override>& overrides) {
  return ConfigSource::example().load(overrides);
}

std::string resolved_config_yaml(const Config& c) {
  Config copy = c;
  return write_with_schema([&](ConfigVisitor& v) { describe(v, copy); },
                           "resolved configuration written by caliber (SI units, angles in rad; "
                           "loads back as is)");
}

}  // namespace caliber
