#include "studies/aero_study.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "lib/aero/aero_model.hpp"
#include "lib/core/errors.hpp"
#include "lib/core/units.hpp"
#include "lib/io/datcom.hpp"
#include "sim/flight2d.hpp"
#include "studies/output.hpp"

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

}  // namespace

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
  std::ostringstream out;
  std::ostringstream csv;
  const double d = c.rocket.diameter;
  if (!datcom_file.empty()) {
    const DatcomImport imp = read_datcom_for006(datcom_file, c.site.altitude);
    const AeroTables& t = imp.tables;
    t.write((dir / "aero_tables.csv").string(),
            "imported from Missile DATCOM " + imp.revision + " output " + datcom_file);
    out << "caliber aero: imported " << datcom_file << " (Missile DATCOM " << imp.revision << ", "
        << imp.cases << " cases)\n"
        << "  grid (DATCOM's own): " << t.alpha().size() << " alpha from "
        << rad_to_deg(t.alpha().front()) << " to " << rad_to_deg(t.alpha().back()) << " deg, "
        << t.beta().size() << " beta, " << t.mach().size() << " Mach from " << t.mach().front()
        << " to " << t.mach().back() << "\n"
        << "  reference: S " << t.reference().area << " m^2, c " << t.reference().length << " m, l "
        << t.reference().lateral_length << " m, moment centre " << t.reference().moment_reference
        << " m\n";
    for (const auto& n : imp.notes) out << "  note: " << n << "\n";
    out << "  Mach    CN_alpha   x_cp [m]   SM loaded   SM empty   CA(0)   CLM_q   CLL_p\n";
    csv << "mach,cn_alpha_per_rad,x_cp_m,static_margin_loaded_cal,static_margin_empty_cal,ca0,clm_"
           "q,cll_p\n";
    for (double m : t.mach()) {
      const double a = deg_to_rad(1.0);
      const double cna = (t.evaluate(a, 0, m)[kCN] - t.evaluate(-a, 0, m)[kCN]) / (2 * a);
      const double xcp = table_x_cp(t, m);
      const CoefficientSet z = t.evaluate(0, 0, m);
      const double sml = (xcp - c.mass_model().loaded().cg) / d, sme = (xcp - c.mass_model().empty().cg) / d;
      out << fmt("  %-6.2f", m) << fmt("%9.3f", cna) << fmt("%11.4f", xcp) << fmt("%12.3f", sml)
          << fmt("%11.3f", sme) << fmt("%8.3f", z[kCA]) << fmt("%8.1f", z[kCLMq])
          << fmt("%8.2f", z[kCLLp]) << "\n";
      csv << format_number(m) << ',' << format_number(cna) << ',' << format_number(xcp) << ','
          << format_number(sml) << ',' << format_number(sme) << ',' << format_number(z[kCA]) << ','
          << format_number(z[kCLMq]) << ',' << format_number(z[kCLLp]) << '\n';
    }
  } else {
    const SemiEmpiricalAero aero = aero_model(c);
    const DragCurve* axial = c.aero.drag_source == DragSource::build_up ? nullptr : &c.aero.drag;
    const AeroTables t = aero.tables(c.aero.grid, c.aero.moment_reference, axial);
    const std::string interference = c.aero.interference == Interference::slender_body
                                         ? "slender-body K_W(B) + K_B(W)"
                                         : "classical Barrowman 1 + r/(s+r)";
    t.write((dir / "aero_tables.csv").string(),
            "caliber semi-empirical model, " + interference + ", design " + c.name);
    write_text_file(dir / "for005.dat",
                    write_datcom_for005(c, c.aero.grid, c.aero.moment_reference));
    out << "caliber aero: " << c.name << ", semi-empirical model (" << interference << ")\n"
        << "  tables: " << t.alpha().size() << " alpha x " << t.beta().size() << " beta x "
        << t.mach().size() << " Mach, moment centre " << c.aero.moment_reference
        << " m aft of the nose tip\n"
        << "  components at Mach 0.3:\n";
    for (const auto& comp : aero.components(0.3)) {
      std::string name = comp.name;
      name.resize(std::max<std::size_t>(name.size(), 46), ' ');
      out << "    " << name << " CN_alpha " << fmt("%7.3f", comp.cn_alpha) << "  x_cp "
          << fmt("%.4f", comp.x_cp) << " m\n";
    }
    out << "  Mach  CN_alpha  x_cp [m]  SM loaded  SM empty  CD off   CD on   CN_q    CLM_q   "
           "CN_ad  CLM_ad   CLL_p\n";
    csv << "mach,cn_alpha_per_rad,x_cp_m,static_margin_loaded_cal,static_margin_empty_cal,cd_power_"
           "off,"
           "cd_power_on,cn_q,clm_q,cn_alphadot,clm_alphadot,cll_p,cy_r,cln_r\n";
    for (double m : c.aero.grid.mach) {
      const double xcp = aero.x_cp(0.0, m);
      const double sml = (xcp - c.mass_model().loaded().cg) / d, sme = (xcp - c.mass_model().empty().cg) / d;
      const double off = aero.drag(m, false).total, on = aero.drag(m, true).total;
      const DampingDerivatives dd = aero.damping(m, c.aero.moment_reference);
      out << fmt("  %-5.2f", m) << fmt("%9.3f", aero.cn_alpha(m)) << fmt("%10.4f", xcp)
          << fmt("%11.3f", sml) << fmt("%10.3f", sme) << fmt("%8.4f", off) << fmt("%8.4f", on)
          << fmt("%8.2f", dd.cn_q) << fmt("%9.2f", dd.clm_q) << fmt("%8.2f", dd.cn_alphadot)
          << fmt("%8.2f", dd.clm_alphadot) << fmt("%8.2f", dd.cll_p) << "\n";
      for (double v : {m, aero.cn_alpha(m), xcp, sml, sme, off, on, dd.cn_q, dd.clm_q,
                       dd.cn_alphadot, dd.clm_alphadot, dd.cll_p, dd.cy_r, dd.cln_r}) {
        csv << format_number(v) << (v == dd.cln_r ? '\n' : ',');
      }
    }
    const DragBreakdown b = aero.drag(0.5, false);
    out << "  drag at Mach 0.5 (power off): body friction " << fmt("%.4f", b.body_friction)
        << ", fin friction " << fmt("%.4f", b.fin_friction) << ", nose pressure "
        << fmt("%.4f", b.nose_pressure) << ", base " << fmt("%.4f", b.base)
        << ", fin leading edges " << fmt("%.4f", b.fin_leading_edge) << ", fin trailing edges "
        << fmt("%.4f", b.fin_trailing_edge) << ", rail guides " << fmt("%.4f", b.guides) << " (Re "
        << fmt("%.3g", b.reynolds) << ")\n"
        << "  roll forcing CLL_delta " << fmt("%.3f", aero.cll_delta(0.5))
        << " per rad of cant at Mach 0.5; the fins' cant gives CLL "
        << fmt("%.5f", aero.cll_cant(0.5))
        << "\n  zero at these symmetries: CA_q, CY_p, CLN_p, CLL_r\n";
  }
  if (!compare_file.empty()) out << compare_with_datcom(c, compare_file).text;
  write_text_file(dir / "aero_summary.csv", csv.str());
  write_text_file(dir / "config.resolved.yaml", resolved_config_yaml(c));
  out << "wrote " << (dir / "aero_tables.csv").string() << ", "
      << (dir / "aero_summary.csv").string()
      << (datcom_file.empty() ? ", " + (dir / "for005.dat").string() : std::string()) << "\n";
  return out.str();
}

