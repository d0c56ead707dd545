#include "studies/aero_study.hpp"

#include <cmath>
#include <sstream>

#include "lib/core/errors.hpp"
#include "lib/core/units.hpp"
#include "lib/io/csv.hpp"
#include "sim/flight2d.hpp"
#include "studies/output.hpp"
#include "studies/plot.hpp"

namespace caliber {
namespace {

const auto fmt = format_fixed;

// Static margin of imported tables at alpha -> 0: x_cp from -CLM_alpha / CN_alpha, by the
// central slope at the grid's smallest |alpha| pair (DATCOM's X-C.P. is ill-defined at 0).
double table_x_cp(const AeroTables& t, double mach) {
  const double a = deg_to_rad(1.0);
  const CoefficientSet p = t.evaluate(a, 0.0, mach), m = t.evaluate(-a, 0.0, mach);
  const double cna = (p[kCN] - m[kCN]) / (2 * a), cma = (p[kCLM] - m[kCLM]) / (2 * a);
  return t.reference().moment_reference - cma / cna * t.reference().length;
}

std::string interference_words(Interference i) {
  return i == Interference::slender_body ? "slender-body K_W(B) + K_B(W)"
                                         : "classical Barrowman 1 + r/(s+r)";
}

}  // namespace

AeroModelSummary summarise_aero_model(const Config& c, const SemiEmpiricalAero& aero,
                                      const AeroTables& t) {
  AeroModelSummary s;
  s.design = c.name;
  s.interference = interference_words(c.aero.interference);
  s.alpha_points = t.alpha().size();
  s.beta_points = t.beta().size();
  s.mach_points = t.mach().size();
  s.moment_reference = c.aero.moment_reference;
  s.components = aero.components(0.3);
  const double d = c.rocket.diameter;
  for (double m : c.aero.grid.mach) {
    AeroMachRow r;
    r.mach = m;
    r.cn_alpha = aero.cn_alpha(m);
    r.x_cp = aero.x_cp(0.0, m);
    r.margin_loaded = (r.x_cp - c.mass_model().loaded().cg) / d;
    r.margin_empty = (r.x_cp - c.mass_model().empty().cg) / d;
    r.cd_power_off = aero.drag(m, false).total;
    r.cd_power_on = aero.drag(m, true).total;
    r.damping = aero.damping(m, c.aero.moment_reference);
    s.rows.push_back(r);
  }
  s.drag = aero.drag(0.5, false);
  return s;
}

std::string format_aero_model_text(const AeroModelSummary& s) {
  std::ostringstream out;
  out << "caliber aero: " << s.design << ", semi-empirical model (" << s.interference << ")\n"
      << "  tables: " << s.alpha_points << " alpha x " << s.beta_points << " beta x "
      << s.mach_points << " Mach, moment centre " << s.moment_reference
      << " m aft of the nose tip\n"
      << "  components at Mach 0.3:\n";
  for (const auto& comp : s.components) {
    std::string name = comp.name;
    name.resize(std::max<std::size_t>(name.size(), 46), ' ');
    out << "    " << name << " CN_alpha " << fmt("%7.3f", comp.cn_alpha) << "  x_cp "
        << fmt("%.4f", comp.x_cp) << " m\n";
  }
  out << "  Mach  CN_alpha  x_cp [m]  SM loaded  SM empty  CD off   CD on   CN_q    CLM_q   "
         "CN_ad  CLM_ad   CLL_p\n";
  for (const AeroMachRow& r : s.rows) {
    const DampingDerivatives& dd = r.damping;
    out << fmt("  %-5.2f", r.mach) << fmt("%9.3f", r.cn_alpha) << fmt("%10.4f", r.x_cp)
        << fmt("%11.3f", r.margin_loaded) << fmt("%10.3f", r.margin_empty)
        << fmt("%8.4f", r.cd_power_off) << fmt("%8.4f", r.cd_power_on) << fmt("%8.2f", dd.cn_q)
        << fmt("%9.2f", dd.clm_q) << fmt("%8.2f", dd.cn_alphadot) << fmt("%8.2f", dd.clm_alphadot)
        << fmt("%8.2f", dd.cll_p) << "\n";
  }
  const DragBreakdown& b = s.drag;
  out << "  drag at Mach 0.5 (power off): body friction " << fmt("%.4f", b.body_friction)
      << ", fin friction " << fmt("%.4f", b.fin_friction) << ", nose pressure "
      << fmt("%.4f", b.nose_pressure) << ", base " << fmt("%.4f", b.base) << ", fin leading edges "
      << fmt("%.4f", b.fin_leading_edge) << ", fin trailing edges "
      << fmt("%.4f", b.fin_trailing_edge) << " (Re " << fmt("%.3g", b.reynolds) << ")\n"
      << "  zero for an uncanted rocket: CLL, CA_q, CY_p, CLN_p, CLL_r\n";
  return out.str();
}

std::string aero_model_csv(const AeroModelSummary& s) {
  CsvWriter csv;
  csv.header({"mach", "cn_alpha_per_rad", "x_cp_m", "static_margin_loaded_cal",
              "static_margin_empty_cal", "cd_power_off", "cd_power_on", "cn_q", "clm_q",
              "cn_alphadot", "clm_alphadot", "cll_p", "cy_r", "cln_r"});
  for (const AeroMachRow& r : s.rows) {
    const DampingDerivatives& dd = r.damping;
    csv.numbers({r.mach, r.cn_alpha, r.x_cp, r.margin_loaded, r.margin_empty, r.cd_power_off,
                 r.cd_power_on, dd.cn_q, dd.clm_q, dd.cn_alphadot, dd.clm_alphadot, dd.cll_p,
                 dd.cy_r, dd.cln_r})
        .end_row();
  }
  return csv.take();
}

DatcomSummary summarise_datcom(const Config& c, const std::string& file, const DatcomImport& imp) {
  const AeroTables& t = imp.tables;
  DatcomSummary s;
  s.file = file;
  s.revision = imp.revision;
  s.cases = imp.cases;
  s.alpha = t.alpha();
  s.beta = t.beta();
  s.mach = t.mach();
  s.reference = t.reference();
  s.notes = imp.notes;
  const double d = c.rocket.diameter;
  for (double m : t.mach()) {
    const double a = deg_to_rad(1.0);
    DatcomMachRow r;
    r.mach = m;
    r.cn_alpha = (t.evaluate(a, 0, m)[kCN] - t.evaluate(-a, 0, m)[kCN]) / (2 * a);
    r.x_cp = table_x_cp(t, m);
    const CoefficientSet z = t.evaluate(0, 0, m);
    r.margin_loaded = (r.x_cp - c.mass_model().loaded().cg) / d;
    r.margin_empty = (r.x_cp - c.mass_model().empty().cg) / d;
    r.ca0 = z[kCA];
    r.clm_q = z[kCLMq];
    r.cll_p = z[kCLLp];
    s.rows.push_back(r);
  }
  return s;
}

std::string format_datcom_text(const DatcomSummary& s) {
  std::ostringstream out;
  out << "caliber aero: imported " << s.file << " (Missile DATCOM " << s.revision << ", " << s.cases
      << " cases)\n"
      << "  grid (DATCOM's own): " << s.alpha.size() << " alpha from "
      << rad_to_deg(s.alpha.front()) << " to " << rad_to_deg(s.alpha.back()) << " deg, "
      << s.beta.size() << " beta, " << s.mach.size() << " Mach from " << s.mach.front() << " to "
      << s.mach.back() << "\n"
      << "  reference: S " << s.reference.area << " m^2, c " << s.reference.length << " m, l "
      << s.reference.lateral_length << " m, moment centre " << s.reference.moment_reference
      << " m\n";
  for (const auto& n : s.notes) out << "  note: " << n << "\n";
  out << "  Mach    CN_alpha   x_cp [m]   SM loaded   SM empty   CA(0)   CLM_q   CLL_p\n";
  for (const DatcomMachRow& r : s.rows) {
    out << fmt("  %-6.2f", r.mach) << fmt("%9.3f", r.cn_alpha) << fmt("%11.4f", r.x_cp)
        << fmt("%12.3f", r.margin_loaded) << fmt("%11.3f", r.margin_empty) << fmt("%8.3f", r.ca0)
        << fmt("%8.1f", r.clm_q) << fmt("%8.2f", r.cll_p) << "\n";
  }
  return out.str();
}

std::string datcom_csv(const DatcomSummary& s) {
  CsvWriter csv;
  csv.header({"mach", "cn_alpha_per_rad", "x_cp_m", "static_margin_loaded_cal",
              "static_margin_empty_cal", "ca0", "clm_q", "cll_p"});
  for (const DatcomMachRow& r : s.rows) {
    csv.numbers(
           {r.mach, r.cn_alpha, r.x_cp, r.margin_loaded, r.margin_empty, r.ca0, r.clm_q, r.cll_p})
        .end_row();
  }
  return csv.take();
}

DatcomComparison compare_with_datcom(const Config& c, const std::string& for006) {
  const DatcomImport imp = read_datcom_for006(for006, c.site.altitude);
  const AeroTables& t = imp.tables;
  const SemiEmpiricalAero aero = aero_model(c);
  const double L = t.reference().length, l = t.reference().lateral_length;
  const double x_ref = t.reference().moment_reference, d = aero.diameter();
  DatcomComparison out;
  const double one = deg_to_rad(1.0);
  double travel_alpha = 0.0;
  for (double a : t.alpha())
    if (a <= deg_to_rad(7.5) + 1e-9) travel_alpha = std::max(travel_alpha, a);
  auto datcom_xcp = [&](double a, double m) {
    const CoefficientSet p = t.evaluate(a, 0.0, m);
    return x_ref - L * p[kCLM] / p[kCN];
  };
  for (double m : t.mach()) {
    DatcomComparison::AtMach r{};
    r.mach = m;
    const CoefficientSet z = t.evaluate(0.0, 0.0, m), p1 = t.evaluate(one, 0.0, m);
    r.cn_alpha[0] = aero.cn(one, m) / one;
    r.cn_alpha[1] = p1[kCN] / one;
    r.x_cp0[0] = aero.x_cp(one, m);
    r.x_cp0[1] = datcom_xcp(one, m);
    r.ca0[0] = aero.drag(m, false).total;
    r.ca0[1] = z[kCA];
    // caliber's derivatives per radian of q d / 2V on the diameter, moved to DATCOM's lengths.
    const DampingDerivatives dd = aero.damping(m, x_ref);
    r.clm_q[0] = dd.clm_q * (d / L) * (d / L);
    r.clm_q[1] = z[kCLMq];
    r.cn_q[0] = dd.cn_q * d / L;
    r.cn_q[1] = z[kCNq];
    r.cll_p[0] = dd.cll_p * (d / l) * (d / l);
    r.cll_p[1] = z[kCLLp];
    r.travel_alpha = rad_to_deg(travel_alpha);
    r.travel[0] = (r.x_cp0[0] - aero.x_cp(travel_alpha, m)) / d;
    r.travel[1] = (r.x_cp0[1] - datcom_xcp(travel_alpha, m)) / d;
    out.mach.push_back(r);
    for (double a : t.alpha()) {
      if (a <= 0.0 || a > deg_to_rad(30.0) + 1e-9) continue;
      out.alpha.push_back({m,
                           rad_to_deg(a),
                           {aero.cn(a, m), t.evaluate(a, 0.0, m)[kCN]},
                           {aero.x_cp(a, m), datcom_xcp(a, m)}});
    }
  }
  std::ostringstream s;
  s << "  side by side with Missile DATCOM " << imp.revision << " (" << for006
    << "), beta 0; x_cp aft of the nose tip, travel from 1 deg to "
    << fmt("%.1f", rad_to_deg(travel_alpha)) << " deg in calibers of " << format_number(d)
    << " m; derivatives per radian on DATCOM's lengths (c " << format_number(L) << " m, l "
    << format_number(l) << " m) about " << format_number(x_ref) << " m\n"
    << "  Mach   CN_alpha cal/DATCOM   x_cp [m] cal/DATCOM   travel [cal]   CA(0) cal/DATCOM"
       "     CM_q cal/DATCOM     CN_q cal/DATCOM   CLL_p cal/DATCOM\n";
  for (const auto& r : out.mach) {
    s << fmt("  %-5.2f", r.mach) << fmt("%9.2f", r.cn_alpha[0]) << fmt(" /%6.2f", r.cn_alpha[1])
      << fmt("%14.3f", r.x_cp0[0]) << fmt(" /%6.3f", r.x_cp0[1]) << fmt("%9.2f", r.travel[0])
      << fmt(" /%5.2f", r.travel[1]) << fmt("%10.3f", r.ca0[0]) << fmt(" /%6.3f", r.ca0[1])
      << fmt("%11.0f", r.clm_q[0]) << fmt(" /%6.0f", r.clm_q[1]) << fmt("%11.1f", r.cn_q[0])
      << fmt(" /%6.1f", r.cn_q[1]) << fmt("%9.2f", r.cll_p[0]) << fmt(" /%6.2f", r.cll_p[1])
      << "\n";
  }
  s << "  Mach  alpha [deg]   CN cal/DATCOM    x_cp [m] cal/DATCOM\n";
  for (const auto& r : out.alpha) {
    s << fmt("  %-5.2f", r.mach) << fmt("%8.1f", r.alpha_deg) << fmt("%12.3f", r.cn[0])
      << fmt(" /%6.3f", r.cn[1]) << fmt("%12.3f", r.x_cp[0]) << fmt(" /%6.3f", r.x_cp[1]) << "\n";
  }
  out.text = s.str();
  return out;
}

std::string run_aero_study(const Config& c, const std::string& datcom_file,
                           const std::filesystem::path& dir, const std::string& compare_file) {
  make_output_dir(dir);
  std::string text, csv;
  if (!datcom_file.empty()) {
    const DatcomImport imp = read_datcom_for006(datcom_file, c.site.altitude);
    imp.tables.write((dir / "aero_tables.csv").string(),
                     "imported from Missile DATCOM " + imp.revision + " output " + datcom_file);
    const DatcomSummary s = summarise_datcom(c, datcom_file, imp);
    text = format_datcom_text(s);
    csv = datcom_csv(s);
  } else {
    const SemiEmpiricalAero aero = aero_model(c);
    const DragCurve* axial = c.aero.drag_source == DragSource::build_up ? nullptr : &c.aero.drag;
    const AeroTables t = aero.tables(c.aero.grid, c.aero.moment_reference, axial);
    t.write((dir / "aero_tables.csv").string(), "caliber semi-empirical model, " +
                                                    interference_words(c.aero.interference) +
                                                    ", design " + c.name);
    write_text_file(dir / "for005.dat",
                    write_datcom_for005(c, c.aero.grid, c.aero.moment_reference));
    const AeroModelSummary s = summarise_aero_model(c, aero, t);
    text = format_aero_model_text(s);
    csv = aero_model_csv(s);
  }
  if (!compare_file.empty()) text += compare_with_datcom(c, compare_file).text;
  write_text_file(dir / "aero_summary.csv", csv);
  write_text_file(dir / "config.resolved.yaml", resolved_config_yaml(c));
  return text + "wrote " + (dir / "aero_tables.csv").string() + ", " +
         (dir / "aero_summary.csv").string() +
         (datcom_file.empty() ? ", " + (dir / "for005.dat").string() : std::string()) + "\n";
}

FinSizingResult compute_fin_sizing(const ConfigSource& source,
                                   const std::vector<Override>& overrides) {
  const Config c = source.load(overrides);
  const SemiEmpiricalAero aero = aero_model(c);
  const double d = c.rocket.diameter;
  FinSizingResult r;
  r.design = c.name;
  r.lower = c.requirements.static_margin_min;
  r.upper = c.requirements.static_margin_max.value_or(INFINITY);  // none: no upper limit
  r.margin_loaded_03 = aero.static_margin(0, 0.3, c.mass_model().loaded().cg);
  r.margin_empty_03 = aero.static_margin(0, 0.3, c.mass_model().empty().cg);
  r.margin_empty_08 = aero.static_margin(0, 0.8, c.mass_model().empty().cg);
  r.configured_wind = c.wind.speed;
  // 1. Static margin over alpha x Mach, loaded and empty CG.
  for (int m10 = 1; m10 <= 8; ++m10) {
    const double mach = 0.1 * m10;
    std::vector<FinSizingResult::AlphaMachPoint> block;
    for (int a = 0; a <= 20; ++a) {
      const double x = aero.x_cp(deg_to_rad(a), mach);
      block.push_back({static_cast<double>(a), mach, (x - c.mass_model().loaded().cg) / d,
                       (x - c.mass_model().empty().cg) / d, x});
    }
    r.alpha_mach.push_back(std::move(block));
  }
  // 2. Margin at rail exit (loaded CG, 90-degree cross wind) over wind x rail-exit speed.
  const Atmosphere air(c.site.temperature_offset);
  const double a_site = air.at(c.site.altitude).speed_of_sound;
  auto rail_margin = [&](double wind, double v_exit) {
    return aero.static_margin(std::atan2(wind, v_exit), v_exit / a_site,
                              c.mass_model().loaded().cg);
  };
  for (int v = 10; v <= 50; v += 2) {
    std::vector<FinSizingResult::WindPoint> block;
    for (int w = 0; w <= 15; ++w) {
      block.push_back({static_cast<double>(w), static_cast<double>(v), rad_to_deg(std::atan2(w, v)),
                       rail_margin(w, v)});
    }
    r.wind_rail_exit.push_back(std::move(block));
  }
  // The design's rail-exit speed from the 2DOF, and the largest wind that keeps the lower bound
  // (the margin falls as the wind grows: bisection up to the wind of a 30 deg angle of attack
  // at rail exit, the end of the aerodynamic model's range; beyond it the answer would be
  // the model's extrapolation, so the study says "beyond" instead).
  const FlightResult flight = fly_2dof(c).result;
  r.rail_exit_speed = flight.rail_exit_speed;
  r.configured_rail_margin = flight.static_margin_rail_exit;
  const double v_exit = flight.rail_exit_speed;
  const double wind_limit = v_exit * std::tan(deg_to_rad(30.0));
  if (rail_margin(0.0, v_exit) < r.lower) {
    r.max_wind = 0.0;
  } else if (rail_margin(wind_limit, v_exit) >= r.lower) {
    r.max_wind = wind_limit;
    r.max_wind_beyond = true;
  } else {
    double lo = 0.0, hi = wind_limit;
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      (rail_margin(mid, v_exit) >= r.lower ? lo : hi) = mid;
    }
    r.max_wind = lo;
  }
  // 3. Fin size sweep: the 2DOF's margin over the ascent (rail exit with the configured wind,
  // burnout, extremes) for each D.
  r.clipped_delta = c.rocket.fins.shape == FinShape::clipped_delta;
  r.nominal_size = r.clipped_delta ? c.rocket.fins.size : c.rocket.fins.span;
  const std::string key = r.clipped_delta ? "rocket.fins.size" : "rocket.fins.span";
  for (int i = 0; i <= 40; ++i) {
    const double size = r.nominal_size * (0.5 + 1.5 * i / 40.0);
    std::vector<Override> o = overrides;
    o.push_back({key, format_number(size)});
    try {
      r.sizes.push_back({size, fly_2dof(source.load(o)).result});
    } catch (const InputError&) {
      // A fin too large for the body (root chord beyond the nose): the sweep stops there.
      break;
    } catch (const SimulationError&) {
    }
  }
  r.size_min = r.size_max = NAN;
  for (const auto& [size, f] : r.sizes) {
    if (f.static_margin_min >= r.lower && f.static_margin_max <= r.upper) {
      if (std::isnan(r.size_min)) r.size_min = size;
      r.size_max = size;
    }
  }
  return r;
}

