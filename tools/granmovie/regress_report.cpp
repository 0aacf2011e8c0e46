#include "regress_report.hpp"

#include <cstdio>

#include "commands.hpp"

#include "comparison_text.hpp"
#include "escaped_text.hpp"
#include "granmovie/render/image_compare.hpp"
#include "granmovie/render/png_file.hpp"
#include "text_output.hpp"

namespace granmovie::tools {
namespace {

std::string fixed(double v, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
  return buffer;
}

std::string tolerance_text(const render::Tolerance& t) {
  std::string s = "threshold " + std::to_string(t.threshold) + ", max_bad_pixels " + std::to_string(t.max_bad_pixels);
  if (t.antialias) s += ", antialias";
  if (t.min_ssim) s += ", min_ssim " + json_number(*t.min_ssim);
  return s;
}

struct Counts {
  std::size_t pass = 0, fail = 0, missing = 0, error = 0;
};
Counts count(const std::vector<CaseResult>& results) {
  Counts n;
  for (const auto& r : results) {
    if (r.verdict == Verdict::Pass) ++n.pass;
    else if (r.verdict == Verdict::Fail) ++n.fail;
    else if (r.verdict == Verdict::Missing) ++n.missing;
    else ++n.error;
  }
  return n;
}

// The numbers of a case against its closest golden ("" where there are none).
std::string number_cells(const CaseResult& r) {
  if (r.comparison.comparisons.empty() || r.verdict == Verdict::Missing || r.verdict == Verdict::Error)
    return "<td></td><td></td><td></td><td></td><td></td>";
  const auto& c = r.comparison.comparisons[r.comparison.closest];
  if (!c.same_size) return "<td colspan=\"5\">sizes differ</td>";
  return "<td>" + std::to_string(c.bad_pixels) + "</td><td>" + std::to_string(c.antialiased_pixels) + "</td><td>" +
         std::to_string(c.max_difference) + "</td><td>" + fixed(c.rms, 4) + "</td><td>" +
         (c.ssim ? fixed(*c.ssim, 5) : std::string()) + "</td>";
}

std::string row(const scene::SuiteCase& c, const CaseResult& r) {
  const std::string name = markup_text(c.name);
  const std::string link = r.verdict == Verdict::Fail || r.verdict == Verdict::Missing
                               ? "<a href=\"#case-" + name + "\">" + name + "</a>"
                               : name;
  return "<tr class=\"" + std::string(verdict_name(r.verdict)) + "\"><td>" + link + "</td><td class=\"verdict\">" +
         verdict_name(r.verdict) + "</td>" + number_cells(r) + "<td>" + markup_text(tolerance_text(c.tolerance)) +
         "</td><td>" + fixed(r.seconds, 3) + "</td></tr>\n";
}

const char* table_head =
    "<table>\n<thead><tr><th>case</th><th>verdict</th><th>bad pixels</th><th>anti-aliased</th>"
    "<th>max difference</th><th>rms</th><th>SSIM</th><th>tolerance</th><th>s</th></tr></thead>\n<tbody>\n";

std::string figure(const std::string& src, const std::string& caption) {
  return "<figure><img src=\"" + markup_text(src) + "\" alt=\"" + markup_text(caption) + "\"><figcaption>" +
         markup_text(caption) + "</figcaption></figure>";
}

const char* style = R"(<style>
body { font: 14px/1.4 sans-serif; margin: 1.5em; color: #222; }
table { border-collapse: collapse; margin: 0.5em 0 1.5em; }
th, td { border: 1px solid #ccc; padding: 0.2em 0.5em; text-align: right; }
th:first-child, td:first-child, td:nth-last-child(2) { text-align: left; }
tr.FAIL .verdict, tr.ERROR .verdict { color: #b00; font-weight: bold; }
tr.MISSING .verdict { color: #a60; font-weight: bold; }
tr.pass .verdict { color: #070; }
section.case { border-top: 1px solid #ccc; margin-top: 1.5em; }
.images { display: flex; flex-wrap: wrap; gap: 1em; align-items: flex-start; }
figure { margin: 0; }
figure img, .stack img { max-width: 420px; height: auto; image-rendering: pixelated; border: 1px solid #999; display: block; }
figcaption { font-size: 12px; color: #555; max-width: 420px; overflow-wrap: anywhere; }
.stack { position: relative; display: inline-block; }
.stack img.over { position: absolute; left: 0; top: 0; }
.controls { margin: 0.5em 0; }
</style>
)";

// The slider shows the actual image left of the line, the expected right of
// it; the flip button jumps between all expected and all actual.
const char* script = R"(<script>
for (const box of document.querySelectorAll('.compare')) {
  const over = box.querySelector('img.over'), range = box.querySelector('input'), flip = box.querySelector('button');
  const showing = box.querySelector('.showing');
  const show = () => {
    const v = Number(range.value);
    over.style.clipPath = 'inset(0 ' + (100 - v) + '% 0 0)';
    showing.textContent = v === 0 ? 'expected' : v === 100 ? 'actual' : 'actual left of ' + v + '%, expected right';
  };
  range.addEventListener('input', show);
  flip.addEventListener('click', () => { range.value = Number(range.value) >= 50 ? 0 : 100; show(); });
  show();
}
</script>
)";

}  // namespace

void write_case_images(const std::filesystem::path& dir, const scene::SuiteCase& c, CaseResult& r) {
  if (r.verdict != Verdict::Fail && r.verdict != Verdict::Missing) return;
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw UsageError("--report " + dir.string() + ": cannot make the folder: " + error.message());
  render::write_png(ReportFiles::actual(dir, c), r.actual);
  if (r.verdict != Verdict::Fail) return;
  render::write_png(ReportFiles::expected(dir, c), r.expected);
  if (r.expected.width == r.actual.width && r.expected.height == r.actual.height) {
    render::write_png(ReportFiles::diff(dir, c), render::difference_image(r.expected, r.actual, c.tolerance));
    r.diff_written = true;
  }
}

void write_report(const std::filesystem::path& dir, const scene::SuiteFile& suite,
                  const std::vector<CaseResult>& results, double seconds) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw UsageError("--report " + dir.string() + ": cannot make the folder: " + error.message());
  const Counts n = count(results);
  std::string html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>granmovie regress: " +
                     markup_text(suite.source) + "</title>\n" + style + "</head>\n<body>\n<h1>Image regression: " +
                     markup_text(suite.source) + "</h1>\n<p class=\"summary\">" + std::to_string(results.size()) +
                     " cases: " + std::to_string(n.pass) + " passed, " + std::to_string(n.fail) + " failed, " +
                     std::to_string(n.missing) + " missing a golden, " + std::to_string(n.error) + " errors (" +
                     fixed(seconds, 2) + " s)</p>\n";
  if (n.fail + n.missing + n.error > 0) {
    html += std::string("<h2>Not passing</h2>\n") + table_head;
    for (std::size_t k = 0; k < results.size(); ++k)
      if (results[k].verdict != Verdict::Pass) html += row(suite.cases[k], results[k]);
    html += "</tbody>\n</table>\n";
  }
  html += "<details id=\"passing\"><summary>" + std::to_string(n.pass) + " passing cases</summary>\n" + table_head;
  for (std::size_t k = 0; k < results.size(); ++k)
    if (results[k].verdict == Verdict::Pass) html += row(suite.cases[k], results[k]);
  html += "</tbody>\n</table>\n</details>\n";

  for (std::size_t k = 0; k < results.size(); ++k) {
    const auto& c = suite.cases[k];
    const auto& r = results[k];
    if (r.verdict != Verdict::Fail && r.verdict != Verdict::Missing) continue;
    const std::string actual = ReportFiles::actual(dir, c).filename().string();
    html += "<section class=\"case\" id=\"case-" + markup_text(c.name) + "\">\n<h3>" + markup_text(c.name) + ": " +
            verdict_name(r.verdict) + "</h3>\n<p>" + markup_text(r.message) + "</p>\n<p>run " +
            markup_text(r.run.string()) + ", frame " + std::to_string(r.frame) + " (t = " + json_number(r.frame_time) +
            " s)</p>\n";
    if (r.verdict == Verdict::Missing) {
      html += "<div class=\"images\">" + figure(actual, "actual (no golden yet)") + "</div>\n</section>\n";
      continue;
    }
    const std::string expected = ReportFiles::expected(dir, c).filename().string();
    const std::string diff = ReportFiles::diff(dir, c).filename().string();
    const std::string golden = c.goldens[r.comparison.closest].string();
    const bool same_size = r.diff_written;
    html += "<div class=\"images\">" + figure(expected, "expected: " + golden) + figure(actual, "actual");
    if (same_size) {
      html += figure(diff, "difference: red beyond the threshold, orange within it" +
                               std::string(c.tolerance.antialias ? ", yellow forgiven as anti-aliasing" : ""));
    }
    html += "</div>\n";
    if (same_size)
      html += "<div class=\"compare\">\n<div class=\"controls\"><label>expected | actual <input type=\"range\" min=\"0\" "
              "max=\"100\" value=\"50\"></label> <button type=\"button\">flip</button> showing <span "
              "class=\"showing\"></span></div>\n<div class=\"stack\"><img class=\"under\" src=\"" +
              markup_text(expected) + "\" alt=\"expected\"><img class=\"over\" src=\"" + markup_text(actual) +
              "\" alt=\"actual\"></div>\n</div>\n";
    html += "</section>\n";
  }
  html += std::string(script) + "</body>\n</html>\n";
  write_text_file(ReportFiles::page(dir), html);
}

void write_junit(const std::filesystem::path& file, const scene::SuiteFile& suite,
                 const std::vector<CaseResult>& results, double seconds) {
  const Counts n = count(results);
  const std::string suite_name = std::filesystem::path(suite.source).stem().string();
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"granmovie regress\" tests=\"" +
                    std::to_string(results.size()) + "\" failures=\"" + std::to_string(n.fail + n.missing) +
                    "\" errors=\"" + std::to_string(n.error) + "\" time=\"" + fixed(seconds, 3) + "\">\n" +
                    "<testsuite name=\"" + markup_text(suite_name) + "\" tests=\"" + std::to_string(results.size()) +
                    "\" failures=\"" + std::to_string(n.fail + n.missing) + "\" errors=\"" +
                    std::to_string(n.error) + "\" skipped=\"0\" time=\"" + fixed(seconds, 3) + "\" file=\"" +
                    markup_text(suite.source) + "\">\n";
  for (std::size_t k = 0; k < results.size(); ++k) {
    const auto& c = suite.cases[k];
    const auto& r = results[k];
    xml += "<testcase classname=\"regress." + markup_text(suite_name) + "\" name=\"" + markup_text(c.name) +
           "\" time=\"" + fixed(r.seconds, 3) + "\"";
    if (r.verdict == Verdict::Pass) {
      xml += "/>\n";
      continue;
    }
    std::string details = "run " + r.run.string() + ", frame " + std::to_string(r.frame) + "\ntolerance: " +
                          tolerance_text(c.tolerance) + "\n";
    for (std::size_t g = 0; g < r.comparison.comparisons.size(); ++g)
      details += c.goldens[g].string() + ": " +
                 (r.golden_exists[g] ? comparison_line(r.comparison.comparisons[g], c.tolerance) : "absent") + "\n";
    const char* element = r.verdict == Verdict::Error ? "error" : "failure";
    xml += ">\n<" + std::string(element) + " type=\"" + verdict_name(r.verdict) + "\" message=\"" +
           markup_text(r.message) + "\">" + markup_text(r.verdict == Verdict::Error ? r.message : details) + "</" +
           element + ">\n</testcase>\n";
  }
  xml += "</testsuite>\n</testsuites>\n";
  write_text_file(file, xml);
}

}  // namespace granmovie::tools
