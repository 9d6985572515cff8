// `sccmix report`: reports of a design (for any strength) and of coarse
// simulation runs are well-formed XHTML with the expected charts, hold no
// reference to anything outside the file, and are the same from run to run;
// in headless Chromium every chart is laid out, no script or console error
// occurs, and the screenshot is not blank (tests/app/png_stats.py decodes it).
// The screenshots stay in the build tree (report_design.png, report_runs.png).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "CliRunner.h"

namespace fs = std::filesystem;

namespace {

struct Shell {
  int exit_code = -1;
  std::string out, err;
};

/// Runs a shell command line, capturing stdout and stderr.
Shell shell(const std::string& cmd) {
  const std::string err = sccmix_test::tempDir() + "/shell.err";
  Shell r;
  FILE* p = ::popen((cmd + " 2>" + sccmix_test::shellQuote(err)).c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int st = ::pclose(p);
  r.exit_code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.err = sccmix_test::readWholeFile(err);
  return r;
}

int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (size_t i = s.find(what); i != std::string::npos; i = s.find(what, i + 1)) ++n;
  return n;
}

/// A project database with a design for 70 MPa (design:1) and, with runs, a coarse slump
/// (run:1) and L-box run (run:2).
std::string makeDb(const std::string& name, bool runs_too) {
  const std::string p = sccmix_test::tempDir() + "/" + name;
  for (const char* s : {"", "-wal", "-shm"}) fs::remove(p + s);
  const char* runs[][9] = {
      {"design", "--strength-mpa", "70", "--count", "3", "", "", "", ""},
      {"simulate", "slump", "mix4", "--particles", "3000", "--until", "0.3", "", ""},
      {"simulate", "lbox", "mix4", "--particles", "4000", "--until", "0.3", "", ""}};
  for (const auto& r : runs) {
    if (!runs_too && std::string(r[0]) == "simulate") continue;
    std::vector<std::string> args = {"-q"};
    for (const char* a : r)
      if (*a) args.push_back(a);
    const CliResult c = runSccmixWith(args, p);
    if (c.exit_code != 0) ADD_FAILURE() << args[1] << ": " << c.err;
  }
  return p;
}

const std::string& reportDb() {
  static const std::string db = makeDb("report.db", true);
  return db;
}

const std::string& designDb() {
  static const std::string db = makeDb("design.db", false);
  return db;
}

std::string writeReport(const std::vector<std::string>& items, const std::string& name,
                        const std::string& db = reportDb()) {
  const std::string out = sccmix_test::tempDir() + "/" + name;
  std::vector<std::string> args = {"report"};
  args.insert(args.end(), items.begin(), items.end());
  args.push_back("--html");
  args.push_back(out);
  const CliResult r = runSccmixWith(args, db);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return out;
}

/// The browser: Debian's chromium, or nothing.
std::string chromium() {
  const Shell s = shell("command -v chromium || command -v chromium-browser");
  std::string p = s.out.substr(0, s.out.find('\n'));
  return s.exit_code == 0 ? p : "";
}

std::string chromiumCommand(const std::string& exe, const std::string& profile) {
  // The flags of a closed network (/work/.library/env/machines/cpp.md).
  return sccmix_test::shellQuote(exe) +
         " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
         "--disable-background-networking --disable-component-update --disable-sync "
         "--hide-scrollbars --enable-logging=stderr --v=0 --user-data-dir=" +
         sccmix_test::shellQuote(profile);
}

}  // namespace

