#include "lib/io/ork_import.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>

#include "lib/core/errors.hpp"
#include "lib/core/numbers.hpp"
#include "lib/core/units.hpp"
#include "lib/io/config_schema.hpp"
#include "lib/io/motor_catalog.hpp"
#include "lib/io/motor_file.hpp"

namespace caliber {
namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// A catalog designation names the ork's motor when it is the same, or the same followed by a
// propellant or delay suffix ("L1395" and "L1395-BS", "K828FJ" and "K828FJ-14").
bool same_motor(const std::string& ork, const std::string& file) {
  const std::string a = lower(ork), b = lower(file);
  if (a == b) return true;
  auto prefix = [](const std::string& p, const std::string& s) {
    return s.size() > p.size() && s.compare(0, p.size(), p) == 0 && s[p.size()] == '-';
  };
  return prefix(a, b) || prefix(b, a);
}

std::string find_motor_file(const OrkMotor& motor, const OrkImportSettings& s,
                            std::vector<std::string>& warnings) {
  std::vector<std::string> folders = s.motor_folders;
  if (folders.empty()) {
    const fs::path catalog = shipped_motor_catalog();
    folders.push_back(catalog.string());
    if (fs::is_directory(catalog.parent_path())) folders.push_back(catalog.parent_path().string());
  }
  const MotorCatalog catalog = load_motor_catalog(folders);
  std::vector<const CatalogMotor*> found;
  for (const CatalogMotor& m : catalog.motors) {
    if (same_motor(motor.designation, m.designation)) found.push_back(&m);
  }
  if (found.empty()) {
    std::string where;
    for (const std::string& f : folders) where += (where.empty() ? "" : ", ") + f;
    throw InputError("the motor " + motor.manufacturer + " " + motor.designation +
                     " of the selected configuration is not among the motors in " + where +
                     ": give its thrust curve with --motor FILE");
  }
  // Several files of one designation: the one of the same maker and diameter first.
  std::stable_sort(found.begin(), found.end(), [&](const CatalogMotor* a, const CatalogMotor* b) {
    auto score = [&](const CatalogMotor* m) {
      return (lower(m->manufacturer) == lower(motor.manufacturer) ? 2 : 0) +
             (std::abs(m->diameter - motor.diameter) < 1.5e-3 ? 1 : 0);
    };
    return score(a) > score(b);
  });
  if (found.size() > 1) {
    warnings.push_back("motor " + motor.designation + ": " + std::to_string(found.size()) +
                       " curves of that designation; took " + found.front()->file);
  }
  return found.front()->file;
}

MassRole role_of(const std::string& kind) {
  static const char* structure[] = {
      "nosecone",         "bodytube",       "transition",  "trapezoidfinset",
      "ellipticalfinset", "freeformfinset", "tubefinset",  "centeringring",
      "bulkhead",         "innertube",      "tubecoupler", "engineblock",
      "launchlug",        "railbutton",     "stage",       "ringtail"};
  for (const char* k : structure) {
    if (kind == k) return MassRole::structure;
  }
  return MassRole::equipment;
}

std::string relative_to(const fs::path& file, const fs::path& dir) {
  std::error_code ec;
  const fs::path rel = fs::relative(fs::absolute(file), fs::absolute(dir), ec);
  return ec || rel.empty() ? fs::absolute(file).string() : rel.generic_string();
}

}  // namespace

