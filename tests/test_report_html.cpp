// report.html as a document: the design job on the built-in example (few Monte Carlo samples)
// and the structure of what it writes; the Monte Carlo histograms binned in C++; and, when
// Chromium is installed, the page rendered at 1000 and 1400 px without horizontal overflow.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <regex>
#include <sstream>

#include "lib/io/config.hpp"
#include "studies/design_report.hpp"
#include "studies/html_report.hpp"
#include "studies/mc_study.hpp"
#include "studies/output.hpp"
#include "studies/plot.hpp"
#include "tests/scratch.hpp"

using namespace caliber;
using caliber::testing::read_text;
using caliber::testing::scratch_dir;
namespace fs = std::filesystem;

namespace {

// The design job once for every test of this file: 24 samples keep it to seconds.
struct JobRun {
  fs::path dir;
  DesignJobResult result;
  std::string html;
};

const JobRun& job_run() {
  static const JobRun run = [] {
    JobRun r;
    r.dir = scratch_dir("report_html");
    r.result = run_design_job(ConfigSource::example(),
                              {{"monte_carlo.samples", "24"}, {"monte_carlo.seed", "5"}}, r.dir, 2);
    r.html = read_text(r.dir / "report.html");
    return r;
  }();
  return run;
}

// Strict RFC 4648 base64 decoding: only the alphabet, length a multiple of 4, padding at the
// end only. Returns false for anything else.
bool decode_base64(const std::string& text, std::string& out) {
  static const std::string alphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  if (text.size() % 4 != 0) return false;
  out.clear();
  for (std::size_t i = 0; i < text.size(); i += 4) {
    unsigned v = 0;
    int pad = 0;
    for (std::size_t j = 0; j < 4; ++j) {
      const char c = text[i + j];
      if (c == '=') {
        if (i + 4 != text.size() || j < 2) return false;
        ++pad;
        v <<= 6;
        continue;
      }
      if (pad > 0) return false;
      const std::size_t k = alphabet.find(c);
      if (k == std::string::npos) return false;
      v = (v << 6) | static_cast<unsigned>(k);
    }
    out += static_cast<char>((v >> 16) & 255);
    if (pad < 2) out += static_cast<char>((v >> 8) & 255);
    if (pad < 1) out += static_cast<char>(v & 255);
  }
  return true;
}

// The report with every data: URI's payload removed, to search for references in the rest.
// (By hand: libstdc++'s std::regex recurses per character and overflows the stack on a
// megabyte of base64.)
std::string without_data_uris(const std::string& html) {
  static const std::string alphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/=";
  std::string out;
  std::size_t from = 0;
  for (std::size_t at = html.find(";base64,"); at != std::string::npos;
       at = html.find(";base64,", from)) {
    out += html.substr(from, at + 8 - from);
    from = html.find_first_not_of(alphabet, at + 8);
    if (from == std::string::npos) return out;
  }
  return out + html.substr(from);
}

// One <img alt="..." src="data:MIME;base64,PAYLOAD"> of the report.
struct InlineImage {
  std::string alt, mime, payload;
};

// Every <img> of the report; an image that does not have that form is returned with an empty
// mime so that the test reports it.
std::vector<InlineImage> inline_images(const std::string& html) {
  std::vector<InlineImage> images;
  for (std::size_t at = html.find("<img"); at != std::string::npos;
       at = html.find("<img", at + 4)) {
    InlineImage image;
    const std::size_t end = html.find('>', at);
    const std::string tag = html.substr(at, end == std::string::npos ? end : end - at + 1);
    const std::string alt = " alt=\"", src = "\" src=\"data:";
    const std::size_t a = tag.find(alt), s = tag.find(src), b = tag.find(";base64,");
    if (a != std::string::npos && s != std::string::npos && b != std::string::npos && s > a &&
        b > s && tag.size() >= 2 && tag.compare(tag.size() - 2, 2, "\">") == 0) {
      image.alt = tag.substr(a + alt.size(), s - a - alt.size());
      image.mime = tag.substr(s + src.size(), b - s - src.size());
      image.payload = tag.substr(b + 8, tag.size() - 2 - b - 8);
    } else {
      image.alt = tag.substr(0, 80);
    }
    images.push_back(std::move(image));
  }
  return images;
}

// The text of the element that starts at `from` up to its closing tag.
std::string element(const std::string& html, std::size_t from, const std::string& close) {
  const std::size_t end = html.find(close, from);
  return end == std::string::npos ? "" : html.substr(from, end - from);
}

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

// An executable of that name on the PATH, or "".
std::string find_program(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (!path) return "";
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const fs::path p = fs::path(dir.empty() ? "." : dir) / name;
    std::error_code ec;
    if (fs::is_regular_file(p, ec) && access(p.c_str(), X_OK) == 0) return p.string();
  }
  return "";
}

}  // namespace