TEST(Report, DesignAndRunsAreWellFormedSelfContainedAndReproducible) {
  const std::string design = writeReport({"design:1"}, "design.html");
  const std::string html = sccmix_test::readWholeFile(design);
  for (const char* id : {"item1-composition", "item1-viscosity", "item1-strength", "item1-t500",
                         "item1-t200", "item1-t400", "item1-level-off"})
    EXPECT_NE(html.find(std::string("data-chart=\"") + id + "\""), std::string::npos) << id;
  EXPECT_EQ(count(html, "<svg "), count(html, "</svg>"));
  EXPECT_EQ(count(html, "<svg "), 7);
  EXPECT_NE(html.find("target mean 78.0 MPa"), std::string::npos);  // the strength target
  EXPECT_NE(html.find("sccmix design --strength-mpa 70 --count 3"), std::string::npos);
  // Self-contained: no src/href and no address but the XML namespaces.
  EXPECT_EQ(html.find(" src="), std::string::npos);
  EXPECT_EQ(html.find(" href="), std::string::npos);
  const std::regex url("https?://[^\"]*");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), url); it != std::sregex_iterator();
       ++it)
    EXPECT_TRUE(it->str() == "http://www.w3.org/1999/xhtml" ||
                it->str() == "http://www.w3.org/2000/svg")
        << it->str();
  // Same input, same bytes (the same file name: the footer names it).
  const std::string again = sccmix_test::tempDir() + "/again";
  fs::create_directories(again);
  const CliResult r2 =
      runSccmixWith({"report", "design:1", "--html", again + "/design.html"}, reportDb());
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  EXPECT_TRUE(sccmix_test::readWholeFile(again + "/design.html") == html) << "not reproducible";

  const std::string runs =
      sccmix_test::readWholeFile(writeReport({"run:1", "run:2", "mix4"}, "runs.html"));
  for (const char* id :
       {"item1-spread", "item1-profile", "item1-top", "item1-side", "item2-front", "item2-depths",
        "item2-surface", "item2-top", "item2-side", "item3-composition"})
    EXPECT_NE(runs.find(std::string("data-chart=\"") + id + "\""), std::string::npos) << id;
  // Well-formed XML (xmllint of libxml2-utils, else python3's parser).
  for (const std::string& f : {design, sccmix_test::tempDir() + "/runs.html"}) {
    const Shell x = shell(
        "if command -v xmllint >/dev/null; then xmllint --noout " + sccmix_test::shellQuote(f) +
        "; else python3 -c 'import sys, xml.dom.minidom as m; m.parse(sys.argv[1])' " +
        sccmix_test::shellQuote(f) + "; fi");
    EXPECT_EQ(x.exit_code, 0) << f << ": " << x.err;
  }
}

// The report's flow times are the design's: the same source (the engine's shipped tables by
// default, --table to choose), the same prediction and sd as `recipe show`.
TEST(Report, FlowTimesComeFromTheDesignsSource) {
  const CliResult shown = runSccmixWith({"recipe", "show", "mix4", "--json"}, designDb());
  ASSERT_EQ(shown.exit_code, 0) << shown.err;
  const auto p = nlohmann::json::parse(shown.out)["predicted"];
  char expected[64];
  std::snprintf(expected, sizeof expected, "%.2f \u00b1 %.2f", p["t500_s"].get<double>(),
                p["t500_sd_s"].get<double>());
  const std::string html =
      sccmix_test::readWholeFile(writeReport({"mix4"}, "flow_source.html", designDb()));
  EXPECT_NE(html.find(expected), std::string::npos) << expected;
  EXPECT_NE(html.find("From " + p["table"].get<std::string>() + " (gp"), std::string::npos);
  // a named table instead
  const std::string out = sccmix_test::tempDir() + "/flow_source_thesis.html";
  const CliResult r =
      runSccmixWith({"report", "mix4", "--table", "thesis_mix4", "--html", out}, designDb());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string thesis = sccmix_test::readWholeFile(out);
  EXPECT_NE(thesis.find("From thesis_mix4 (monotone"), std::string::npos);
  EXPECT_EQ(thesis.find("engine_grid"), std::string::npos);
}

TEST(Report, AMixTableListsEveryGrade) {
  const std::string table = sccmix_test::tempDir() + "/mix_table.json";
  const CliResult t = runSccmixWith(
      {"mix-table", "--grades", "35,140", "--count", "1", "--format", "json"}, designDb());
  ASSERT_EQ(t.exit_code, 0) << t.err;
  {
    std::ofstream f(table);
    f << t.out;
  }
  const std::string html =
      sccmix_test::readWholeFile(writeReport({table}, "mix_table.html", designDb()));
  EXPECT_NE(html.find("<h2>Grade 35</h2>"), std::string::npos);
  EXPECT_NE(html.find("<h2>Grade 140</h2>"), std::string::npos);
  EXPECT_NE(html.find("data-chart=\"item1-g0-composition\""), std::string::npos);
  EXPECT_NE(html.find("data-chart=\"item1-g1-t500\""), std::string::npos);
  EXPECT_NE(html.find("C100/115"), std::string::npos);  // the 140 MPa mix's class
}

