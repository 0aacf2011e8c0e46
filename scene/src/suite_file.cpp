#include "granmovie/scene/suite_file.hpp"

#include <algorithm>
#include <set>
#include <sstream>

#include "granmovie/scene/text_file.hpp"
#include "toml_reader.hpp"

namespace granmovie::scene {
namespace {

// A case's name names its files in a report: no separators, no blanks.
bool is_case_name(std::string_view name) {
  return !name.empty() && name.size() <= 128 && name != "." && name != ".." &&
         std::all_of(name.begin(), name.end(), [](char c) {
           return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' ||
                  c == '-';
         });
}

std::filesystem::path resolve(const std::filesystem::path& folder, const std::string& value) {
  const std::filesystem::path p(value);
  return p.is_absolute() ? p : folder / p;
}

// The tolerance keys, shared by the top level (defaults) and each case.
const std::vector<std::string_view> tolerance_keys = {"threshold", "max_bad_pixels", "antialias", "min_ssim"};

void read_tolerance(TableReader& r, render::Tolerance& t) {
  if (const auto v = r.integer("threshold", "a whole number of levels from 0 to 255",
                               [](std::int64_t x) { return x >= 0 && x <= 255; }))
    t.threshold = static_cast<int>(*v);
  if (const auto v = r.integer("max_bad_pixels", "a whole number of pixels, 0 or more",
                               [](std::int64_t x) { return x >= 0; }))
    t.max_bad_pixels = *v;
  if (const auto v = r.boolean("antialias")) t.antialias = *v;
  if (const auto v = r.number("min_ssim", "a structural similarity from -1 to 1",
                              [](double x) { return x >= -1 && x <= 1; }))
    t.min_ssim = *v;
}

// set = ['render.color_by="speed"', ...]: --set words, each key=value.
std::vector<std::string> read_set(TableReader& r) {
  std::vector<std::string> words;
  const toml::node* n = r.node("set");
  if (!n) return words;
  const std::string expected = "a list of --set words such as 'render.color_by=\"speed\"'";
  const toml::array* list = n->as_array();
  if (!list) r.fail_at(n, "set", "expected " + expected + ", got " + type_name(*n));
  for (const toml::node& e : *list) {
    const auto* s = e.as_string();
    if (!s) r.fail_at(&e, "set", "expected " + expected + ", got " + type_name(e) + " in the list");
    const std::string& word = s->get();
    const auto eq = word.find('=');
    if (eq == std::string::npos || eq == 0) r.fail_at(&e, "set", "expected key=value, got \"" + word + "\"");
    words.push_back(word);
  }
  return words;
}

}  // namespace

SuiteFile parse_suite(std::string_view text, const std::string& source, const std::filesystem::path& folder) {
  const toml::table root = parse_toml(text, source);
  SuiteFile suite;
  suite.source = source;
  suite.folder = folder;
  TableReader top(root, "", source);
  render::Tolerance defaults;
  read_tolerance(top, defaults);
  const std::vector<std::string> default_set = read_set(top);
  const toml::array* cases = top.array_of_tables("case");
  if (!cases || cases->empty())
    top.fail_at(nullptr, "case", "missing; expected at least one [[case]] with a name, a run or scene, and a golden");
  if (cases->size() > max_suite_cases)
    top.fail_at(top.node("case"), "case",
                std::to_string(cases->size()) + " cases, more than " + std::to_string(max_suite_cases));
  std::vector<std::string_view> known = {"case", "set"};
  known.insert(known.end(), tolerance_keys.begin(), tolerance_keys.end());
  top.finish(known);

  std::set<std::string> names;
  for (const toml::node& node : *cases) {
    const toml::table& table = *node.as_table();
    TableReader r(table, "case", source);
    SuiteCase c;
    c.where = where(table.source(), source);
    const auto name = r.string("name", "the case's name (letters, digits, '.', '_', '-')");
    if (!name) r.fail_at(nullptr, "name", "missing; expected the case's name (letters, digits, '.', '_', '-')");
    if (!is_case_name(*name))
      r.fail_at(r.node("name"), "name", "expected letters, digits, '.', '_' or '-' (it names the case's files), got \"" + *name + "\"");
    if (!names.insert(*name).second) r.fail_at(r.node("name"), "name", "\"" + *name + "\" is the name of an earlier case");
    c.name = *name;

    const auto run = r.string("run", "the path of a run file (relative to the suite)");
    const auto scene = r.string("scene", "the path of a scene file (relative to the suite)");
    if (run && scene) r.fail_at(r.node("scene"), "scene", "given with run: a case draws a run file or a scene, not both");
    if (!run && !scene) r.fail_at(nullptr, "run", "missing; expected run = \"RUN.h5\" or scene = \"SCENE.toml\"");
    if (run) c.run = resolve(folder, *run);
    if (scene) c.scene = resolve(folder, *scene);

    if (const auto frame = r.integer("frame", "a frame index (negative counts from the end: -1 is the last)"))
      c.frame = *frame;
    c.time = r.number("time", "a simulated time (s), 0 or more", [](double t) { return t >= 0; });
    if (c.frame && c.time) r.fail_at(r.node("time"), "time", "given with frame: one picks the frame");

    c.set = default_set;
    for (auto& w : read_set(r)) c.set.push_back(std::move(w));

    const std::string golden_expected = "a golden PNG's path (relative to the suite) or a list of them";
    const toml::node* golden = r.node("golden");
    if (!golden) r.fail_at(nullptr, "golden", "missing; expected " + golden_expected);
    if (const auto* one = golden->as_string()) {
      c.goldens.push_back(resolve(folder, one->get()));
    } else if (const auto* list = golden->as_array(); list && !list->empty()) {
      for (const toml::node& e : *list) {
        const auto* s = e.as_string();
        if (!s) r.fail_at(&e, "golden", "expected " + golden_expected + ", got " + type_name(e) + " in the list");
        c.goldens.push_back(resolve(folder, s->get()));
      }
    } else {
      r.fail_at(golden, "golden", "expected " + golden_expected + ", got " +
                                      (golden->as_array() ? std::string("an empty list") : type_name(*golden)));
    }
    for (const auto& g : c.goldens)
      if (g.filename().empty() || g.extension() != ".png")
        r.fail_at(golden, "golden", "expected PNG files (ending .png), got \"" + g.string() + "\"");

    c.tolerance = defaults;
    read_tolerance(r, c.tolerance);
    std::vector<std::string_view> case_keys = {"name", "run", "scene", "frame", "time", "set", "golden"};
    case_keys.insert(case_keys.end(), tolerance_keys.begin(), tolerance_keys.end());
    r.finish(case_keys);
    suite.cases.push_back(std::move(c));
  }
  return suite;
}

SuiteFile load_suite_file(const std::filesystem::path& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw SceneError(path.string() + ": a folder, not a suite file");
  const std::string text = read_text_file(path, std::size_t{1} << 24, "suite file");
  return parse_suite(text, path.string(), path.parent_path());
}

}  // namespace granmovie::scene