std::string format_fin_sizing_text(const FinSizingResult& r, const Display& d) {
  using Q = Quantity;
  // A value the file gave: as the stream prints it in SI (%g), to 4 digits otherwise.
  const auto given = [&](double x, Q q) { return d.with_unit(d.si() ? "%g" : "%.4g", x, q); };
  const auto len = [&](double si) { return d.number("%.4f", si, Q::length); };
  const auto speed = [&](double si) { return d.with_unit("%.2f", si, Q::speed); };
  const std::string m(d.unit(Q::length));
  std::ostringstream out;
  out << "caliber fins: " << r.design << " ("
      << (r.clipped_delta ? "clipped-delta D" : "trapezoidal span") << " "
      << given(r.nominal_size, Q::length) << ")\n"
      << "  static margin at alpha 0: loaded " << fmt("%.2f", r.margin_loaded_03) << " cal, empty "
      << fmt("%.2f", r.margin_empty_03) << " cal (Mach 0.3); "
      << "at Mach 0.8 empty " << fmt("%.2f", r.margin_empty_08) << " cal\n"
      << "  rail-exit speed " << speed(r.rail_exit_speed)
      << ": the largest 90-degree wind keeping SM >= " << r.lower << " cal at rail exit is "
      << (r.max_wind_beyond ? "beyond " : "") << speed(r.max_wind)
      << (r.max_wind_beyond ? " (30 deg of angle of attack, the end of the aerodynamic model's "
                              "range, where the search stops)"
                            : "")
      << " (configured wind " << given(r.configured_wind, Q::speed) << " gives "
      << fmt("%.2f", r.configured_rail_margin) << " cal)\n";
  if (std::isnan(r.size_min)) {
    out << "  no fin size in [" << len(r.sizes.empty() ? r.nominal_size : r.sizes.front().first)
        << ", " << len(r.sizes.empty() ? r.nominal_size : r.sizes.back().first) << "] " << m
        << " keeps " << r.lower << " <= SM <= " << r.upper
        << " over the ascent with the configured wind\n";
  } else {
    out << "  fin sizes keeping " << r.lower << " <= SM <= " << r.upper
        << " over the ascent: " << len(r.size_min) << " to " << len(r.size_max) << " " << m
        << " (sweep step " << len(1.5 * r.nominal_size / 40) << " " << m << ")\n";
  }
  return out.str();
}