TEST_CASE("report.html opens with the verdict box, the requirements after it", "[report]") {
  const JobRun& run = job_run();
  const std::string& html = run.html;
  REQUIRE_THAT(html, Catch::StartsWith("<!DOCTYPE html>"));
  // The title, then the verdict as the first element of the body's content.
  const std::size_t h1_end = html.find("</h1>\n");
  REQUIRE(h1_end != std::string::npos);
  const std::string verdict_class = run.result.meets_requirements ? "verdict pass" : "verdict fail";
  const std::string opening = "<div id=\"verdict\" class=\"" + verdict_class + "\"><p ";
  CHECK(html.compare(h1_end + 6, opening.size(), opening) == 0);
  const std::size_t verdict = html.find("id=\"verdict\"");
  for (const char* later : {"<h2", "<table", "<img", "<pre"}) {
    INFO(later);
    CHECK(verdict < html.find(later));
  }
  // The verdict says why: a list of reasons.
  const std::string box = element(html, verdict, "</div>");
  CHECK_THAT(box, Catch::Contains("<li>") && Catch::Contains("6DOF apogee") &&
                      Catch::Contains("Monte Carlo robustness check"));
  // The style that colours it.
  CHECK_THAT(html, Catch::Contains(".verdict.pass{") && Catch::Contains(".verdict.fail{"));
}

TEST_CASE("report.html's requirement table has a pass or fail class on every row", "[report]") {
  const std::string& html = job_run().html;
  const std::size_t at = html.find("<table id=\"requirements\">");
  REQUIRE(at != std::string::npos);
  const std::string table = element(html, at, "</table>");
  const std::string body = element(table, table.find("<tbody>"), "</tbody>");
  // Every check of the verdict by stage: the 2DOF optimum's and the 6DOF check's apogee band,
  // margins over the ascent and max Mach, the Monte Carlo's probability.
  const std::size_t rows = count(body, "<tr");
  CHECK(rows >= 4);
  CHECK(count(body, "<tr class=\"pass\">") + count(body, "<tr class=\"fail\">") == rows);
  // The class agrees with the row's result cell.
  static const std::regex row("<tr class=\"(pass|fail)\">(?:<td>[^<]*</td>)*<td>([^<]*)</td></tr>");
  std::size_t matched = 0;
  for (auto it = std::sregex_iterator(body.begin(), body.end(), row); it != std::sregex_iterator();
       ++it, ++matched) {
    const std::string cls = (*it)[1], result = (*it)[2];
    INFO(result);
    CHECK((cls == "pass") == (result.rfind("pass", 0) == 0));
    CHECK((cls == "fail") == (result == "FAIL"));
  }
  CHECK(matched == rows);
  CHECK_THAT(table, Catch::Contains("2DOF optimum") && Catch::Contains("6DOF check") &&
                        Catch::Contains("apogee 3000 +- 100 m") &&
                        Catch::Contains("static margin over the ascent &gt;= 1 cal"));
}

