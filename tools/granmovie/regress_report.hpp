#pragma once
// What `granmovie regress` writes for people and for CI: the HTML report
// (--report DIR) and the JUnit XML file (--junit FILE).

#include <filesystem>
#include <string>
#include <vector>

#include "granmovie/scene/suite_file.hpp"
#include "regress_case.hpp"

namespace granmovie::tools {

// The files a report writes into DIR for case k: its images (written only
// for failing and missing cases) and the page.
struct ReportFiles {
  static std::filesystem::path expected(const std::filesystem::path& dir, const scene::SuiteCase& c) {
    return dir / (c.name + ".expected.png");
  }
  static std::filesystem::path actual(const std::filesystem::path& dir, const scene::SuiteCase& c) {
    return dir / (c.name + ".actual.png");
  }
  static std::filesystem::path diff(const std::filesystem::path& dir, const scene::SuiteCase& c) {
    return dir / (c.name + ".diff.png");
  }
  static std::filesystem::path page(const std::filesystem::path& dir) { return dir / "index.html"; }
};

// Writes a failing or missing case's images into DIR (made if missing), as
// soon as the case is done (so that a suite's images are never all held at
// once): NAME.actual.png, and for a failing case NAME.expected.png (its
// closest golden) and, when the sizes agree, NAME.diff.png. Sets
// diff_written.
void write_case_images(const std::filesystem::path& dir, const scene::SuiteCase& c, CaseResult& r);

// DIR/index.html, after every case's images: a summary, one row per case (name,
// verdict, numbers); each failing case with its expected, actual and
// difference images side by side and a flip and a slider between expected
// and actual; missing cases with their actual image; passing cases in a
// collapsed list. Plain HTML, CSS and a few lines of script, nothing fetched.
void write_report(const std::filesystem::path& dir, const scene::SuiteFile& suite,
                  const std::vector<CaseResult>& results, double seconds);

// One <testsuite> named after the suite file, one <testcase> per case
// (classname "regress.SUITE"), <failure> with the numbers for failing and
// missing cases, <error> for cases that could not be drawn.
void write_junit(const std::filesystem::path& file, const scene::SuiteFile& suite,
                 const std::vector<CaseResult>& results, double seconds);

}  // namespace granmovie::tools
