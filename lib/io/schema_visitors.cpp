#include "lib/io/schema_visitors.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "lib/core/errors.hpp"
#include "lib/core/numbers.hpp"
#include "lib/core/units.hpp"

namespace caliber {
namespace fs = std::filesystem;

namespace {

std::string join_path(const std::string& prefix, std::string_view key) {
  return prefix.empty() ? std::string(key) : prefix + "." + std::string(key);
}

std::string expected_quantity(const FieldInfo& f) {
  std::string expected(quantity_name(f.quantity));
  const double factor = f.unit.empty() ? 1.0 : unit_factor(f.unit, f.quantity);
  const std::string bounds = f.range.describe(factor, f.unit);
  if (!bounds.empty()) expected += " " + bounds;
  return expected;
}

std::string words_text(const std::vector<WordInfo>& words) {
  std::string s;
  for (std::size_t i = 0; i < words.size(); ++i) s += (i ? ", " : "") + std::string(words[i].word);
  return s;
}

// ----------------------------------------------------------------------------------------
// Reading

class SchemaReader final : public ConfigVisitor {
 public:
  SchemaReader(YamlReader& reader, const YAML::Node& root, fs::path base_dir)
      : reader_(reader), base_dir_(std::move(base_dir)) {
    frames_.push_back({reader_.root(root), YAML::Node(), {}});
  }
  Mode mode() const override { return Mode::read; }

  void finish() { close(frames_.back()); }

  void quantity(const FieldInfo& f, double& value, std::optional<double> fallback) override {
    if (skip(f)) return;
    Map& m = map();
    const std::optional<double> v =
        m.optional_quantity(std::string(f.key), f.quantity, f.unit, f.range);
    if (v) {
      value = *v;
    } else if (fallback) {
      value = *fallback;
    } else {
      m.quantity(std::string(f.key), f.quantity, f.unit, f.range);  // records "missing"
      value = std::numeric_limits<double>::quiet_NaN();
    }
  }

  void computed_quantity(const FieldInfo& f, double& value, std::string_view) override {
    if (skip(f)) return;
    value = map()
                .optional_quantity(std::string(f.key), f.quantity, f.unit, f.range)
                .value_or(std::numeric_limits<double>::quiet_NaN());
  }

  void optional_quantity(const FieldInfo& f, std::optional<double>& value) override {
    if (skip(f)) return;
    value = map().optional_quantity(std::string(f.key), f.quantity, f.unit, f.range);
  }

  void quantity_list(const FieldInfo& f, std::vector<double>& values,
                     std::optional<std::vector<double>> fallback) override {
    if (skip(f)) return;
    Map& m = map();
    const auto v = m.optional_number_list(std::string(f.key), f.quantity, f.unit, f.range);
    if (v) {
      values = *v;
    } else if (fallback) {
      if (!m.has(std::string(f.key))) values = *fallback;
    } else if (!m.has(std::string(f.key))) {
      m.report(std::string(f.key),
               "missing; expected a list of " + std::string(quantity_name(f.quantity)) + "s");
    }
  }

  void integer(const FieldInfo& f, int& value, int min, int max,
               std::optional<int> fallback) override {
    if (skip(f)) return;
    Map& m = map();
    if (!m.has(std::string(f.key)) && fallback) {
      m.mark_known(std::string(f.key));
      value = *fallback;
      return;
    }
    value = m.integer(std::string(f.key), min, max);
  }

  void text(const FieldInfo& f, std::string& value, std::optional<std::string> fallback) override {
    if (skip(f)) return;
    Map& m = map();
    if (auto t = m.optional_text(std::string(f.key))) {
      value = *t;
    } else if (fallback) {
      value = *fallback;
    } else {
      value = m.text(std::string(f.key));
    }
  }