TEST_CASE("report.html has its number tables as HTML tables", "[report]") {
  const std::string& html = job_run().html;
  for (const char* id :
       {"design-variables", "flight-comparison", "mc-probabilities", "mc-statistics", "timings"}) {
    INFO(id);
    const std::size_t at = html.find(std::string("<table id=\"") + id + "\">");
    REQUIRE(at != std::string::npos);
    CHECK(count(element(html, at, "</table>"), "<tr") >= 3);
  }
  // Terminal text is folded away, scrolls inside its box and never widens the page.
  CHECK(count(html, "<details><summary>") >= 4);
  CHECK_THAT(html, Catch::Contains("pre{") && Catch::Contains("overflow-x:auto"));
  CHECK_THAT(html, Catch::Contains("max-width:960px"));
}

TEST_CASE("Every image of report.html decodes and nothing outside it is referenced", "[report]") {
  const JobRun& run = job_run();
  const std::string& html = run.html;
  std::size_t images = 0, svgs = 0;
  for (const InlineImage& image : inline_images(html)) {
    ++images;
    INFO(image.alt);
    REQUIRE((image.mime == "image/png" || image.mime == "image/svg+xml"));
    std::string bytes;
    REQUIRE(decode_base64(image.payload, bytes));
    if (image.mime == "image/png") {
      // PNG signature (ISO/IEC 15948, 5.2) and the IHDR chunk first.
      CHECK(bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
      CHECK(bytes.compare(12, 4, "IHDR") == 0);
    } else {
      ++svgs;
      CHECK_THAT(bytes, Catch::StartsWith("<svg xmlns=\"http://www.w3.org/2000/svg\"") &&
                            Catch::EndsWith("</svg>\n"));
    }
  }
  CHECK(images == count(html, "<img"));
  CHECK(svgs == 2);  // the profile drawing, the trajectory with its ground track
  CHECK_THAT(html, Catch::Contains("alt=\"6DOF trajectory of the ascent: altitude over downrange "
                                   "and the ground track"));
  CHECK_THAT(read_text(run.dir / "trajectory.svg"), Catch::Contains("ground track of the ascent") &&
                                                        Catch::Contains(">apogee ") &&
                                                        Catch::Contains("launch point"));
  const std::string profile = read_text(run.dir / "profile.svg");
  CHECK_THAT(profile, Catch::Contains("CG lift-off") && Catch::Contains("CG burnout") &&
                          Catch::Contains("CP lift-off") && Catch::Contains("CP burnout"));
  if (gnuplot_available()) {
    // The plots the brief asks for, with their requirement bands.
    CHECK_THAT(html, Catch::Contains("alt=\"static margin over the 6DOF flight") &&
                         Catch::Contains("alt=\"apogee above the site histogram: ") &&
                         Catch::Contains("alt=\"apogee positions"));
    CHECK(images >= 8);
  } else {
    WARN("gnuplot is not installed: report.html checked without its plots");
  }
  // Self-contained: no link, script, style sheet import or address outside the file.
  const std::string rest = without_data_uris(html);
  for (const char* external :
       {"<link", "<script", "@import", "url(", "http:", "https:", "href=", "src=\"/", "file:"}) {
    INFO(external);
    CHECK(rest.find(external) == std::string::npos);
  }
  CHECK(count(rest, "src=\"") == count(rest, "src=\"data:"));
  // report.md keeps working beside it, with the same tables.
  const std::string md = read_text(run.dir / "report.md");
  CHECK_THAT(md, Catch::StartsWith("# caliber design report: ") &&
                     Catch::Contains("| check | requirement | value | where | result |") &&
                     Catch::Contains("](profile.svg)"));
}

TEST_CASE("Monte Carlo histograms are binned in C++ and exclude failed samples", "[report]") {
  // 100 values 0..99 and a NaN in 10 bins: bins of width 9.9 from 0, the maximum in the last.
  std::vector<double> v;
  for (int i = 0; i < 100; ++i) v.push_back(i);
  v.push_back(NAN);
  const Histogram h = histogram(v, 10);
  CHECK(h.low == 0.0);
  CHECK(h.width == Approx(9.9));
  CHECK(h.binned == 100);
  CHECK(h.no_value == 1);
  // Bin i is [9.9 i, 9.9 (i + 1)): 0..9, 10..19, ..., and the last, closed at the maximum,
  // 90..99.
  const std::vector<long> expected{10, 10, 10, 10, 10, 10, 10, 10, 10, 10};
  CHECK(h.counts == expected);
  CHECK(histogram({1.0, 1.0, NAN}, 10).counts.empty());  // nothing to spread over

  // A summary with a failed sample (its outputs NaN, as samples.csv writes it): excluded and
  // counted; the plot script draws the bins of hist_apogee_m.csv with the band as lines.
  const Config design = load_example_config();
  const MonteCarloConfig study = default_robustness_study(design);
  std::vector<McSample> samples(5);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    samples[i].index = i;
    samples[i].ok = i != 2;
    samples[i].outputs.fill(NAN);
    if (samples[i].ok) {
      samples[i].outputs[kApogee] = 2950.0 + 25.0 * static_cast<double>(i);
      samples[i].outputs[kMarginMin] = 1.2 + 0.1 * static_cast<double>(i);
    } else {
      samples[i].reason = "the rocket tumbles: angle of attack above 90 deg";
    }
  }
  const McSummary m = summarise_monte_carlo(design, study, {}, samples);
  const Histogram& apogee = m.histograms[kApogee];
  CHECK(apogee.binned == 4);
  CHECK(apogee.failed == 1);
  CHECK(apogee.band == std::vector<double>{2900.0, 3100.0});  // the example's 3000 +- 100 m
  CHECK(histogram_caption(apogee) == "4 samples; 1 failed samples excluded");
  CHECK(m.histograms[kMarginMin].band == std::vector<double>{1.0, 2.0});
  const std::string csv = mc_histogram_csv(apogee);
  CHECK_THAT(csv, Catch::StartsWith("bin_low,bin_high,bin_centre,count\n2950,"));
  long total = 0;
  std::istringstream rows(csv);
  std::string line;
  std::getline(rows, line);
  while (std::getline(rows, line)) total += std::stol(line.substr(line.rfind(',') + 1));
  CHECK(total == 4);
  const std::string gp = mc_gnuplot_script(m, 4);
  CHECK_THAT(gp, Catch::Contains("plot 'hist_apogee_m.csv' skip 1 using 3:4:($2-$1) with boxes") &&
                     Catch::Contains("set arrow from 2900, graph 0 to 2900, graph 1") &&
                     Catch::Contains("set arrow from 3100, graph 0 to 3100, graph 1") &&
                     Catch::Contains("4 samples; 1 failed samples excluded"));
  CHECK(gp.find("smooth frequency") == std::string::npos);

  // The design job's own run: its histogram holds every successful sample.
  const JobRun& run = job_run();
  const std::string job_csv = read_text(run.dir / "mc" / "hist_apogee_m.csv");
  long job_total = 0;
  std::istringstream job_rows(job_csv);
  std::getline(job_rows, line);
  while (std::getline(job_rows, line)) job_total += std::stol(line.substr(line.rfind(',') + 1));
  const std::string json = read_text(run.dir / "mc" / "summary.json");
  std::smatch failed;
  REQUIRE(std::regex_search(json, failed, std::regex("\"failed\": *([0-9]+)")));
  CHECK(job_total == 24 - std::stol(failed[1]));
}