std::string fin_alpha_mach_csv(const FinSizingResult& r) {
  CsvWriter csv;
  csv.header(
      {"alpha_deg", "mach", "static_margin_loaded_cal", "static_margin_empty_cal", "x_cp_m"});
  for (const auto& block : r.alpha_mach) {
    for (const auto& p : block) {
      csv.numbers({p.alpha_deg, p.mach, p.margin_loaded, p.margin_empty, p.x_cp}).end_row();
    }
    csv.blank_line();  // gnuplot's blank line between scans
  }
  return csv.take();
}

std::string fin_wind_csv(const FinSizingResult& r) {
  CsvWriter csv;
  csv.header({"wind_mps", "rail_exit_speed_mps", "alpha_deg", "static_margin_loaded_cal"});
  for (const auto& block : r.wind_rail_exit) {
    for (const auto& p : block) {
      csv.numbers({p.wind, p.rail_exit_speed, p.alpha_deg, p.margin}).end_row();
    }
    csv.blank_line();
  }
  return csv.take();
}

std::string fin_size_csv(const FinSizingResult& r) {
  CsvWriter csv;
  csv.header({r.clipped_delta ? "fin_size_m" : "fin_span_m", "static_margin_rail_exit_cal",
              "static_margin_burnout_cal", "static_margin_min_cal", "static_margin_max_cal",
              "apogee_m"});
  for (const auto& [size, f] : r.sizes) {
    csv.numbers({size, f.static_margin_rail_exit, f.static_margin_burnout, f.static_margin_min,
                 f.static_margin_max, f.apogee})
        .end_row();
  }
  return csv.take();
}