FinSizingResult run_fin_sizing(const ConfigSource& source, const std::vector<Override>& overrides,
                               const std::filesystem::path& dir) {
  make_output_dir(dir);
  const Config c = source.load(overrides);
  const SemiEmpiricalAero aero = aero_model(c);
  const double d = c.rocket.diameter, lower = c.requirements.static_margin_min,
               upper = c.requirements.static_margin_max.value_or(INFINITY);
  FinSizingResult result;
  std::ostringstream out;
  // 1. Static margin over alpha x Mach, loaded and empty CG.
  std::ostringstream grid;
  grid << "alpha_deg,mach,static_margin_loaded_cal,static_margin_empty_cal,x_cp_m\n";
  for (int m10 = 1; m10 <= 8; ++m10) {
    const double mach = 0.1 * m10;
    for (int a = 0; a <= 20; ++a) {
      const double x = aero.x_cp(deg_to_rad(a), mach);
      grid << a << ',' << format_number(mach) << ',' << format_number((x - c.mass_model().loaded().cg) / d)
           << ',' << format_number((x - c.mass_model().empty().cg) / d) << ',' << format_number(x) << '\n';
    }
    grid << '\n';  // gnuplot's blank line between scans
  }
  write_text_file(dir / "margin_alpha_mach.csv", grid.str());
  // 2. Margin at rail exit (loaded CG, 90-degree cross wind) over wind x rail-exit speed.
  const Atmosphere air(c.site.temperature_offset);
  const double a_site = air.at(c.site.altitude).speed_of_sound;
  auto rail_margin = [&](double wind, double v_exit) {
    return aero.static_margin(std::atan2(wind, v_exit), v_exit / a_site, c.mass_model().loaded().cg);
  };
  std::ostringstream wind_csv;
  wind_csv << "wind_mps,rail_exit_speed_mps,alpha_deg,static_margin_loaded_cal\n";
  for (int v = 10; v <= 50; v += 2) {
    for (int w = 0; w <= 15; ++w) {
      wind_csv << w << ',' << v << ',' << format_number(rad_to_deg(std::atan2(w, v))) << ','
               << format_number(rail_margin(w, v)) << '\n';
    }
    wind_csv << '\n';
  }
  write_text_file(dir / "margin_wind_rail_exit.csv", wind_csv.str());
  // The design's rail-exit speed from the 2DOF, and the largest wind that keeps the lower bound
  // (the margin falls as the wind grows: bisection on [0, 50] m/s).
  const FlightResult flight = fly_2dof(c).result;
  result.rail_exit_speed = flight.rail_exit_speed;
  const double v_exit = flight.rail_exit_speed;
  if (rail_margin(0.0, v_exit) < lower) {
    result.max_wind = 0.0;
  } else if (rail_margin(50.0, v_exit) >= lower) {
    result.max_wind = 50.0;
  } else {
    double lo = 0.0, hi = 50.0;
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      (rail_margin(mid, v_exit) >= lower ? lo : hi) = mid;
    }
    result.max_wind = lo;
  }
  // 3. Fin size sweep: the 2DOF's margin over the ascent (rail exit with the configured wind,
  // burnout, extremes) for each D.
  const bool clipped = c.rocket.fins.shape == FinShape::clipped_delta;
  const double d0 = clipped ? c.rocket.fins.size : c.rocket.fins.span;
  const std::string key = clipped ? "rocket.fins.size" : "rocket.fins.span";
  std::ostringstream sweep;
  sweep << (clipped ? "fin_size_m" : "fin_span_m")
        << ",static_margin_rail_exit_cal,static_margin_burnout_cal,static_margin_min_cal,static_"
           "margin_max_cal,apogee_m\n";
  std::vector<std::pair<double, FlightResult>> points;
  for (int i = 0; i <= 40; ++i) {
    const double size = d0 * (0.5 + 1.5 * i / 40.0);
    std::vector<Override> o = overrides;
    o.push_back({key, format_number(size)});
    try {
      const FlightResult r = fly_2dof(source.load(o)).result;
      points.push_back({size, r});
      sweep << format_number(size) << ',' << format_number(r.static_margin_rail_exit) << ','
            << format_number(r.static_margin_burnout) << ',' << format_number(r.static_margin_min)
            << ',' << format_number(r.static_margin_max) << ',' << format_number(r.apogee) << '\n';
    } catch (const InputError&) {
      // A fin too large for the body (root chord beyond the nose): the sweep stops there.
      break;
    } catch (const SimulationError&) {
    }
  }
  write_text_file(dir / "margin_fin_size.csv", sweep.str());
  result.size_min = result.size_max = NAN;
  for (const auto& [size, r] : points) {
    if (r.static_margin_min >= lower && r.static_margin_max <= upper) {
      if (std::isnan(result.size_min)) result.size_min = size;
      result.size_max = size;
    }
  }
  out << "caliber fins: " << c.name << " (" << (clipped ? "clipped-delta D" : "trapezoidal span")
      << " " << d0 << " m)\n"
      << "  static margin at alpha 0: loaded "
      << fmt("%.2f", aero.static_margin(0, 0.3, c.mass_model().loaded().cg)) << " cal, empty "
      << fmt("%.2f", aero.static_margin(0, 0.3, c.mass_model().empty().cg)) << " cal (Mach 0.3); "
      << "at Mach 0.8 empty " << fmt("%.2f", aero.static_margin(0, 0.8, c.mass_model().empty().cg))
      << " cal\n"
      << "  rail-exit speed " << fmt("%.2f", v_exit)
      << " m/s: the largest 90-degree wind keeping SM >= " << lower << " cal at rail exit is "
      << fmt("%.2f", result.max_wind) << " m/s (configured wind " << c.wind.speed << " m/s gives "
      << fmt("%.2f", flight.static_margin_rail_exit) << " cal)\n";
  if (std::isnan(result.size_min)) {
    out << "  no fin size in [" << fmt("%.4f", points.empty() ? d0 : points.front().first) << ", "
        << fmt("%.4f", points.empty() ? d0 : points.back().first) << "] m keeps " << lower
        << " <= SM <= " << upper << " over the ascent with the configured wind\n";
  } else {
    out << "  fin sizes keeping " << lower << " <= SM <= " << upper
        << " over the ascent: " << fmt("%.4f", result.size_min) << " to "
        << fmt("%.4f", result.size_max) << " m (sweep step " << fmt("%.4f", 1.5 * d0 / 40)
        << " m)\n";
  }
  if (gnuplot_available()) {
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
       << lower << " with lines dt 2 title 'band', " << upper << " with lines dt 2 notitle\n";
    write_text_file(dir / "fins.gp", gp.str());
    run_gnuplot(dir / "fins.gp");
  }
  write_text_file(dir / "config.resolved.yaml", resolved_config_yaml(c));
  out << "wrote " << dir.string()
      << "/{margin_alpha_mach,margin_wind_rail_exit,margin_fin_size}.csv"
      << (gnuplot_available() ? " and .png" : "") << "\n";
  result.text = out.str();
  return result;
}

}  // namespace caliber
