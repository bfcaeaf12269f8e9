// build_report: report.html and the gnuplot plots of a synthetic run; the page in headless Chromium.
#include "synthetic.hpp"
#include "common/topics.hpp"
#include "tools/report/metrics.hpp"
#include "tools/report/report.hpp"
#include "tools/report/run_data.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace swiftlet::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string read(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

bool on_path(const std::string& exe) {
  return std::system(("command -v " + exe + " >/dev/null 2>&1").c_str()) == 0;
}

json forward_run(const std::string& dir) {
  test::write_forward(dir + "/recording.sqlite");
  std::ofstream(dir + "/scenario.yaml") << "description: synthetic <forward> & back\nflightplan: flightplans/forward.yaml\n";
  recorder::Recording rec(dir + "/recording.sqlite", recorder::Recording::Mode::ReadOnly);
  launch::Scenario s;
  s.expect.push_back({"legs[1].overshoot_m", std::nullopt, 0.6, std::nullopt});
  return metrics_for_run(load_run(rec), 0, &s);
}

const std::vector<std::string> kPlots = {"plots/top_view.png", "plots/position_speed.png", "plots/attitude.png",
                                         "plots/arrival.png", "plots/topic_rates.png"};

TEST(BuildReport, WritesThePageAndThePlots) {
  const std::string dir = test::fresh_dir("build_report");
  const json m = forward_run(dir);
  const ReportResult r = build_report(dir, m, ReportOptions{});
  const std::string html = read(dir + "/report.html");
  ASSERT_FALSE(html.empty());
  for (const char* section : {"<h2>Outcome</h2>", "<h2>Scenario</h2>", "<h2>Expectations</h2>", "<h2>Legs</h2>",
                              "<h2>Laps</h2>", "<h2>Topics</h2>", "<h2>End-to-end latency", "<h2>Events</h2>",
                              "<h2>Plots</h2>"}) {
    EXPECT_NE(html.find(section), std::string::npos) << section;
  }
  EXPECT_NE(html.find("synthetic &lt;forward&gt; &amp; back"), std::string::npos);  // scenario text, escaped
  EXPECT_NE(html.find("flightplan-done"), std::string::npos);                        // events table
  EXPECT_NE(html.find("sim/truth"), std::string::npos);                              // topics table
  EXPECT_NE(html.find("legs[1].overshoot_m"), std::string::npos);                    // expectations table
  EXPECT_NE(html.find("within 0.05 m of the target"), std::string::npos);            // the arrival rule, its tolerance
  EXPECT_NE(html.find("<td>tolerance</td>"), std::string::npos);                     // how each leg arrived
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir + "/plots/data/truth.dat"));
  // Self-contained: every resource the page names is a relative path to a file in the run directory.
  for (const std::string attr : {"src=\"", "href=\""}) {
    for (auto at = html.find(attr); at != std::string::npos; at = html.find(attr, at + 1)) {
      const auto begin = at + attr.size();
      const std::string target = html.substr(begin, html.find('"', begin) - begin);
      EXPECT_EQ(target.find(':'), std::string::npos) << target;
      EXPECT_TRUE(fs::exists(dir + "/" + target)) << target;
    }
  }

  if (!on_path("gnuplot")) GTEST_SKIP() << "gnuplot is not installed (Debian package gnuplot-nox)";
  EXPECT_TRUE(r.plots_missing.empty()) << r.plots_missing;
  EXPECT_EQ(r.plots, kPlots);
  for (const auto& p : kPlots) {
    ASSERT_TRUE(fs::exists(dir + "/" + p)) << p;
    EXPECT_GT(fs::file_size(dir + "/" + p), 1000u) << p;
    EXPECT_EQ(read(dir + "/" + p).substr(1, 3), "PNG") << p;
    EXPECT_NE(html.find("<img src=\"" + p + "\""), std::string::npos) << p;
  }
}

TEST(BuildReport, WithoutGnuplotThePageSaysSo) {
  const std::string dir = test::fresh_dir("build_report_no_gnuplot");
  const json m = forward_run(dir);
  ReportOptions o;
  o.gnuplot = dir + "/no-such-gnuplot";
  const ReportResult r = build_report(dir, m, o);
  EXPECT_TRUE(r.plots.empty());
  EXPECT_NE(r.plots_missing.find("not installed"), std::string::npos) << r.plots_missing;
  const std::string html = read(dir + "/report.html");
  EXPECT_NE(html.find("Plots are missing"), std::string::npos);
  EXPECT_EQ(html.find("<img"), std::string::npos);
  EXPECT_NE(html.find("<h2>Legs</h2>"), std::string::npos);
}

TEST(BuildReport, MissingRecordingIsAClearError) {
  const std::string dir = test::fresh_dir("build_report_empty");
  try {
    build_report(dir, json::object(), ReportOptions{});
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(dir + "/recording.sqlite"), std::string::npos) << e.what();
  }
}

TEST(BuildReport, ToleratesSparseMetrics) {
  // A recording with only a flightplan and hand-trimmed metrics: no crash, a page.
  const std::string dir = test::fresh_dir("build_report_sparse");
  {
    test::Writer w(dir + "/recording.sqlite");
    msg::Flightplan p;
    w.add(topics::kFlightplan, p, 0, 0);
  }
  const ReportResult r = build_report(
      dir, json{{"outcome", 3}, {"legs", "x"}, {"topics", json::array()}, {"no_legs", "no ground truth"}}, ReportOptions{});
  EXPECT_FALSE(r.plots_missing.empty());
  EXPECT_NE(read(dir + "/report.html").find("<h2>Outcome</h2>"), std::string::npos);
  EXPECT_NE(read(dir + "/report.html").find("No legs were flown: no ground truth."), std::string::npos);
}

TEST(BuildReport, OpensInHeadlessChromium) {
  std::string chromium;
  for (const char* c : {"chromium", "chromium-browser"}) {
    if (on_path(c)) {
      chromium = c;
      break;
    }
  }
  if (chromium.empty()) GTEST_SKIP() << "chromium is not installed";
  const std::string dir = test::fresh_dir("build_report_chromium");
  build_report(dir, forward_run(dir), ReportOptions{});
  const std::string png = dir + "/screenshot.png";
  const std::string profile = dir + "/chromium-profile";
  const std::string cmd = "timeout 120 " + chromium +
                          " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
                          " --disable-background-networking --disable-component-update --disable-sync"
                          " --user-data-dir=" + profile + " --screenshot=" + png +
                          " --window-size=1200,2000 file://" + fs::absolute(dir + "/report.html").string() +
                          " > " + dir + "/chromium.log 2>&1";
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(rc, 0) << read(dir + "/chromium.log");
  ASSERT_TRUE(fs::exists(png)) << read(dir + "/chromium.log");
  EXPECT_GT(fs::file_size(png), 10000u);
  EXPECT_EQ(read(png).substr(1, 3), "PNG");
}

}  // namespace
}  // namespace swiftlet::report
