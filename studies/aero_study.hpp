#pragma once
// The aerodynamics command (tables, summary, DATCOM deck) and the fin-sizing study. Each is
// computed into a result struct; text, CSV and gnuplot renderers take the struct.
#include <filesystem>
#include <string>
#include <vector>

#include "lib/aero/aero_model.hpp"
#include "lib/aero/aero_tables.hpp"
#include "lib/io/config.hpp"
#include "lib/io/datcom.hpp"
#include "sim/flight_result.hpp"

namespace caliber {

/// One Mach number of the semi-empirical model's summary.
struct AeroMachRow {
  double mach = 0.0;
  double cn_alpha = 0.0;       ///< [1/rad]
  double x_cp = 0.0;           ///< [m] aft of the nose tip, alpha 0
  double margin_loaded = 0.0;  ///< [cal] loaded CG
  double margin_empty = 0.0;   ///< [cal] empty CG
  double cd_power_off = 0.0, cd_power_on = 0.0;
  DampingDerivatives damping;  ///< about the tables' moment reference
};

/// The semi-empirical model of a design, summarised.
struct AeroModelSummary {
  std::string design;
  std::string interference;                                        ///< in words
  std::size_t alpha_points = 0, beta_points = 0, mach_points = 0;  ///< of the tables
  double moment_reference = 0.0;                                   ///< [m]
  std::vector<NormalForceComponent> components;                    ///< at Mach 0.3
  std::vector<AeroMachRow> rows;                                   ///< per table Mach number
  DragBreakdown drag;                                              ///< at Mach 0.5, power off
};
AeroModelSummary summarise_aero_model(const Config& config, const SemiEmpiricalAero& aero,
                                      const AeroTables& tables);
std::string format_aero_model_text(const AeroModelSummary& summary);
/// aero_summary.csv of the model: 14 columns, one row per Mach number.
std::string aero_model_csv(const AeroModelSummary& summary);

/// One Mach number of imported tables.
struct DatcomMachRow {
  double mach = 0.0, cn_alpha = 0.0, x_cp = 0.0, margin_loaded = 0.0, margin_empty = 0.0;
  double ca0 = 0.0, clm_q = 0.0, cll_p = 0.0;
};

/// Missile DATCOM output read into tables, summarised.
struct DatcomSummary {
  std::string file, revision;
  int cases = 0;
  std::vector<double> alpha, beta, mach;  ///< the tables' axes (alpha, beta [rad])
  AeroReference reference;
  std::vector<std::string> notes;
  std::vector<DatcomMachRow> rows;
};
DatcomSummary summarise_datcom(const Config& config, const std::string& file,
                               const DatcomImport& import);
std::string format_datcom_text(const DatcomSummary& summary);
/// aero_summary.csv of an import: 8 columns, one row per Mach number.
std::string datcom_csv(const DatcomSummary& summary);

/// Builds the 17 tables from the geometry (or imports a DATCOM for006.dat), writes them and a
/// summary to `dir`, and returns the printed summary. Files: aero_tables.csv (the table file
/// aerodynamics.tables can point the 6DOF at), aero_summary.csv, for005.dat (a Missile
/// DATCOM deck of the same geometry, for users who have DATCOM).
/// With `compare_file` (a for006.dat of the same geometry), the summary ends with the
/// side-by-side comparison of compare_with_datcom.
std::string run_aero_study(const Config& config, const std::string& datcom_file,
                           const std::filesystem::path& dir, const std::string& compare_file = "");

/// caliber's model of the configured geometry next to Missile DATCOM's output for it, at
/// DATCOM's Mach numbers (beta 0, the altitude nearest the site), in DATCOM's reference
/// quantities (its moment centre, reference length and lateral reference length).
struct DatcomComparison {
  struct AtMach {
    double mach;
    double cn_alpha[2];  ///< [1/rad] CN(1 deg) / 1 deg: caliber, DATCOM
    double x_cp0[2];     ///< [m] centre of pressure at 1 deg
    double ca0[2];       ///< axial force at alpha 0
    double clm_q[2];     ///< pitch damping about DATCOM's moment centre
    double cn_q[2];
    double cll_p[2];
    double travel[2];     ///< [cal] forward travel of the CP from 1 deg to the largest alpha
    double travel_alpha;  ///< [deg] that alpha (the largest of DATCOM's grid, at most 7.5)
  };
  struct AtAlpha {
    double mach, alpha_deg;
    double cn[2];
    double x_cp[2];  ///< [m] aft of the nose tip
  };
  std::vector<AtMach> mach;
  std::vector<AtAlpha> alpha;  ///< every positive alpha of DATCOM's grid up to 30 deg
  std::string text;            ///< the printed tables
};
DatcomComparison compare_with_datcom(const Config& config, const std::string& for006);

/// The fin-sizing study's data and findings.
struct FinSizingResult {
  double max_wind = 0.0;  ///< [m/s] largest 90-degree wind with SM >= lower bound at rail exit
  /// The margin holds up to the wind that puts the rail exit at 30 deg of angle of attack,
  /// where the search stops (the end of the aerodynamic model's range): max_wind is that
  /// wind, a lower bound.
  bool max_wind_beyond = false;
  double rail_exit_speed = 0.0;           ///< [m/s] the design's, from the 2DOF flight
  double size_min = 0.0, size_max = 0.0;  ///< [m] fin sizes D keeping 1 <= SM <= 2 (NaN: none)
  std::string text;                       ///< printed summary

  std::string design;
  bool clipped_delta = true;        ///< the fin size is D (else the trapezoidal span)
  double nominal_size = 0.0;        ///< [m]
  double lower = 0.0, upper = 0.0;  ///< [cal] the margin band
  double margin_loaded_03 = 0.0, margin_empty_03 = 0.0, margin_empty_08 = 0.0;  ///< alpha 0
  double configured_wind = 0.0;                                                 ///< [m/s]
  double configured_rail_margin = 0.0;  ///< [cal] the 2DOF's at rail exit
  /// Margin over angle of attack (0..20 deg) x Mach (0.1..0.8): blocks of one Mach.
  struct AlphaMachPoint {
    double alpha_deg, mach, margin_loaded, margin_empty, x_cp;
  };
  std::vector<std::vector<AlphaMachPoint>> alpha_mach;
  /// Margin at rail exit (loaded CG) over cross wind x rail-exit speed: blocks of one speed.
  struct WindPoint {
    double wind, rail_exit_speed, alpha_deg, margin;
  };
  std::vector<std::vector<WindPoint>> wind_rail_exit;
  /// The 2DOF over fin sizes (the sweep stops where a fin no longer fits the body).
  std::vector<std::pair<double, FlightResult>> sizes;
};

/// The fin-sizing study: static margin over alpha x Mach (loaded and empty CG), over cross
/// wind x rail-exit speed, the largest tolerable wind, and a sweep of the fin size D with the
/// range that keeps the margin in the band over the ascent (text left empty).
FinSizingResult compute_fin_sizing(const ConfigSource& source,
                                   const std::vector<Override>& overrides);
std::string format_fin_sizing_text(const FinSizingResult& result,
                                   const Display& display = Display());
std::string fin_alpha_mach_csv(const FinSizingResult& result);
std::string fin_wind_csv(const FinSizingResult& result);
std::string fin_size_csv(const FinSizingResult& result);
std::string fin_gnuplot_script(const FinSizingResult& result);

/// Computes the study, writes its CSVs, plots and resolved configuration to `dir` and fills
/// in the printed text.
FinSizingResult run_fin_sizing(const ConfigSource& source, const std::vector<Override>& overrides,
                               const std::filesystem::path& dir);

}  // namespace caliber