TEST_CASE("report.html renders in Chromium at 1000 and 1400 px without sideways overflow",
          "[report]") {
  const std::string chromium = find_program("chromium");
  if (chromium.empty()) {
    WARN("chromium is not installed (Debian package chromium): rendering check skipped");
    return;
  }
  const JobRun& run = job_run();
  // A copy of the report with its folded terminal text open (so that its long lines are laid
  // out) and a script that records the page's widths into the DOM; the report itself carries
  // no script.
  const fs::path dir = scratch_dir("report_html_render");
  std::string probe = run.html;
  for (std::size_t at = probe.find("<details>"); at != std::string::npos;
       at = probe.find("<details>", at))
    probe.replace(at, 9, "<details open>");
  probe.insert(probe.rfind("</body>"),
               "<script>document.body.setAttribute('data-widths', "
               "document.documentElement.scrollWidth + 'x' + "
               "document.documentElement.clientWidth);</script>");
  caliber::write_text_file(dir / "probe.html", probe);
  for (int width : {1000, 1400}) {
    INFO("window width " << width);
    // One run per width (Chromium takes seconds to start): the DOM after the probe ran, and a
    // screenshot of the same page.
    const std::string shot = "shot_" + std::to_string(width) + ".png";
    const ProgramRun r = run_program(
        {"timeout", "120", chromium, "--headless", "--no-sandbox", "--disable-gpu",
         "--disable-dev-shm-usage",  // a container's small /dev/shm crashes Chromium
         "--hide-scrollbars", "--no-first-run", "--disable-extensions",
         "--disable-background-networking", "--user-data-dir=" + (dir / "profile").string(),
         "--window-size=" + std::to_string(width) + ",2000",
         "--screenshot=" + (dir / shot).string(), "--dump-dom",
         "file://" + (dir / "probe.html").string()},
        dir, "dom.txt");
    REQUIRE(r.ok);
    const std::string dom = read_text(dir / "dom.txt");
    const std::size_t at = dom.find("data-widths=\"");
    REQUIRE(at != std::string::npos);
    const std::string widths = dom.substr(at + 13, dom.find('"', at + 13) - at - 13);
    INFO("scrollWidth x clientWidth " << widths);
    const std::size_t x = widths.find('x');
    REQUIRE(x != std::string::npos);
    const int scroll = std::stoi(widths.substr(0, x)), client = std::stoi(widths.substr(x + 1));
    CHECK(client == width);
    CHECK(scroll <= client);
    // The screenshot: a PNG of the window's width.
    const std::string png = read_text(dir / shot);
    REQUIRE(png.size() > 24);
    CHECK(png.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
    // IHDR width, big-endian, at byte 16.
    const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(png[i]); };
    const long png_width = (byte(16) << 24) | (byte(17) << 16) | (byte(18) << 8) | byte(19);
    CHECK(png_width == width);
  }
}