  void file_path(const FieldInfo& f, std::string& value, bool required) override {
    if (skip(f)) return;
    Map& m = map();
    const auto t = m.optional_text(std::string(f.key));
    if (!t) {
      if (required) m.text(std::string(f.key));  // records "missing"
      value.clear();
      return;
    }
    if (t->empty()) {
      m.report(std::string(f.key), "expected a file name, got an empty text");
      return;
    }
    fs::path p(*t);
    const std::string path = m.child_path(std::string(f.key));
    if (p.is_relative()) p = reader_.overridden(path) ? fs::current_path() / p : base_dir_ / p;
    value = fs::weakly_canonical(p).string();
  }

  void flag(const FieldInfo& f, bool& value, std::optional<bool> fallback) override {
    if (skip(f)) return;
    int index = value ? 1 : 0;
    const std::vector<WordInfo> words{{"false", ""}, {"true", ""}};
    std::optional<int> fb;
    if (fallback) fb = *fallback ? 1 : 0;
    word(f, index, words, fb);
    if (index >= 0) value = index == 1;
  }

  void word(const FieldInfo& f, int& index, const std::vector<WordInfo>& words,
            std::optional<int> fallback) override {
    if (skip(f)) return;
    std::vector<std::string> w;
    for (const WordInfo& x : words) w.emplace_back(x.word);
    index = map().choice(std::string(f.key), w, fallback);
  }

  void quantity_or_word(const FieldInfo& f, double& value, int& word_index,
                        const std::vector<WordInfo>& words,
                        std::optional<std::pair<double, int>> fallback) override {
    if (skip(f)) return;
    Map& m = map();
    const std::string key(f.key);
    const auto t = m.optional_text(key);
    if (!t) {
      if (fallback) {
        value = fallback->first;
        word_index = fallback->second;
      } else {
        m.report(key,
                 "missing; expected " + expected_quantity(f) + " or one of " + words_text(words));
      }
      return;
    }
    for (std::size_t i = 0; i < words.size(); ++i) {
      if (*t == words[i].word) {
        word_index = static_cast<int>(i);
        value = std::numeric_limits<double>::quiet_NaN();
        return;
      }
    }
    word_index = -1;
    try {
      value = parse_quantity(*t, f.quantity, f.unit);
    } catch (const InputError&) {
      m.report(key, "expected " + expected_quantity(f) + " or one of " + words_text(words) +
                        ", got '" + *t + "'");
      value = std::numeric_limits<double>::quiet_NaN();
      return;
    }
    if (!f.range.contains(value)) {
      m.report(key, "expected " + expected_quantity(f) + ", got '" + *t + "'");
      value = std::numeric_limits<double>::quiet_NaN();
    }
  }

  void section(const FieldInfo& f, Presence presence, bool& present,
               const std::function<void()>& body) override {
    if (skip(f)) return;
    Map& m = map();
    const std::string key(f.key);
    std::optional<Map> sub = m.optional_map(key);
    present = sub.has_value();
    if (!sub) {
      if (presence == Presence::required) {
        m.map(key);  // records "missing"
        return;
      }
      if (presence == Presence::optional) return;
      sub = Map(reader_, YAML::Node(YAML::NodeType::Map), m.child_path(key));
    }
    frames_.push_back({*sub, YAML::Node(), {}});
    body();
    close(frames_.back());
    frames_.pop_back();
  }

  void when(bool active, std::string_view condition, const std::function<void()>& body) override {
    if (active || inactive_ > 0) {
      body();
      return;
    }
    ++inactive_;
    condition_ = std::string(condition);
    body();
    --inactive_;
  }

  void list(const FieldInfo& f, std::size_t /*size*/,
            const std::function<void(std::size_t)>& resize,
            const std::function<void(std::size_t)>& item) override {
    if (skip(f)) return;
    Map& m = map();
    const std::string key(f.key);
    m.mark_known(key);
    const YAML::Node n = m.node(key);
    if (!n.IsDefined() || n.IsNull()) return;
    if (!n.IsSequence()) {
      m.report(key, "expected a list, got " + describe_node(n));
      return;
    }
    resize(n.size());
    // `m` lives in frames_, which the items' frames reallocate: nothing of it after this.
    const std::string list_path = m.child_path(key);
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string path = list_path + "[" + std::to_string(i) + "]";
      const YAML::Node item_node = n[i];
      if (!item_node.IsMap()) {
        reader_.error(item_node, path,
                      "expected a mapping of keys, got " + describe_node(item_node));
        continue;
      }
      frames_.push_back({Map(reader_, item_node, path), YAML::Node(), {}});
      item(i);
      close(frames_.back());
      frames_.pop_back();
    }
  }

