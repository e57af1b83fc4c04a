#include "scene_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>

#include "errors.hpp"

namespace boilcht {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

namespace {

std::string parent_of(const std::string& path) {
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? std::string() : path.substr(0, dot);
}

std::string leaf_of(const std::string& path) {
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? path : path.substr(dot + 1);
}

// "layers[2]" -> ("layers", 2); "layers" -> ("layers", -1). An index too large for a long is no
// element of any scene: it maps to the largest long, which every array lookup then rejects.
std::pair<std::string, long> split_index(const std::string& segment) {
  const auto open = segment.find('[');
  if (open == std::string::npos || segment.back() != ']') return {segment, -1};
  const std::string digits = segment.substr(open + 1, segment.size() - open - 2);
  if (digits.empty() || !std::all_of(digits.begin(), digits.end(), ::isdigit)) return {segment, -1};
  long index = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), index);
  if (ec != std::errc() || end != digits.data() + digits.size()) index = std::numeric_limits<long>::max();
  return {segment.substr(0, open), index};
}

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream in(path);
  std::string part;
  while (std::getline(in, part, '.')) parts.push_back(part);
  return parts;
}

bool bare_word(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
           return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
         }) && !std::isdigit(static_cast<unsigned char>(s[0])) && s != "true" && s != "false" &&
         s != "inf" && s != "nan";
}

std::string describe(const toml::node& n) {
  std::ostringstream out;
  if (n.is_string()) {
    out << '"' << shortened(n.as_string()->get()) << '"';
  } else if (n.is_table()) {
    out << "a table";
  } else if (n.is_array()) {
    out << "an array";
  } else {
    n.visit([&out](auto&& v) { out << v; });
  }
  return out.str();
}

}  // namespace

std::string shortened(const std::string& text) {
  constexpr std::size_t shown = 80;
  if (text.size() <= shown) return text;
  return fmt::format("{}... ({} characters)", text.substr(0, shown), text.size());
}

SceneReader::SceneReader(const std::filesystem::path& file, const std::vector<std::string>& overrides)
    : file_(file) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (!std::filesystem::exists(status)) {
    throw InputError(fmt::format("{}: scene file not found", shortened(file.string())));
  }
  if (std::filesystem::is_directory(status)) {
    throw InputError(fmt::format("{}: is a directory, not a scene file", shortened(file.string())));
  }
  if (!std::filesystem::is_regular_file(status)) {
    throw InputError(fmt::format("{}: is not a regular file (a device or a pipe?), not a scene file",
                                 shortened(file.string())));
  }
  try {
    doc_ = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("{}:{}:{}: TOML syntax error: {}", file.string(), e.source().begin.line,
                                 e.source().begin.column, e.description()));
  }
  for (const auto& assignment : overrides) apply_override(assignment);
}

void SceneReader::apply_override(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError(fmt::format("--set {}: expected KEY=VALUE, e.g. --set heater.power.period_s=2e-3",
                                 shortened(assignment)));
  }
  const std::string key = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  toml::table holder;
  try {
    holder = toml::parse("value = " + text);
  } catch (const toml::parse_error& e) {
    // Shells eat quotes: accept a bare word as the string it obviously is.
    if (!bare_word(text)) {
      throw InputError(fmt::format("--set {}: the value '{}' is not valid TOML ({})", shortened(key),
                                   shortened(text), e.description()));
    }
    holder = toml::table{{"value", text}};
  }
  const std::vector<std::string> parts = split_path(key);
  if (std::any_of(parts.begin(), parts.end(), [](const std::string& p) { return p.empty(); })) {
    throw InputError(fmt::format("--set {}: malformed key", shortened(key)));
  }
  toml::table* table = &doc_;
  for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
    const auto [name, index] = split_index(parts[k]);
    toml::node* child = table->get(name);
    if (index >= 0) {
      auto* array = child ? child->as_array() : nullptr;
      if (!array || index >= static_cast<long>(array->size()) || !(*array)[index].is_table()) {
        throw InputError(fmt::format("--set {}: the scene has no table {}", shortened(key), shortened(parts[k])));
      }
      table = (*array)[index].as_table();
    } else if (child) {
      if (!child->is_table()) {
        throw InputError(fmt::format("--set {}: {} is not a table", shortened(key), shortened(name)));
      }
      table = child->as_table();
    } else {
      table = table->insert(name, toml::table{}).first->second.as_table();
    }
  }
  const auto [leaf, leaf_index] = split_index(parts.back());
  if (leaf_index >= 0) {
    throw InputError(fmt::format("--set {}: cannot replace a whole array element", shortened(key)));
  }
  table->insert_or_assign(leaf, *holder.get("value"));
  overridden_.push_back(key);
}