TEST(Report, BadItemsAreErrorsAndWriteNothing) {
  const std::string out = sccmix_test::tempDir() + "/bad.html";
  fs::remove(out);
  CliResult r = runSccmixWith({"report", "run:99", "--html", out}, designDb());
  EXPECT_EQ(r.exit_code, 3) << r.err;
  r = runSccmixWith({"report", "design:1", "table:1", "--html", out}, designDb());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  r = runSccmixWith({"report", "no_such_file.json", "--html", out}, designDb());
  EXPECT_EQ(r.exit_code, 3) << r.err;
  r = runSccmixWith({"report", "design:1"}, designDb());  // --html is required
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(ReportBrowser, HeadlessChromiumLaysOutEveryChartWithoutErrors) {
  const std::string exe = chromium();
  if (exe.empty())
    GTEST_SKIP() << "chromium is not installed (scripts/setup.sh installs it with apt-get: "
                    "apt-get install chromium); the browser test needs it";
  const std::string outDir = SCCMIX_TEST_OUTPUT_DIR;
  struct Case {
    std::vector<std::string> items;
    const char* name;
    int charts;
  };
  for (const Case& c :
       {Case{{"design:1"}, "report_design", 7}, Case{{"run:1", "run:2"}, "report_runs", 9}}) {
    const std::string html = writeReport(c.items, std::string(c.name) + ".html");
    const std::string profile = sccmix_test::tempDir() + "/chromium_" + c.name;
    fs::remove_all(profile);
    const std::string url = "file://" + fs::absolute(html).string();
    const Shell dom =
        shell(chromiumCommand(exe, profile) + " --dump-dom " + sccmix_test::shellQuote(url));
    ASSERT_EQ(dom.exit_code, 0) << dom.err;
    const std::string n = std::to_string(c.charts);
    EXPECT_NE(dom.out.find("data-charts=\"" + n + "\""), std::string::npos) << c.name;
    EXPECT_NE(dom.out.find("data-charts-rendered=\"" + n + "\""), std::string::npos)
        << c.name << ": not every chart was laid out with a size";
    EXPECT_NE(dom.out.find("data-errors=\"0\""), std::string::npos) << c.name;
    EXPECT_EQ(dom.err.find("CONSOLE"), std::string::npos) << c.name << ": " << dom.err;
    EXPECT_EQ(dom.err.find("Uncaught"), std::string::npos) << c.name << ": " << dom.err;

    const std::string png = outDir + "/" + c.name + ".png";
    fs::remove(png);
    const Shell shot =
        shell(chromiumCommand(exe, profile) + " --window-size=900,2400 --screenshot=" +
              sccmix_test::shellQuote(png) + " " + sccmix_test::shellQuote(url));
    ASSERT_EQ(shot.exit_code, 0) << shot.err;
    ASSERT_TRUE(fs::exists(png)) << shot.err;
    const Shell stats =
        shell("python3 " +
              sccmix_test::shellQuote(std::string(SCCMIX_TEST_SOURCE_DIR) + "/png_stats.py") + " " +
              sccmix_test::shellQuote(png));
    ASSERT_EQ(stats.exit_code, 0) << stats.err;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(
        stats.out, m, std::regex("width=(\\d+) height=(\\d+) colours=(\\d+) non_white=([0-9.]+)")))
        << stats.out;
    EXPECT_EQ(std::stoi(m[1]), 900);
    EXPECT_EQ(std::stoi(m[2]), 2400);
    // Charts in colour: far more than a page of black text on white, and ink on the page.
    EXPECT_GT(std::stoi(m[3]), 200) << c.name << " looks blank: " << stats.out;
    EXPECT_GT(std::stod(m[4]), 0.03) << c.name << " looks blank: " << stats.out;
    EXPECT_LT(std::stod(m[4]), 0.9) << c.name << ": " << stats.out;
    std::printf("%s: %s (%s)\n", c.name, stats.out.substr(0, stats.out.size() - 1).c_str(),
                png.c_str());
  }
}
