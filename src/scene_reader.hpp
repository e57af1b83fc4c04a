// Typed, checked access to one TOML scene. Every key is read through this class, which
//  - names the file, line and dotted key in every error (or "--set" for overrides),
//  - checks type and range, and rejects unknown keys with a "did you mean" suggestion,
//  - records every value actually used (defaults included) into the resolved scene.
#pragma once

#include <toml++/toml.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace boilcht {

struct Range {
  std::optional<double> min;       // inclusive unless min_exclusive
  std::optional<double> max;
  bool min_exclusive = false;
  bool max_exclusive = false;
  static Range positive() { return {0.0, std::nullopt, true, false}; }
  static Range non_negative() { return {0.0, std::nullopt, false, false}; }
  static Range at_least(double v) { return {v, std::nullopt, false, false}; }
  static Range between(double a, double b) { return {a, b, false, false}; }
};

class SceneTable;

class SceneReader {
 public:
  // Parses the file; applies "--set key=value" overrides (value in TOML syntax).
  SceneReader(const std::filesystem::path& file, const std::vector<std::string>& overrides);

  SceneTable root();
  const std::filesystem::path& file() const { return file_; }
  // Throws InputError naming the first key that no reader asked for.
  void reject_unknown_keys() const;
  // The resolved scene: every key used, with defaults filled in.
  const toml::table& resolved() const { return resolved_; }

  [[noreturn]] void fail(const std::string& key, const toml::node* node, const std::string& reason) const;
  void mark_used(const std::string& key) { used_.push_back(key); }
  // A key this scene's readers will ask for (without asking yet): never taken for a typo.
  void mark_known(const std::string& key) { known_.push_back(key); }
  bool is_known(const std::string& key) const;

 private:
  void apply_override(const std::string& assignment);
  void collect_unknown(const toml::table& table, const std::string& prefix,
                       std::vector<std::pair<std::string, const toml::node*>>& out) const;
  std::filesystem::path file_;
  toml::table doc_;
  toml::table resolved_;
  std::vector<std::string> used_;
  std::vector<std::string> known_;
  std::vector<std::string> overridden_;
};

// A view of one table of the scene, at a dotted path, e.g. "heater.power".
class SceneTable {
 public:
  SceneTable(SceneReader& reader, const toml::table* table, std::string path, toml::table* resolved,
             const toml::table* parent = nullptr);

  double real(const std::string& key, Range range) const;                        // required
  double real(const std::string& key, double fallback, Range range) const;      // optional
  // Optional with no default value: absent stays absent in the resolved scene too, so that the
  // resolved scene loads again (a default outside the key's range cannot be written back).
  std::optional<double> optional_real(const std::string& key, Range range) const;
  // Optional array of numbers, each in range (absent stays absent, as optional_real).
  std::optional<std::vector<double>> optional_reals(const std::string& key, Range range) const;
  long integer(const std::string& key, Range range) const;
  long integer(const std::string& key, long fallback, Range range) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::string text(const std::string& key, const std::vector<std::string>& choices) const;
  std::string text(const std::string& key, const std::string& fallback,
                   const std::vector<std::string>& choices) const;  // empty choices: any text
  // Declares the keys this table will be asked for, so that a missing one is not blamed on a
  // near-spelled sibling (x_min_m / x_max_m).
  void expect(const std::vector<std::string>& keys) const;
  // A scheme choice read by name: the names and their values are the library's, choices(E{})
  // (boilcht/fluid/schemes.hpp, found by argument-dependent lookup).
  template <class E>
  E choice(const std::string& key, E fallback) const {
    std::vector<std::string> names;
    for (const auto& c : choices(E{})) names.emplace_back(c.name);
    const std::string v = text(key, std::string(name_of(fallback)), names);
    for (const auto& c : choices(E{}))
      if (c.name == v) return c.value;
    return fallback;  // not reached: text() accepts only the names
  }
  // Records a value in the resolved scene in place of what was read (e.g. an absolute path).
  void set_resolved(const std::string& key, const std::string& value) const;
  SceneTable table(const std::string& key) const;  // missing table: an empty view
  std::vector<SceneTable> array_of_tables(const std::string& key) const;
  std::string key_path(const std::string& key) const;
  [[noreturn]] void fail(const std::string& key, const std::string& reason) const;
  SceneReader& reader() const { return *reader_; }

 private:
  const toml::node* node(const std::string& key) const;
  [[noreturn]] void fail_missing(const std::string& key) const;
  double checked_real(const std::string& key, const toml::node& n, Range range) const;
  void check_range(const std::string& key, const toml::node* n, double v, Range range) const;
  SceneReader* reader_;
  const toml::table* table_;
  std::string path_;
  toml::table* resolved_;
  const toml::table* parent_;  // the table holding this one (for a misspelt table's name)
};

// At most 80 characters of a user's text, for error messages (a 10 MB value is not echoed).
std::string shortened(const std::string& text);

// Levenshtein distance, for "did you mean" suggestions.
std::size_t edit_distance(const std::string& a, const std::string& b);

}  // namespace boilcht