SceneTable SceneReader::root() { return SceneTable(*this, &doc_, "", &resolved_); }

void SceneReader::fail(const std::string& key, const toml::node* node, const std::string& reason) const {
  std::string where = file_.string();
  if (node && node->source().begin.line > 0) {
    where += fmt::format(":{}", node->source().begin.line);
  } else if (node) {
    where += " (--set)";
  }
  throw InputError(fmt::format("{}: {}: {}", where, shortened(key), reason));
}

bool SceneReader::is_known(const std::string& key) const {
  return std::find(used_.begin(), used_.end(), key) != used_.end() ||
         std::find(known_.begin(), known_.end(), key) != known_.end();
}

void SceneReader::collect_unknown(const toml::table& table, const std::string& prefix,
                                  std::vector<std::pair<std::string, const toml::node*>>& out) const {
  for (const auto& [k, v] : table) {
    const std::string path = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    const bool used = std::find(used_.begin(), used_.end(), path) != used_.end();
    if (v.is_table()) {
      if (!used) {
        out.emplace_back(path, &v);
      } else {
        collect_unknown(*v.as_table(), path, out);
      }
    } else if (v.is_array_of_tables() && used) {
      const auto& array = *v.as_array();
      for (std::size_t i = 0; i < array.size(); ++i) {
        collect_unknown(*array[i].as_table(), fmt::format("{}[{}]", path, i), out);
      }
    } else if (!used) {
      out.emplace_back(path, &v);
    }
  }
}

void SceneReader::reject_unknown_keys() const {
  std::vector<std::pair<std::string, const toml::node*>> unknown;
  collect_unknown(doc_, "", unknown);
  if (unknown.empty()) return;
  const auto& [path, node] = unknown.front();
  // Suggest the closest key that the readers asked for in the same table.
  const std::string parent = parent_of(path);
  const std::string leaf = leaf_of(path);
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, leaf.size() / 3) + 1;
  for (const auto& asked : used_) {
    if (leaf.size() > 200) break;  // no key is that long: nothing to suggest (and no quadratic cost)
    if (parent_of(asked) != parent) continue;
    const std::size_t d = edit_distance(leaf, leaf_of(asked));
    if (d < best_distance) {
      best_distance = d;
      best = leaf_of(asked);
    }
  }
  std::string reason = "unknown key (or not used by this scene's physics)";
  if (!best.empty()) reason += fmt::format("; did you mean {}?", best);
  fail(path, node, reason);
}

// ---------------------------------------------------------------------------------------------

SceneTable::SceneTable(SceneReader& reader, const toml::table* table, std::string path, toml::table* resolved,
                       const toml::table* parent)
    : reader_(&reader), table_(table), path_(std::move(path)), resolved_(resolved), parent_(parent) {}

std::string SceneTable::key_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

const toml::node* SceneTable::node(const std::string& key) const {
  reader_->mark_used(key_path(key));
  return table_ ? table_->get(key) : nullptr;
}

void SceneTable::expect(const std::vector<std::string>& keys) const {
  for (const auto& key : keys) reader_->mark_known(key_path(key));
}

void SceneTable::set_resolved(const std::string& key, const std::string& value) const {
  resolved_->insert_or_assign(key, value);
}