TEST_CASE("report.html has the landing map when the Monte Carlo flew to landing", "[report]") {
  // The report of a job whose Monte Carlo landed (as one with recovery flown to landing does):
  // the landing points, their ellipses and the required radius as an SVG plot; without a
  // landing, no such plot.
  DesignJob job;
  job.name = "landing map";
  job.design = ConfigSource::example().load();
  job.design.requirements.landing_radius = 800.0;
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < 40; ++i)
    points.emplace_back(400 + 60 * std::cos(i), -50 + 30 * std::sin(2 * i));
  job.mc.samples = 40;
  job.mc.landing_points = points;
  job.mc.landing = landing_dispersion(points);
  const fs::path dir = scratch_dir("report_landing");
  write_design_report(job, dir);
  const std::string html = read_text(dir / "report.html");
  CHECK_THAT(html, Catch::Contains("alt=\"Monte Carlo landing points with the 1, 2 and 3 sigma "
                                   "ellipses") &&
                       Catch::Contains("and the required landing radius about the site\""));
  CHECK_THAT(read_text(dir / "landing.svg"),
             Catch::Contains("required landing radius 800 m") && Catch::Contains("3 sigma"));
  job.mc.landing.reset();
  const fs::path none = scratch_dir("report_no_landing");
  write_design_report(job, none);
  CHECK(read_text(none / "report.html").find("landing points") == std::string::npos);
  CHECK_FALSE(fs::exists(none / "landing.svg"));
}
