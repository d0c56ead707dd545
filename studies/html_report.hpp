#pragma once
// A report as one self-contained HTML document: a verdict box, tables, images inline as data:
// URIs, terminal text in scrolling boxes; one short style sheet, no scripts, no external
// resources, readable at 1000 px wide. Tables render as Markdown too, for report.md.
#include <string>
#include <string_view>
#include <vector>

#include "studies/design_report.hpp"

namespace caliber {

/// Text safe inside HTML elements and double-quoted attributes.
std::string html_escape(std::string_view text);

/// A table of text cells.
struct ReportTable {
  std::string id;  ///< HTML id (may be empty)
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  /// CSS class per row ("pass", "fail"); empty, or one per row.
  std::vector<std::string> row_classes;
  std::string caption;  ///< may be empty
};

/// <table> (inside a box that scrolls sideways when the table is wider than the page).
std::string html_table(const ReportTable& table);
/// A GitHub-flavoured Markdown table (| separators escaped), the caption after it.
std::string markdown_table(const ReportTable& table);

/// An HTML document built in order.
class HtmlDocument {
 public:
  explicit HtmlDocument(std::string title) : title_(std::move(title)) {}
  /// The box that opens the report: green when `pass`, red otherwise; a headline and the
  /// reasons below it as a list.
  void verdict(bool pass, const std::string& headline, const std::vector<std::string>& reasons);
  void heading(const std::string& text);
  void paragraph(const std::string& text);
  void table(const ReportTable& table);
  /// Terminal text, folded under `summary`: lines keep their layout and scroll inside the box.
  void preformatted(const std::string& text, const std::string& summary);
  /// An image inline as a data: URI of its bytes ("image/png", "image/svg+xml").
  void image(const std::string& bytes, const std::string& mime, const std::string& caption);
  /// The whole document.
  std::string str() const;

 private:
  std::string title_;
  std::string body_;
};

// The design report's tables and the reasons under its verdict, from the job's structured
// results (never parsed back from printed text).

/// Why the verdict is what it is: each violated requirement and by how much, the 6DOF apogee
/// against the band, the requirements at their limits, the search bounds reached and the
/// Monte Carlo probability of meeting every requirement.
std::vector<std::string> design_verdict_reasons(const DesignJob& job);
/// id "requirements": requirement, value, required, margin, result; row class pass or fail.
ReportTable requirements_table(const DesignJob& job);
/// id "design-variables": the motor, masses and fins of the design.
ReportTable design_variables_table(const DesignJob& job);
/// id "flight-comparison": the 2DOF and 6DOF flights of the design side by side.
ReportTable flight_comparison_table(const FlightResult& two_dof, const Flight6DResult& six_dof,
                                    const Display& display = Display());
/// id "mc-probabilities": each requirement's probability over the samples.
ReportTable mc_probability_table(const McSummary& summary, const Display& display = Display());
/// id "mc-statistics": mean, spread and percentiles per output.
ReportTable mc_statistics_table(const McSummary& summary, const Display& display = Display());
/// id "timings": the stages and the time each took.
ReportTable timing_table(const DesignJob& job);

}  // namespace caliber