  void keyed(const FieldInfo& f, std::vector<std::string>& keys,
             const std::function<void(std::size_t)>& resize,
             const std::function<void(std::size_t)>& item) override {
    if (skip(f)) return;
    Map& m = map();
    const std::string key(f.key);
    std::optional<Map> sub = m.optional_map(key);
    if (!sub) return;
    keys = sub->keys();
    resize(keys.size());
    for (std::size_t i = 0; i < keys.size(); ++i) {
      sub->mark_known(keys[i]);
      const YAML::Node value = sub->node(keys[i]);
      const std::string path = sub->child_path(keys[i]);
      Map item_map = value.IsMap() ? Map(reader_, value, path)
                                   : Map(reader_, YAML::Node(YAML::NodeType::Map), path);
      frames_.push_back({item_map, value, {}});
      item(i);
      if (value.IsMap()) close(frames_.back());
      frames_.pop_back();
    }
    sub->finish();
  }

  void keyed_text(std::string& value) override {
    const YAML::Node& n = frames_.back().value;
    if (!n.IsScalar()) {
      reader_.error(n, frames_.back().map.path(), "expected a value, got " + describe_node(n));
      return;
    }
    value = n.Scalar();
  }

  void require(bool ok, std::string_view key, const std::string& message) override {
    if (ok || inactive_ > 0) return;
    map().report(std::string(key), message);
  }

 private:
  using Map = YamlReader::Map;
  struct Frame {
    Map map;
    YAML::Node value;                             // the scalar of a keyed item
    std::map<std::string, std::string> inactive;  // keys of inactive `when`s, their conditions
  };
  Map& map() { return frames_.back().map; }

  // A key of an inactive `when` that the file gives (and no active branch read) is an error
  // naming the condition; the rest as Map::finish says.
  void close(Frame& frame) {
    for (const auto& [key, condition] : frame.inactive) {
      if (frame.map.is_known(key)) continue;
      frame.map.mark_known(key);
      if (frame.map.node(key).IsDefined()) frame.map.report(key, "is only used when " + condition);
    }
    frame.map.finish();
  }

  // Inside an inactive `when` the key is only noted (see close()).
  bool skip(const FieldInfo& f) {
    if (inactive_ == 0) return false;
    auto [it, added] = frames_.back().inactive.emplace(std::string(f.key), condition_);
    if (!added && it->second.find(condition_) == std::string::npos)
      it->second += " or " + condition_;
    return true;
  }

  YamlReader& reader_;
  fs::path base_dir_;
  std::vector<Frame> frames_;
  int inactive_ = 0;
  std::string condition_;
};

// ----------------------------------------------------------------------------------------
// Writing

class SchemaWriter final : public ConfigVisitor {
 public:
  SchemaWriter(YAML::Emitter& out, NumberStyle style) : out_(out), style_(style) {}
  Mode mode() const override { return Mode::write; }