void SceneTable::fail(const std::string& key, const std::string& reason) const {
  reader_->fail(key_path(key), table_ ? table_->get(key) : nullptr, reason);
}

void SceneTable::check_range(const std::string& key, const toml::node* n, double v, Range range) const {
  if (!std::isfinite(v)) reader_->fail(key_path(key), n, fmt::format("must be finite (got {})", v));
  if (range.min && (range.min_exclusive ? !(v > *range.min) : !(v >= *range.min))) {
    reader_->fail(key_path(key), n,
                  fmt::format("must be {} {} (got {})", range.min_exclusive ? ">" : ">=", *range.min, v));
  }
  if (range.max && (range.max_exclusive ? !(v < *range.max) : !(v <= *range.max))) {
    reader_->fail(key_path(key), n,
                  fmt::format("must be {} {} (got {})", range.max_exclusive ? "<" : "<=", *range.max, v));
  }
}

double SceneTable::checked_real(const std::string& key, const toml::node& n, Range range) const {
  double v = 0.0;
  if (auto f = n.value_exact<double>()) {
    v = *f;
  } else if (auto i = n.value_exact<int64_t>()) {
    v = static_cast<double>(*i);
  } else {
    reader_->fail(key_path(key), &n, fmt::format("must be a number (got {})", describe(n)));
  }
  check_range(key, &n, v, range);
  return v;
}

void SceneTable::fail_missing(const std::string& key) const {
  // A missing required key is most often a typo of it: point at the typo, on its line.
  // A near-spelled key that is itself a key of this table (read already, or declared by the
  // reader with expect()) is no typo: x_min_m next to a missing x_max_m.
  if (table_) {
    for (const auto& [k, v] : *table_) {
      const std::string candidate(k.str());
      if (reader_->is_known(key_path(candidate))) continue;
      if (candidate != key && edit_distance(candidate, key) <= std::max<std::size_t>(2, key.size() / 4)) {
        reader_->fail(key_path(candidate), &v, fmt::format("unknown key; did you mean {}?", key));
      }
    }
  }
  // The whole table is absent: most often its name is misspelt ([fluid.domian]).
  if (!table_ && parent_) {
    const std::string name = leaf_of(path_);
    for (const auto& [k, v] : *parent_) {
      const std::string candidate(k.str());
      if (v.is_table() && candidate != name && edit_distance(candidate, name) <= std::max<std::size_t>(2, name.size() / 4)) {
        const std::string at = parent_of(path_).empty() ? candidate : parent_of(path_) + "." + candidate;
        reader_->fail(at, &v, fmt::format("unknown table; did you mean [{}]?", path_));
      }
    }
  }
  reader_->fail(key_path(key), nullptr, "required key is missing");
}

double SceneTable::real(const std::string& key, Range range) const {
  const toml::node* n = node(key);
  if (!n) fail_missing(key);
  const double v = checked_real(key, *n, range);
  resolved_->insert_or_assign(key, v);
  return v;
}

double SceneTable::real(const std::string& key, double fallback, Range range) const {
  const toml::node* n = node(key);
  const double v = n ? checked_real(key, *n, range) : fallback;
  resolved_->insert_or_assign(key, v);
  return v;
}

std::optional<double> SceneTable::optional_real(const std::string& key, Range range) const {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  const double v = checked_real(key, *n, range);
  resolved_->insert_or_assign(key, v);
  return v;
}

std::optional<std::vector<double>> SceneTable::optional_reals(const std::string& key, Range range) const {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  const toml::array* a = n->as_array();
  if (!a || a->empty()) reader_->fail(key_path(key), n, fmt::format("must be a non-empty array of numbers (got {})", describe(*n)));
  std::vector<double> v;
  toml::array resolved;
  for (const toml::node& e : *a) {
    v.push_back(checked_real(key, e, range));
    resolved.push_back(v.back());
  }
  resolved_->insert_or_assign(key, std::move(resolved));
  return v;
}

