#pragma once
// Reading TOML tables with every key validated, shared by scene files and
// sweep files: messages name the file, the line (or the --set that gave the
// value), the key and what was expected; a key nobody read is unknown.

#include <toml++/toml.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "granmovie/render/rgb.hpp"
#include "granmovie/scene/scene_file.hpp"

namespace granmovie::scene {

// Where a node came from, as "file:line" (or the --set text for an override).
std::string where(const toml::source_region& region, const std::string& fallback);
// Throws SceneError("<where>: <key>: <message>").
[[noreturn]] void fail(const toml::source_region& region, const std::string& source, const std::string& key,
                       const std::string& message);
std::string format_number(double v);
std::string type_name(const toml::node& node);  // "a table", "a string", ...
// Text as a TOML basic string: quotes, backslashes and control characters escaped.
std::string toml_string(const std::string& text);
// A value as --set text: numbers in their shortest exact form (0.3, not
// 0.29999999999999999), strings quoted, arrays bracketed.
std::string toml_value_text(const toml::node& node);
// A TOML text parsed, or SceneError "SOURCE:LINE: what is wrong".
toml::table parse_toml(std::string_view text, const std::string& source);

// Reads one table, remembering which keys were used, so that finish() can
// reject any key the scene format does not know.
class TableReader {
 public:
  TableReader(const toml::table& table, std::string path, const std::string& source)
      : table_(table), path_(std::move(path)), source_(source) {}

  const std::string& source() const { return source_; }
  std::string key(std::string_view name) const { return path_.empty() ? std::string(name) : path_ + "." + std::string(name); }

  const toml::node* node(std::string_view name) {
    used_.insert(std::string(name));
    return table_.get(name);
  }

  [[noreturn]] void fail_at(const toml::node* n, std::string_view name, const std::string& message) const {
    fail(n ? n->source() : table_.source(), source_, key(name), message);
  }

  const toml::node& require(std::string_view name, const std::string& expected) {
    const toml::node* n = node(name);
    if (!n) fail_at(nullptr, name, "missing; expected " + expected);
    return *n;
  }

  // A real number with a check; integers are accepted.
  std::optional<double> number(std::string_view name, const std::string& expected,
                               const std::function<bool(double)>& ok = {}) {
    const toml::node* n = node(name);
    if (!n) return std::nullopt;
    return number_of(*n, name, expected, ok);
  }

  double number_of(const toml::node& n, std::string_view name, const std::string& expected,
                   const std::function<bool(double)>& ok) const {
    double v;
    if (auto f = n.as_floating_point()) v = f->get();
    else if (auto i = n.as_integer()) v = static_cast<double>(i->get());
    else fail_at(&n, name, "expected " + expected + ", got " + type_name(n));
    if (!std::isfinite(v) || (ok && !ok(v))) fail_at(&n, name, "expected " + expected + ", got " + format_number(v));
    return v;
  }

  double number_or(std::string_view name, double fallback, const std::string& expected,
                   const std::function<bool(double)>& ok = {}) {
    return number(name, expected, ok).value_or(fallback);
  }

  std::optional<std::int64_t> integer(std::string_view name, const std::string& expected,
                                      const std::function<bool(std::int64_t)>& ok = {}) {
    const toml::node* n = node(name);
    if (!n) return std::nullopt;
    auto i = n->as_integer();
    if (!i) fail_at(n, name, "expected " + expected + ", got " + type_name(*n));
    if (ok && !ok(i->get())) fail_at(n, name, "expected " + expected + ", got " + std::to_string(i->get()));
    return i->get();
  }

  std::optional<std::string> string(std::string_view name, const std::string& expected) {
    const toml::node* n = node(name);
    if (!n) return std::nullopt;
    auto s = n->as_string();
    if (!s) fail_at(n, name, "expected " + expected + ", got " + type_name(*n));
    return s->get();
  }

  std::optional<bool> boolean(std::string_view name) {
    const toml::node* n = node(name);
    if (!n) return std::nullopt;
    auto b = n->as_boolean();
    if (!b) fail_at(n, name, "expected true or false, got " + type_name(*n));
    return b->get();
  }

  std::optional<render::Rgb> color(std::string_view name) {
    const toml::node* n = node(name);
    if (!n) return std::nullopt;
    auto s = n->as_string();
    if (!s) fail_at(n, name, "expected a colour \"#rrggbb\", got " + type_name(*n));
    if (const auto c = render::parse_rgb(s->get())) return c;
    fail_at(n, name, "expected a colour \"#rrggbb\", got \"" + s->get() + "\"");
  }

  const toml::table* table(std::string_view name) {
    const toml::node* n = node(name);
    if (!n) return nullptr;
    if (!n->is_table()) fail_at(n, name, "expected a table [" + key(name) + "], got " + type_name(*n));
    return n->as_table();
  }

  const toml::array* array_of_tables(std::string_view name) {
    const toml::node* n = node(name);
    if (!n) return nullptr;
    const toml::array* a = n->as_array();
    if (!a || !std::all_of(a->begin(), a->end(), [](const toml::node& e) { return e.is_table(); }))
      fail_at(n, name, "expected an array of tables [[" + key(name) + "]], got " + type_name(*n));
    return a;
  }

  // Every key not read is unknown to the format.
  void finish(const std::vector<std::string_view>& known) const {
    for (auto&& [k, v] : table_) {
      if (used_.count(std::string(k.str()))) continue;
      std::string list;
      for (auto name : known) list += (list.empty() ? "" : ", ") + std::string(name);
      fail(k.source().begin.line > 0 ? k.source() : v.source(), source_, key(k.str()),
           "unknown key (known here: " + list + ")");
    }
  }

 private:
  const toml::table& table_;
  std::string path_;
  const std::string& source_;
  std::set<std::string> used_;
};

// An array of `count` numbers, each checked by number_of; nullopt if absent.
std::optional<std::vector<double>> read_numbers(TableReader& r, const char* key, std::size_t count,
                                                const std::string& expected);

}  // namespace granmovie::scene