  void quantity(const FieldInfo& f, double& value, std::optional<double>) override {
    key(f);
    out_ << with_unit(value, f.quantity);
  }
  void computed_quantity(const FieldInfo& f, double& value, std::string_view) override {
    if (std::isnan(value)) return;
    key(f);
    out_ << with_unit(value, f.quantity);
  }
  void optional_quantity(const FieldInfo& f, std::optional<double>& value) override {
    if (!value) return;
    key(f);
    out_ << with_unit(*value, f.quantity);
  }
  void quantity_list(const FieldInfo& f, std::vector<double>& values,
                     std::optional<std::vector<double>>) override {
    key(f);
    out_ << YAML::Flow << YAML::BeginSeq;
    for (double v : values) out_ << with_unit(v, f.quantity);
    out_ << YAML::EndSeq;
  }
  void integer(const FieldInfo& f, int& value, int, int, std::optional<int>) override {
    key(f);
    out_ << value;
  }
  void text(const FieldInfo& f, std::string& value, std::optional<std::string>) override {
    key(f);
    out_ << YAML::DoubleQuoted << value;
  }
  void file_path(const FieldInfo& f, std::string& value, bool) override {
    if (value.empty()) return;
    key(f);
    out_ << YAML::DoubleQuoted << value;
  }
  void flag(const FieldInfo& f, bool& value, std::optional<bool>) override {
    key(f);
    out_ << (value ? "true" : "false");
  }
  void word(const FieldInfo& f, int& index, const std::vector<WordInfo>& words,
            std::optional<int>) override {
    if (index < 0) return;
    key(f);
    out_ << std::string(words[static_cast<std::size_t>(index)].word);
  }
  void quantity_or_word(const FieldInfo& f, double& value, int& word_index,
                        const std::vector<WordInfo>& words,
                        std::optional<std::pair<double, int>>) override {
    key(f);
    if (word_index >= 0) {
      out_ << std::string(words[static_cast<std::size_t>(word_index)].word);
    } else {
      out_ << with_unit(value, f.quantity);
    }
  }
  void section(const FieldInfo& f, Presence presence, bool& present,
               const std::function<void()>& body) override {
    if (presence == Presence::optional && !present) return;
    key(f);
    out_ << YAML::BeginMap;
    body();
    out_ << YAML::EndMap;
  }
  void when(bool active, std::string_view, const std::function<void()>& body) override {
    if (active) body();
  }
  void list(const FieldInfo& f, std::size_t size, const std::function<void(std::size_t)>&,
            const std::function<void(std::size_t)>& item) override {
    if (size == 0) return;
    key(f);
    out_ << YAML::BeginSeq;
    for (std::size_t i = 0; i < size; ++i) {
      out_ << YAML::BeginMap;
      item(i);
      out_ << YAML::EndMap;
    }
    out_ << YAML::EndSeq;
  }
  void keyed(const FieldInfo& f, std::vector<std::string>& keys,
             const std::function<void(std::size_t)>&,
             const std::function<void(std::size_t)>& item) override {
    if (keys.empty()) return;
    key(f);
    out_ << YAML::BeginMap;
    for (std::size_t i = 0; i < keys.size(); ++i) {
      out_ << YAML::Key << keys[i] << YAML::Value;
      pending_map_ = true;
      item(i);
      if (pending_map_) {
        out_ << YAML::BeginMap;  // an empty item
        pending_map_ = false;
        out_ << YAML::EndMap;
      } else if (opened_map_) {
        out_ << YAML::EndMap;
      }
      opened_map_ = false;
    }
    out_ << YAML::EndMap;
  }
  void keyed_text(std::string& value) override {
    pending_map_ = false;
    out_ << YAML::DoubleQuoted << value;
  }
  void require(bool, std::string_view, const std::string&) override {}

  std::string with_unit(double value, Quantity q) const {
    if (style_ == NumberStyle::readable) {
      // %.15g of a finite double reads back within 5e-16 relative, so that sums of lengths
      // (a fin flush with the aft end) stay within the checks' 1e-12 m, while the decimals a
      // design was typed in show as typed (0.1524, where the parse's sums give
      // 0.15239999999999998).
      if (q == Quantity::angle) return format_fixed("%.15g", rad_to_deg(value)) + " deg";
      const std::string_view unit = si_unit(q);
      const std::string n = format_fixed("%.15g", value);
      return unit.empty() ? n : n + " " + std::string(unit);
    }
    const std::string_view unit = si_unit(q);
    return unit.empty() ? format_number(value) : format_number(value) + " " + std::string(unit);
  }

 private:
  void key(const FieldInfo& f) {
    if (pending_map_) {  // the first key of a keyed item's mapping
      out_ << YAML::BeginMap;
      pending_map_ = false;
      opened_map_ = true;
    }
    out_ << YAML::Key << std::string(f.key) << YAML::Value;
  }