long SceneTable::integer(const std::string& key, Range range) const {
  const toml::node* n = node(key);
  if (!n) fail_missing(key);
  return integer(key, 0, range);
}

long SceneTable::integer(const std::string& key, long fallback, Range range) const {
  const toml::node* n = node(key);
  long v = fallback;
  if (n) {
    auto i = n->value_exact<int64_t>();
    if (!i) reader_->fail(key_path(key), n, fmt::format("must be an integer (got {})", describe(*n)));
    v = static_cast<long>(*i);
  }
  check_range(key, n, static_cast<double>(v), range);
  resolved_->insert_or_assign(key, static_cast<int64_t>(v));
  return v;
}

bool SceneTable::boolean(const std::string& key, bool fallback) const {
  const toml::node* n = node(key);
  bool v = fallback;
  if (n) {
    auto b = n->value_exact<bool>();
    if (!b) reader_->fail(key_path(key), n, fmt::format("must be true or false (got {})", describe(*n)));
    v = *b;
  }
  resolved_->insert_or_assign(key, v);
  return v;
}

std::string SceneTable::text(const std::string& key, const std::vector<std::string>& choices) const {
  if (!node(key)) fail_missing(key);
  return text(key, std::string(), choices);
}

std::string SceneTable::text(const std::string& key, const std::string& fallback,
                             const std::vector<std::string>& choices) const {
  const toml::node* n = node(key);
  std::string v = fallback;
  if (n) {
    auto s = n->value_exact<std::string>();
    if (!s) reader_->fail(key_path(key), n, fmt::format("must be a string (got {})", describe(*n)));
    v = *s;
  }
  if (!choices.empty() && std::find(choices.begin(), choices.end(), v) == choices.end()) {
    std::string list;
    for (const auto& c : choices) list += (list.empty() ? "\"" : ", \"") + c + "\"";
    std::string reason = fmt::format("unknown choice \"{}\"; expected one of {}", shortened(v), list);
    std::string best;
    std::size_t best_d = 3;
    for (const auto& c : choices) {
      if (const auto d = edit_distance(v, c); d < best_d) {
        best_d = d;
        best = c;
      }
    }
    if (best.empty() && !v.empty()) {
      for (const auto& c : choices) {
        if (c.find(v) != std::string::npos) best = c;  // a shortened name ("implicit")
      }
    }
    if (!best.empty()) reason += fmt::format(" (did you mean \"{}\"?)", best);
    reader_->fail(key_path(key), n, reason);
  }
  resolved_->insert_or_assign(key, v);
  return v;
}

SceneTable SceneTable::table(const std::string& key) const {
  const toml::node* n = node(key);
  if (n && !n->is_table()) reader_->fail(key_path(key), n, "must be a table");
  toml::table* child_resolved = resolved_->get(key) ? resolved_->get(key)->as_table()
                                                    : resolved_->insert(key, toml::table{}).first->second.as_table();
  return SceneTable(*reader_, n ? n->as_table() : nullptr, key_path(key), child_resolved, table_);
}

std::vector<SceneTable> SceneTable::array_of_tables(const std::string& key) const {
  const toml::node* n = node(key);
  std::vector<SceneTable> out;
  if (!n) return out;
  if (!n->is_array_of_tables()) {
    reader_->fail(key_path(key), n, fmt::format("must be an array of tables ([[{}]])", key_path(key)));
  }
  toml::array* resolved_array = resolved_->insert_or_assign(key, toml::array{}).first->second.as_array();
  const auto& array = *n->as_array();
  for (std::size_t i = 0; i < array.size(); ++i) {
    resolved_array->push_back(toml::table{});
    const std::string p = fmt::format("{}[{}]", key_path(key), i);
    reader_->mark_used(p);
    out.emplace_back(*reader_, array[i].as_table(), p, resolved_array->back().as_table());
  }
  return out;
}

}  // namespace boilcht
