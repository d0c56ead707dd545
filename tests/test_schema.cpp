// The configuration schema: one description drives the reader, the writer, --set, the Monte
// Carlo paths and the generated reference (lib/io/config_schema.cpp).
#include <yaml-cpp/yaml.h>

#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "lib/core/errors.hpp"
#include "lib/core/numbers.hpp"
#include "lib/io/config.hpp"
#include "lib/io/config_schema.hpp"
#include "lib/io/example_config.hpp"

using namespace caliber;

namespace {

const std::string kEverySection =
    std::string(CALIBER_SOURCE_DIR) + "/tests/data/config/every_section.yaml";
// The general form of the airframe and the weather's other branches.
const std::string kEverySectionGeneral =
    std::string(CALIBER_SOURCE_DIR) + "/tests/data/config/every_section_general.yaml";

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string error_of(const std::string& text, const std::vector<Override>& o = {}) {
  try {
    load_config_text(text, "rocket.yaml", ".", o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Navigates a written document along a schema path ("a.b[2].c").
bool document_has(YAML::Node node, const std::string& path) {
  std::string key;
  auto step = [&](const std::string& k) {
    if (k.empty()) return true;
    if (!node.IsMap() || !node[k]) return false;
    YAML::Node next = node[k];
    node.reset(next);
    return true;
  };
  for (std::size_t i = 0; i < path.size(); ++i) {
    const char c = path[i];
    if (c == '.') {
      if (!step(key)) return false;
      key.clear();
    } else if (c == '[') {
      if (!step(key)) return false;
      key.clear();
      const std::size_t end = path.find(']', i);
      const std::size_t index = std::stoul(path.substr(i + 1, end - i - 1));
      if (!node.IsSequence() || index >= node.size()) return false;
      YAML::Node next = node[index];
      node.reset(next);
      i = end;
      if (i + 1 < path.size() && path[i + 1] == '.') ++i;
    } else {
      key.push_back(c);
    }
  }
  return step(key);
}

// A value slightly different from v that stays inside the field's range.
double nudged(double v, const Range& r) {
  const double up = v == 0.0 ? 1e-3 : v * (1.0 + 1e-3);
  if (r.contains(up)) return up;
  const double down = v == 0.0 ? -1e-3 : v * (1.0 - 1e-3);
  return r.contains(down) ? down : v;
}

}  // namespace

TEST_CASE("A design file with every section reads, writes and reads back to the same values",
          "[schema]") {
  for (const std::string& file : {kEverySectionGeneral, kEverySection}) {
    INFO(file);
    const Config a = load_config_file(file);
    const std::string yaml = resolved_config_yaml(a);
    const Config b = load_config_text(yaml, "resolved.yaml", ".");
    CHECK(b.same_values(a));
    CHECK(resolved_config_yaml(b) == yaml);
    // Every key in use is in the written file, so nothing is dropped on the way (the writer
    // that dropped monte_carlo was why `design` ignored monte_carlo.samples).
    Config copy = a;
    const YAML::Node written = YAML::Load(yaml);
    int checked = 0;
    for (const SchemaPath& p : schema_paths([&](ConfigVisitor& v) { describe(v, copy); })) {
      if (!p.active) continue;
      INFO(p.path);
      CHECK(document_has(written, p.path));
      ++checked;
    }
    CHECK(checked > 80);
  }
  const Config a = load_config_file(kEverySection);
  const Config b = load_config_text(resolved_config_yaml(a), "resolved.yaml", ".");
  REQUIRE(b.monte_carlo.has_value());
  CHECK(b.monte_carlo->samples == 50);
  CHECK(b.monte_carlo->seed == 7);
  CHECK(b.monte_carlo->parameters.size() == 5);
  CHECK(b.monte_carlo->nominal.size() == 2);
  CHECK(b.name == "every section: quotes ' and \" survive");
  // The sweep angle is read as the equivalent sweep length (span tan 40 deg).
  CHECK(a.rocket.fins.sweep_length == Approx(0.15 * std::tan(deg_to_rad(40.0))).epsilon(1e-12));
}

TEST_CASE("Every number of the design file survives --set, the writer and the reader", "[schema]") {
  for (const std::string& file : {kEverySectionGeneral, kEverySection}) {
    INFO(file);
    Config base = load_config_file(file);
    int checked = 0;
    for (const SchemaField& f : config_numbers(base)) {
      if (!f.active || (f.optional && !f.optional->has_value())) continue;
      const double v = f.value ? *f.value : **f.optional;
      const double w = nudged(v, f.info.range);
      REQUIRE(w != v);
      INFO(f.path << " = " << format_number(w));
      // Given in SI with its unit, so that the expected value is exact.
      const std::string unit(si_unit(f.info.quantity));
      const std::string text = format_number(w) + (unit.empty() ? "" : " " + unit);
      Config c = load_config_file(file, {{f.path, text}});
      Config back = load_config_text(resolved_config_yaml(c), "resolved.yaml", ".");
      auto value_in = [&](Config& config) {
        for (const SchemaField& g : config_numbers(config)) {
          if (g.path == f.path) return g.value ? *g.value : g.optional->value_or(NAN);
        }
        return static_cast<double>(NAN);
      };
      CHECK(value_in(c) == w);
      CHECK(value_in(back) == w);
      CHECK(back.same_values(c));
      ++checked;
    }
    CHECK(checked > 50);
  }
}

TEST_CASE("Overrides (--set) take lists and list items", "[schema]") {
  const Config c = load_example_config({{"aerodynamics.grid.mach", "[0.1, 0.5, 0.9]"}});
  CHECK(c.aero.grid.mach == std::vector<double>{0.1, 0.5, 0.9});
  const Config d = load_example_config(
      {{"aerodynamics.grid.mach", "[0.1, 0.5, 0.9]"}, {"aerodynamics.grid.mach[1]", "0.6"}});
  CHECK(d.aero.grid.mach == std::vector<double>{0.1, 0.6, 0.9});
  CHECK_THAT(
      error_of(std::string(example_config_yaml()), {{"aerodynamics.grid.mach", "[0.5, 0.1]"}}),
      Catch::Contains("--set aerodynamics.grid.mach") &&
          Catch::Contains("Mach numbers must increase"));
  CHECK_THROWS_WITH(
      load_example_config({{"aerodynamics.grid.mach", "[0.1, 0.5"}}),
      Catch::Contains("--set aerodynamics.grid.mach") && Catch::Contains("not a valid YAML list"));
}

TEST_CASE("Keys of another branch, repeated keys and overflowing values are errors", "[schema]") {
  const std::string example(example_config_yaml());
  // A nose parameter for an ellipsoid says which shapes take one.
  CHECK_THAT(error_of(example, {{"rocket.nose.parameter", "0.5"}}),
             Catch::Contains("rocket.nose.parameter: is only used when shape is secant-ogive or "
                             "shape is haack"));
  // yaml-cpp keeps the first of two equal keys; caliber refuses the file instead.
  std::string twice = example;
  twice.replace(twice.find("  length: 5.48 m"), 0, "  length: 6 m\n");
  CHECK_THAT(error_of(twice), Catch::Contains("rail.length: duplicate key (first given at line"));
  // 1e308 miles is not a finite length.
  CHECK_THAT(error_of(example, {{"requirements.apogee", "1e308 mi"}}),
             Catch::Contains("requirements.apogee"));
  CHECK_THAT(error_of(example, {{"requirements.apogee", "2e5 m"}}),
             Catch::Contains("expected a length in (0, 100000] m"));
  // A folder given as the design file.
  CHECK_THROWS_WITH(load_config_file(CALIBER_SOURCE_DIR),
                    Catch::Contains("is a folder; expected a design file"));
}

TEST_CASE("The YAML reference in docs/ is the one the schema generates", "[schema]") {
  // docs/config-reference.md is generated by `caliber config-reference --out ...`; this test
  // fails when the schema changes and the reference is not regenerated.
  const std::string committed =
      read_text(std::string(CALIBER_SOURCE_DIR) + "/docs/config-reference.md");
  CHECK(committed == config_reference_markdown());
  for (const char* key : {"`altitude`", "`sweep_angle`", "`relative_sd`", "`moment_reference`"}) {
    CHECK_THAT(committed, Catch::Contains(key));
  }
}

TEST_CASE("Enumerations are written and read by their words, not their order", "[schema]") {
  CHECK(fin_shape_words().word(FinShape::clipped_delta) == "clipped-delta");
  CHECK(fin_shape_words().value("trapezoidal") == FinShape::trapezoidal);
  CHECK(flight_model_words().word_list() == std::vector<std::string>{"2dof", "6dof"});
  for (const std::string& w : integrator_words().word_list()) {
    const Config c = load_example_config({{"simulation.integrator", w}});
    CHECK(integrator_words().word(c.simulation.integrator) == w);
  }
  for (const std::string& w : nose_shape_words().word_list()) {
    std::vector<Override> o{{"rocket.nose.shape", w}};
    if (w == "secant-ogive") o.push_back({"rocket.nose.parameter", "1.2"});
    if (w == "haack" || w == "parabolic") o.push_back({"rocket.nose.parameter", "0.2"});
    if (w == "power") o.push_back({"rocket.nose.parameter", "0.5"});
    const Config c = load_example_config(o);
    CHECK(nose_shape_words().word(c.rocket.nose.shape) == w);
    const Config back = load_config_text(resolved_config_yaml(c), "resolved.yaml", ".");
    CHECK(back.same_values(c));
  }
}