std::string fin_gnuplot_script(const FinSizingResult& r) {
  std::ostringstream gp;
  gp << "# Fin-sizing plots written by caliber; rerun with: gnuplot fins.gp\n"
        "set datafile separator ','\nset terminal pngcairo size 1000,750 font ',10'\n"
        "set output 'margin_alpha_mach.png'\nset title 'static margin [cal], loaded (lines) and "
        "empty (points) CG'\n"
        "set xlabel 'angle of attack [deg]'\nset ylabel 'static margin [cal]'\nset grid\nset key "
        "outside\n"
        "plot for [i=0:7] 'margin_alpha_mach.csv' skip 1 every :::i::i using 1:3 with lines "
        "title sprintf('M %.1f', 0.1*(i+1)), "
        "for [i=0:7] 'margin_alpha_mach.csv' skip 1 every :::i::i using 1:4 with points pt 7 ps "
        "0.5 notitle\n"
        "set output 'margin_wind_rail_exit.png'\nset title 'static margin at rail exit [cal], "
        "loaded CG, 90-degree wind'\n"
        "set xlabel 'cross wind [m/s]'\nset ylabel 'rail-exit speed [m/s]'\nset view map\n"
        "set pm3d map interpolate 4,4\nset key off\nset cblabel 'static margin [cal]'\n"
        "splot 'margin_wind_rail_exit.csv' skip 1 using 1:2:4 with pm3d\n"
        "unset view\nunset pm3d\nset key inside\n"
        "set output 'margin_fin_size.png'\nset title 'static margin over the ascent vs fin "
        "size'\n"
        "set xlabel 'fin size [m]'\nset ylabel 'static margin [cal]'\n"
        "plot 'margin_fin_size.csv' skip 1 using 1:4 with lines title 'minimum', '' skip 1 using "
        "1:5 with lines title 'maximum', "
     << format_number(r.lower) << " with lines dt 2 title 'band', " << format_number(r.upper)
     << " with lines dt 2 notitle\n";
  return gp.str();
}

FinSizingResult run_fin_sizing(const ConfigSource& source, const std::vector<Override>& overrides,
                               const std::filesystem::path& dir) {
  make_output_dir(dir);
  FinSizingResult r = compute_fin_sizing(source, overrides);
  write_text_file(dir / "margin_alpha_mach.csv", fin_alpha_mach_csv(r));
  write_text_file(dir / "margin_wind_rail_exit.csv", fin_wind_csv(r));
  write_text_file(dir / "margin_fin_size.csv", fin_size_csv(r));
  bool plotted = false;
  if (gnuplot_available()) {
    write_text_file(dir / "fins.gp", fin_gnuplot_script(r));
    plotted = run_gnuplot(dir / "fins.gp");
  }
  const Config loaded = source.load(overrides);
  write_text_file(dir / "config.resolved.yaml", resolved_config_yaml(loaded));
  r.text = format_fin_sizing_text(r, Display(loaded.units)) + "wrote " + dir.string() +
           "/{margin_alpha_mach,margin_wind_rail_exit,margin_fin_size}.csv" +
           (plotted ? " and .png" : "") + "\n";
  return r;
}

}  // namespace caliber