OrkImport import_ork(const OrkDesign& d, const OrkImportSettings& s) {
  OrkImport out;
  out.warnings = d.warnings;
  Config c;
  c.name = d.name.empty() ? fs::path(d.file).stem().string() : d.name;

  // Launch conditions of the selected configuration's stored simulation (else OpenRocket's
  // defaults: a 1 m vertical rod at sea level).
  const OrkSimulation* sim = nullptr;
  for (const OrkSimulation& x : d.simulations) {
    if (x.config_id == d.selected_config) {
      sim = &x;
      break;
    }
  }
  c.site.altitude = sim && sim->launch_altitude ? *sim->launch_altitude : 0.0;
  c.rail.length = sim && sim->launch_rod_length ? *sim->launch_rod_length : 1.0;
  c.rail.elevation = 0.5 * kPi - (sim && sim->launch_rod_angle ? *sim->launch_rod_angle : 0.0);
  out.warnings.push_back(
      sim ? "launch site and rail from the stored simulation '" + sim->name +
                "'; the wind is calm (give it in wind:)"
          : "no stored simulation of the selected configuration: OpenRocket's default launch (a "
            "1 m vertical rod at sea level) and calm air");

  // The airframe in the general form, every diameter explicit.
  const Airframe& a = d.airframe;
  RocketConfig& r = c.rocket;
  r.nose.shape = a.nose.shape;
  r.nose.length = a.nose.length;
  r.nose.parameter = a.nose.parameter;
  for (const BodySection& sec : a.sections) {
    BodyPartConfig p;
    p.transition = !sec.is_tube();
    p.name = sec.name;
    p.length = sec.length;
    p.fore_diameter = sec.fore_diameter;
    p.aft_diameter = sec.aft_diameter;
    r.body.push_back(p);
  }
  if (r.body.empty()) throw InputError(d.file + ": the design has no body aft of its nose");
  if (std::abs(r.body.front().fore_diameter - a.nose.base_diameter) > 1e-3 * a.nose.base_diameter) {
    out.warnings.push_back("the nose's base (" + format_number(a.nose.base_diameter) +
                           " m) is taken at the first body part's diameter (" +
                           format_number(r.body.front().fore_diameter) + " m)");
  }
  if (a.fin_sets.empty()) throw InputError(d.file + ": the design has no fin set");
  for (std::size_t i = 0; i < a.fin_sets.size(); ++i) {
    FinConfig f;
    static_cast<FinSet&>(f) = a.fin_sets[i];
    if (f.count < 3 || f.count > 8) {
      throw InputError(d.file + ": fin set '" + f.name + "' has " + std::to_string(f.count) +
                       " fins; caliber's fin sets have 3 to 8");
    }
    if (f.shape == FinShape::clipped_delta) f.shape = FinShape::trapezoidal;
    f.size = 0.0;
    (i == 0 ? r.fins : r.more_fins.emplace_back()) = f;
  }
  if (a.guides.kind != RailGuides::Kind::none) {
    RailGuidesConfig g;
    g.fore = a.guides.fore_position;
    g.aft = a.guides.aft_position;
    if (a.guides.kind == RailGuides::Kind::buttons) {
      if (g.aft <= g.fore) {
        out.warnings.push_back(
            "one rail button only: it counts as the aft guide for the rail travel");
        g.fore = g.aft - 1e-3;
      }
      g.height = a.guides.height;
      g.diameter = a.guides.width;
      r.rail_buttons = g;
    } else {
      g.diameter = a.guides.width;
      r.launch_lug = g;
    }
  }
  r.roughness = a.roughness;

  // Every component's own mass with OpenRocket's CG and moments.
  MassConfig& m = r.mass;
  m.empty = kNaN;
  std::map<std::string, int> names;
  for (const OrkMassItem& it : d.masses) {
    if (it.mass == 0.0) continue;  // a stage's or an overridden part's: nothing to add
    MassComponentConfig part;
    part.name = it.path.empty() ? it.name : it.path;
    const int seen = ++names[part.name];
    if (seen > 1) part.name.append(" (").append(std::to_string(seen)).append(")");
    part.role = role_of(it.kind);
    part.mass = it.mass;
    part.shape = ComponentShape::point;
    part.position = it.cg;
    if (it.has_inertia) {
      part.roll_inertia = it.roll_inertia;
      part.pitch_inertia = it.pitch_inertia;
    }
    m.components.push_back(part);
  }

  // The motor: its curve from a file, placed as OpenRocket places it in its mount.
  const OrkMotorMount* mount = d.motor_mount();
  const OrkMotor* motor = d.motor();
  if (!mount || !motor) {
    throw InputError(d.file + ": the selected flight configuration '" + d.selected_config +
                     "' loads no motor in the imported stage");
  }
  const std::string curve =
      s.motor_file.empty() ? find_motor_file(*motor, s, out.warnings) : s.motor_file;
  const MotorFile file = read_motor_file(curve);
  const double motor_length = file.length.value_or(motor->length);
  c.motor_spec.file = relative_to(curve, s.output_dir);
  c.motor_spec.position_aft = false;
  c.motor_spec.position = mount->motor_fore_end(motor_length) + motor_length;
  if (c.motor_spec.position > a.length() + 1e-9) {
    out.warnings.push_back(
        "the motor stands " +
        format_number(std::round((c.motor_spec.position - a.length()) * 1e4) / 10) +
        " mm out of the airframe (its nozzle is not at the base: the base drag "
        "takes no nozzle)");
  }
  if (!file.length) c.motor_spec.case_length = motor->length;
  if (!file.diameter) c.motor_spec.case_diameter = motor->diameter;

  // Aerodynamics as OpenRocket computes them: its drag build-up, Barrowman's interference.
  c.aero.drag_source = DragSource::build_up;
  c.aero.interference = Interference::classical_barrowman;
  c.aero.moment_reference = kNaN;
  c.aero.grid_spec.mach = default_mach_axis(1.2 * c.requirements.max_mach);
  c.optimization.design_wind = kNaN;
  for (VariableRange* v :
       {&c.optimization.impulse, &c.optimization.empty_mass, &c.optimization.fin_size}) {
    v->min = v->max = kNaN;
  }

  // Recovery: each device at its event in the selected configuration.
  if (!d.recovery.empty()) {
    RecoveryConfig rc;
    std::map<std::string, int> chute_names;
    for (const OrkRecoveryDevice& dev : d.recovery) {
      ParachuteConfig p;
      p.name = dev.name.empty() ? dev.kind : dev.name;
      const int seen = ++chute_names[p.name];
      if (seen > 1) p.name.append(" ").append(std::to_string(seen));
      p.cd_area = dev.cd_area();
      if (dev.deploy_event == "never") {
        out.warnings.push_back(p.name + ": never deployed in this configuration; left out");
        continue;
      }
      if (dev.deploy_event == "altitude") {
        p.deploy = DeployEvent::altitude;
        p.altitude = dev.deploy_altitude;
      } else {
        if (dev.deploy_event != "apogee") {
          out.warnings.push_back(p.name + ": deployed at '" + dev.deploy_event +
                                 "' in OpenRocket; caliber deploys it at apogee");
        }
        p.deploy = dev.deploy_delay > 0.0 ? DeployEvent::delay : DeployEvent::apogee;
        p.delay = dev.deploy_delay;
      }
      if (p.deploy == DeployEvent::altitude && dev.deploy_delay > 0.0) {
        out.warnings.push_back(p.name + ": its " + format_number(dev.deploy_delay) +
                               " s delay after the altitude event is not modelled");
      }
      rc.parachutes.push_back(p);
    }
    c.recovery = rc;
  }
  c.simulation.model = FlightModel::rigid_body_6dof;
  c.simulation.integrator = Integrator::dopri;
  c.simulation.to_landing = true;

  const std::string header = "imported from " + fs::path(d.file).filename().string() + " (" +
                             (d.creator.empty() ? "OpenRocket" : d.creator) + ") by caliber import";
  Config copy = c;
  out.yaml = write_with_schema([&](ConfigVisitor& v) { describe(v, copy); }, header,
                               NumberStyle::readable);
  // Read back as any design file is: what the import wrote must load.
  out.config = load_config_text(out.yaml, c.name + ".yaml", fs::absolute(s.output_dir).string());
  return out;
}

}  // namespace caliber