  YAML::Emitter& out_;
  NumberStyle style_;
  bool pending_map_ = false;
  bool opened_map_ = false;
};

// ----------------------------------------------------------------------------------------
// Documentation

class SchemaDocumenter final : public ConfigVisitor {
 public:
  Mode mode() const override { return Mode::document; }

  void quantity(const FieldInfo& f, double&, std::optional<double> fallback) override {
    row(f, type_of(f), fallback ? shown(*fallback, f) : "required", bounds(f));
  }
  void computed_quantity(const FieldInfo& f, double&, std::string_view default_text) override {
    row(f, type_of(f), std::string(default_text), bounds(f));
  }
  void optional_quantity(const FieldInfo& f, std::optional<double>&) override {
    row(f, type_of(f), "absent", bounds(f));
  }
  void quantity_list(const FieldInfo& f, std::vector<double>&,
                     std::optional<std::vector<double>> fallback) override {
    std::string def = "required";
    if (fallback && fallback->empty()) {
      def = "computed (see meaning)";
    } else if (fallback) {
      def = "[";
      for (std::size_t i = 0; i < fallback->size(); ++i) {
        def += (i ? ", " : "") + shown((*fallback)[i], f, false);
      }
      def += "]";
    }
    row(f, "list of " + type_of(f), def, bounds(f));
  }
  void integer(const FieldInfo& f, int&, int min, int max, std::optional<int> fallback) override {
    row(f, "integer", fallback ? std::to_string(*fallback) : "required",
        std::to_string(min) + " to " + std::to_string(max));
  }
  void text(const FieldInfo& f, std::string&, std::optional<std::string> fallback) override {
    row(f, "text", fallback ? (fallback->empty() ? "empty" : "`" + *fallback + "`") : "required",
        "");
  }
  void file_path(const FieldInfo& f, std::string&, bool required) override {
    row(f, "file", required ? "required" : "absent", "relative to the design file");
  }
  void flag(const FieldInfo& f, bool&, std::optional<bool> fallback) override {
    row(f, "true or false", fallback ? (*fallback ? "`true`" : "`false`") : "required", "");
  }
  void word(const FieldInfo& f, int&, const std::vector<WordInfo>& words,
            std::optional<int> fallback) override {
    row(f, "word",
        fallback ? "`" + std::string(words[static_cast<std::size_t>(*fallback)].word) + "`"
                 : "required",
        word_list(words));
  }
  void quantity_or_word(const FieldInfo& f, double&, int&, const std::vector<WordInfo>& words,
                        std::optional<std::pair<double, int>> fallback) override {
    std::string def = "required";
    if (fallback) {
      def = fallback->second >= 0
                ? "`" + std::string(words[static_cast<std::size_t>(fallback->second)].word) + "`"
                : shown(fallback->first, f);
    }
    row(f, type_of(f) + " or word", def, join(bounds(f), word_list(words)));
  }
  void section(const FieldInfo& f, Presence presence, bool&,
               const std::function<void()>& body) override {
    const std::string path = join_path(prefix(), f.key);
    std::string title = "`" + path + "`";
    if (presence == Presence::optional) title += " (optional)";
    if (presence == Presence::defaulted) title += " (optional, every key has a default)";
    if (!conditions_.empty()) title += " — only when " + conditions_.back();
    sections_.push_back({title, std::string(f.help), {}});
    const std::size_t me = sections_.size() - 1;
    order_.push_back(me);
    paths_.push_back(path);
    const std::size_t saved = current_;
    current_ = me;
    body();
    current_ = saved;
    paths_.pop_back();
  }
  void when(bool, std::string_view condition, const std::function<void()>& body) override {
    conditions_.push_back(std::string(condition));
    body();
    conditions_.pop_back();
  }
  void list(const FieldInfo& f, std::size_t, const std::function<void(std::size_t)>& resize,
            const std::function<void(std::size_t)>& item) override {
    resize(1);
    bool present = true;
    FieldInfo g = f;
    const std::string key = std::string(f.key) + "[i]";
    g.key = key;
    section(g, Presence::optional, present, [&] { item(0); });
  }
  void keyed(const FieldInfo& f, std::vector<std::string>& keys,
             const std::function<void(std::size_t)>& resize,
             const std::function<void(std::size_t)>& item) override {
    keys.assign(1, "<key>");
    resize(1);
    bool present = true;
    FieldInfo g = f;
    const std::string key = std::string(f.key) + ".<key>";
    g.key = key;
    section(g, Presence::optional, present, [&] { item(0); });
  }
  void keyed_text(std::string&) override {}
  void require(bool, std::string_view, const std::string&) override {}

