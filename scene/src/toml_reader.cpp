#include "toml_reader.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace granmovie::scene {

std::string where(const toml::source_region& region, const std::string& fallback) {
  std::string path = region.path ? *region.path : fallback;
  if (path.rfind("--set", 0) == 0) return path;
  std::ostringstream out;
  out << path;
  if (region.begin.line > 0) out << ':' << region.begin.line;
  return out.str();
}

[[noreturn]] void fail(const toml::source_region& region, const std::string& source, const std::string& key,
                       const std::string& message) {
  throw SceneError(where(region, source) + ": " + key + ": " + message);
}

std::string format_number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

std::string type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    default: return "a date or time";
  }
}

std::string toml_string(const std::string& text) {
  std::string out = "\"";
  for (const unsigned char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", c);
      out += escaped;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

std::string toml_value_text(const toml::node& node) {
  if (const auto* f = node.as_floating_point()) {
    char digits[32];
    const auto end = std::to_chars(digits, digits + sizeof digits, f->get()).ptr;
    std::string text(digits, end);
    // Keep it a float in TOML (1 -> 1.0); inf, -inf and nan are TOML's spelling too.
    if (text.find_first_of(".ena") == std::string::npos) text += ".0";
    return text;
  }
  if (const auto* i = node.as_integer()) return std::to_string(i->get());
  if (const auto* b = node.as_boolean()) return b->get() ? "true" : "false";
  if (const auto* str = node.as_string()) return toml_string(str->get());
  if (const auto* a = node.as_array()) {
    std::string text = "[";
    for (std::size_t k = 0; k < a->size(); ++k) text += (k ? ", " : "") + toml_value_text(*a->get(k));
    return text + "]";
  }
  std::ostringstream out;  // a date or a time: TOML's own text
  node.visit([&](auto&& value) {
    if constexpr (toml::is_date<decltype(value)> || toml::is_time<decltype(value)> || toml::is_date_time<decltype(value)>)
      out << value;
  });
  return out.str();
}

// An array of `count` numbers, each checked by number_of.
std::optional<std::vector<double>> read_numbers(TableReader& r, const char* key, std::size_t count, const std::string& expected) {
  const toml::node* n = r.node(key);
  if (!n) return std::nullopt;
  const toml::array* a = n->as_array();
  if (!a || a->size() != count) r.fail_at(n, key, "expected " + expected + ", got " + (a ? "an array of " + std::to_string(a->size()) : type_name(*n)));
  std::vector<double> values;
  for (const toml::node& e : *a) values.push_back(r.number_of(e, key, expected, {}));
  return values;
}

toml::table parse_toml(std::string_view text, const std::string& source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream msg;
    msg << source << ':' << e.source().begin.line << ": " << e.description();
    throw SceneError(msg.str());
  }
}

}  // namespace granmovie::scene