  std::string markdown(const std::string& title, const std::string& intro) const {
    std::ostringstream s;
    s << "# " << title << "\n\n" << intro << "\n";
    for (std::size_t i : order_) {
      const Section& sec = sections_[i];
      if (sec.rows.empty()) continue;
      s << "\n## " << sec.title << "\n\n";
      if (!sec.help.empty()) s << sec.help << "\n\n";
      s << "| key | type | default | allowed | meaning |\n|---|---|---|---|---|\n";
      for (const std::string& r : sec.rows) s << r << "\n";
    }
    return s.str();
  }

 private:
  struct Section {
    std::string title, help;
    std::vector<std::string> rows;
  };
  std::string prefix() const { return paths_.empty() ? "" : paths_.back(); }
  static std::string join(const std::string& a, const std::string& b) {
    if (a.empty()) return b;
    if (b.empty()) return a;
    return a + "; " + b;
  }
  static std::string type_of(const FieldInfo& f) {
    std::string t(quantity_name(f.quantity));
    if (!f.unit.empty()) t += " [" + std::string(f.unit) + "]";
    return t;
  }
  static std::string shown(double v, const FieldInfo& f, bool with_unit = true) {
    const double factor = f.unit.empty() ? 1.0 : unit_factor(f.unit, f.quantity);
    std::string s = format_number(v / factor);
    if (with_unit && !f.unit.empty()) s += " " + std::string(f.unit);
    return "`" + s + "`";
  }
  static std::string bounds(const FieldInfo& f) {
    const double factor = f.unit.empty() ? 1.0 : unit_factor(f.unit, f.quantity);
    return f.range.describe(factor, f.unit);
  }
  static std::string word_list(const std::vector<WordInfo>& words) {
    std::string s;
    for (const WordInfo& w : words) {
      if (!s.empty()) s += ", ";
      s += "`" + std::string(w.word) + "`";
      if (!w.help.empty()) s += " (" + std::string(w.help) + ")";
    }
    return s;
  }
  static std::string escape(std::string s) {
    std::string out;
    for (char c : s) {
      if (c == '|')
        out += "\\|";
      else if (c == '\n')
        out += ' ';
      else
        out += c;
    }
    return out;
  }
  void row(const FieldInfo& f, const std::string& type, const std::string& def,
           const std::string& allowed) {
    std::string help(f.help);
    if (!conditions_.empty()) help += " (only when " + conditions_.back() + ")";
    if (f.sampleable) help += " (Monte Carlo may vary it)";
    const std::string r = "| `" + std::string(f.key) + "` | " + escape(type) + " | " + escape(def) +
                          " | " + escape(allowed) + " | " + escape(help) + " |";
    if (sections_.empty()) {
      sections_.push_back({"top level", "", {}});
      order_.insert(order_.begin(), 0);
    }
    sections_[current_].rows.push_back(r);
  }

  std::vector<Section> sections_;
  std::vector<std::size_t> order_;
  std::vector<std::string> paths_;
  std::vector<std::string> conditions_;
  std::size_t current_ = 0;
};

// ----------------------------------------------------------------------------------------
// Finding numbers by path

class SchemaFinder final : public ConfigVisitor {
 public:
  Mode mode() const override { return Mode::find; }
  std::vector<SchemaField> fields;
  std::vector<SchemaPath> all_paths;

  void quantity(const FieldInfo& f, double& value, std::optional<double>) override {
    fields.push_back({path(f), f, &value, nullptr, active_ == 0});
    all_paths.push_back({path(f), active_ == 0});
  }
  void computed_quantity(const FieldInfo& f, double& value, std::string_view) override {
    fields.push_back({path(f), f, &value, nullptr, active_ == 0});
    all_paths.push_back({path(f), active_ == 0});
  }
  void optional_quantity(const FieldInfo& f, std::optional<double>& value) override {
    fields.push_back({path(f), f, nullptr, &value, active_ == 0});
    if (value) all_paths.push_back({path(f), active_ == 0});
  }
  void quantity_list(const FieldInfo& f, std::vector<double>&,
                     std::optional<std::vector<double>>) override {
    all_paths.push_back({path(f), active_ == 0});
  }
  void integer(const FieldInfo& f, int&, int, int, std::optional<int>) override {
    all_paths.push_back({path(f), active_ == 0});
  }
  void text(const FieldInfo& f, std::string&, std::optional<std::string>) override {
    all_paths.push_back({path(f), active_ == 0});
  }
  void file_path(const FieldInfo& f, std::string& value, bool) override {
    if (!value.empty()) all_paths.push_back({path(f), active_ == 0});
  }
  void flag(const FieldInfo& f, bool&, std::optional<bool>) override {
    all_paths.push_back({path(f), active_ == 0});
  }
  void word(const FieldInfo& f, int&, const std::vector<WordInfo>&, std::optional<int>) override {
    all_paths.push_back({path(f), active_ == 0});
  }
  void quantity_or_word(const FieldInfo& f, double& value, int& word_index,
                        const std::vector<WordInfo>&,
                        std::optional<std::pair<double, int>>) override {
    // Its number is in use while it holds one (not a word such as 'build-up' or 'aft').
    fields.push_back({path(f), f, &value, nullptr, active_ == 0 && word_index < 0});
    all_paths.push_back({path(f), active_ == 0});
  }
  void section(const FieldInfo& f, Presence presence, bool& present,
               const std::function<void()>& body) override {
    if (presence == Presence::optional && !present) return;
    prefix_.push_back(path(f));
    body();
    prefix_.pop_back();
  }
  void when(bool active, std::string_view, const std::function<void()>& body) override {
    if (!active) ++active_;
    body();
    if (!active) --active_;
  }
  void list(const FieldInfo& f, std::size_t size, const std::function<void(std::size_t)>&,
            const std::function<void(std::size_t)>& item) override {
    for (std::size_t i = 0; i < size; ++i) {
      prefix_.push_back(path(f) + "[" + std::to_string(i) + "]");
      item(i);
      prefix_.pop_back();
    }
  }
  void keyed(const FieldInfo&, std::vector<std::string>&, const std::function<void(std::size_t)>&,
             const std::function<void(std::size_t)>&) override {}
  void keyed_text(std::string&) override {}
  void require(bool, std::string_view, const std::string&) override {}

 private:
  std::string path(const FieldInfo& f) const {
    return join_path(prefix_.empty() ? "" : prefix_.back(), f.key);
  }
  std::vector<std::string> prefix_;
  int active_ = 0;
};

}  // namespace

void read_with_schema(YamlReader& reader, const YAML::Node& root, const fs::path& base_dir,
                      const Describe& describe) {
  SchemaReader r(reader, root, base_dir);
  describe(r);
  r.finish();
}

std::string write_with_schema(const Describe& describe, const std::string& header_comment,
                              NumberStyle style) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  if (!header_comment.empty()) out << YAML::Comment(header_comment);
  out << YAML::BeginMap;
  SchemaWriter w(out, style);
  describe(w);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

std::string document_schema(const Describe& describe, const std::string& title,
                            const std::string& introduction) {
  SchemaDocumenter d;
  describe(d);
  return d.markdown(title, introduction);
}

std::vector<SchemaField> schema_numbers(const Describe& describe) {
  SchemaFinder f;
  describe(f);
  return f.fields;
}

std::vector<SchemaPath> schema_paths(const Describe& describe) {
  SchemaFinder f;
  describe(f);
  return f.all_paths;
}

}  // namespace caliber
