#include "sim/report/batch_report_html.h"

#include <gtest/gtest.h>

#include <regex>

#include "sim/report/scene_glb.h"

#include <stdexcept>
#include <string>

namespace uavsim::sim {
namespace {

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(WilsonInterval95, MatchesNewcombesWorkedExamples) {
  // Newcombe (1998), Statistics in Medicine 17:857, Table I, method 3 (Wilson score).
  const struct {
    int r, n;
    double lo, hi;
  } cases[] = {{81, 263, 0.2553, 0.3662},
               {15, 148, 0.0624, 0.1605},
               {0, 20, 0.0, 0.1611},
               {1, 29, 0.0061, 0.1718}};
  for (const auto& c : cases) {
    const Interval i = wilsonInterval95(c.r, c.n);
    EXPECT_NEAR(i.lo, c.lo, 5e-5) << c.r << "/" << c.n;
    EXPECT_NEAR(i.hi, c.hi, 5e-5) << c.r << "/" << c.n;
  }
  const Interval none = wilsonInterval95(0, 0);
  EXPECT_EQ(none.lo, 0.0);
  EXPECT_EQ(none.hi, 1.0);
  EXPECT_THROW(wilsonInterval95(3, 2), std::invalid_argument);
}

BatchReportInput batch(bool landing) {
  BatchReportInput in;
  in.scenario = "<script>x</script>";
  in.scenario_file = "scenarios/s.yaml";
  in.world = "w";
  in.command = "uavsim batch scenarios/s.yaml --runs 20";
  for (int k = 0; k < 20; ++k) {
    BatchRunMetrics r;
    r.run = k;
    r.seed = 100 + k;
    r.success = k % 5 != 0;  // 16 of 20
    r.failure = r.success ? "" : (k == 0 ? "collision" : "timeout");
    r.tracking_rmse_m = 0.1 + 0.01 * k;
    r.tracking_max_m = 0.3 + 0.02 * k;
    r.min_clearance_m = 2.0 - 0.05 * k;
    r.min_clearance_object = k == 19 ? "<tree>" : "pole";
    r.energy_wh = 3.0 + 0.1 * k;
    if (landing) r.touchdown_error_m = Eigen::Vector2d(0.01 * k, -0.005 * k);
    r.replay_command = "uavsim run scenarios/s.yaml --batch-run " + std::to_string(k);
    in.runs.push_back(r);
  }
  return in;
}

TEST(BatchReportHtml, ShowsTheRateItsIntervalFailuresAndWorstRuns) {
  const std::string html = batchReportHtml(batch(false));
  // 16 of 20: Wilson 95 % interval 58.40 % to 91.93 % (p = 0.8, n = 20, z = 1.96).
  EXPECT_NE(html.find("16 of 20 = 80 % (95 % Wilson interval 58.4 to 91.93 %)"), std::string::npos);
  EXPECT_NE(html.find("<tr><td>timeout</td><td class='n'>3</td><td class='n'>15 %</td></tr>"),
            std::string::npos);
  EXPECT_NE(html.find("<tr><td>collision</td><td class='n'>1</td><td class='n'>5 %</td></tr>"),
            std::string::npos);
  for (const char* id :
       {"id='hist-rmse'", "id='hist-max'", "id='hist-clearance'", "id='hist-energy'"}) {
    EXPECT_EQ(count(html, id), 1) << id;
  }
  EXPECT_EQ(count(html, "id='touchdown'"), 0);
  // Worst runs: the four failures first (lowest clearance first: 15, 10, 5, 0), then run 19.
  const std::size_t worst = html.find("<table class='worst'>");
  ASSERT_NE(worst, std::string::npos);
  std::size_t at = worst;
  for (int run : {15, 10, 5, 0, 19, 18}) {
    const std::size_t next = html.find("--batch-run " + std::to_string(run) + "<", at);
    ASSERT_NE(next, std::string::npos) << run;
    at = next;
  }
  EXPECT_EQ(count(html.substr(worst), "--batch-run"), 10);
  EXPECT_EQ(count(html, "<script"), 0);
  EXPECT_EQ(count(html, "<tree>"), 0);
  EXPECT_NE(html.find("&lt;tree&gt;"), std::string::npos);
}

TEST(BatchReportHtml, LandingsGetATouchdownScatter) {
  const std::string html = batchReportHtml(batch(true));
  EXPECT_EQ(count(html, "id='touchdown'"), 1);
  EXPECT_EQ(count(html, "<title>run "), 20);  // one tooltip per touchdown
}

// Two varied parameters: a number (run k drew 2 + k/16, dyadic so the bins are exact)
// and a choice; failures are the runs k = 0, 5, 10, 15.
BatchReportInput withSamples() {
  BatchReportInput in = batch(false);
  in.sample_paths = {"vehicle.mass", "planner.type"};
  for (BatchRunMetrics& r : in.runs) {
    r.samples = {std::to_string(2.0 + r.run / 16.0), r.run % 2 == 0 ? "astar" : "<straight>"};
  }
  return in;
}

TEST(BatchReportHtml, SensitivityPlotsOutcomeAgainstEachNumberAndTabulatesChoices) {
  const std::string html = batchReportHtml(withSamples());
  EXPECT_EQ(count(html, "id='sens-0'"), 1);  // the number: a plot
  EXPECT_EQ(count(html, "id='sens-1'"), 0);  // the choice: a table
  // One tooltip per run: 16 successes and 4 failures at their sampled values.
  EXPECT_EQ(count(html, "<title>run "), 20);
  EXPECT_EQ(count(html, ", success</title>"), 16);
  EXPECT_NE(html.find("<title>run 5: vehicle.mass = 2.3125, timeout</title>"), std::string::npos);
  // The bins cover every run once, and hold the successes.
  const std::regex bin("<title>[-0-9.e]+ to [-0-9.e]+: ([0-9]+) of ([0-9]+)</title>");
  int wins = 0, runs = 0, bins = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), bin); it != std::sregex_iterator();
       ++it, ++bins) {
    wins += std::stoi((*it)[1]);
    runs += std::stoi((*it)[2]);
  }
  EXPECT_GE(bins, 4);
  EXPECT_EQ(wins, 16);
  EXPECT_EQ(runs, 20);
  // Values 2 to 3.1875 in bins of 0.2 (nice steps): [2, 2.2) holds runs 0 to 3, run 0 failed.
  EXPECT_NE(html.find("<title>2 to 2.2: 3 of 4</title>"), std::string::npos);
  // The choice: 8 of 10 each (Wilson 95 %: 49.02 % to 94.33 %), its text escaped.
  EXPECT_NE(html.find("<tr><td>astar</td><td class='n'>10</td><td class='n'>8</td><td "
                      "class='n'>80 % (49.02 to 94.33 %)</td></tr>"),
            std::string::npos);
  EXPECT_NE(html.find("<tr><td>&lt;straight&gt;</td><td class='n'>10</td>"), std::string::npos);
  // The worst runs show what they drew: run 15 first, mass 2.9375.
  const std::size_t worst = html.find("<table class='worst'>");
  ASSERT_NE(worst, std::string::npos);
  EXPECT_NE(html.find("vehicle.<wbr>mass</th><th>planner.<wbr>type</th>", worst),
            std::string::npos);
  EXPECT_NE(html.find("<td class='n'>2.938</td><td class='n'>&lt;straight&gt;</td>", worst),
            std::string::npos);
}

TEST(BatchReportHtml, NoVariationsNoSensitivitySection) {
  EXPECT_EQ(count(batchReportHtml(batch(false)), "Sensitivity"), 0);
}

// With an overlay: the 3D section, without a time slider (nothing moves in it); without
// one, no script at all.
TEST(BatchReportHtml, TheOverlayIsA3DViewWithoutTimeSlider) {
  BatchReportInput in = batch(false);
  EXPECT_EQ(count(batchReportHtml(in), "<script"), 0);
  World world;
  world.bounds.max_W = {50, 50, 20};
  in.overlay_glb = batchSceneGlb(
      world, {{0, true, {{0, 0, 5}, {50, 50, 5}}}, {1, false, {{0, 50, 5}, {50, 0, 5}}}});
  const std::string html = batchReportHtml(in);
  EXPECT_EQ(count(html, "<section id='view3d'"), 1);
  EXPECT_EQ(count(html, "Flown paths in 3D (failures in red)"), 1);
  EXPECT_EQ(count(html, "<input type='range' class='view3d-time' hidden disabled>"), 1);
  EXPECT_EQ(count(html, "<script"), 2);
  EXPECT_EQ(count(html, "<script>x</script>"), 0);
}

}  // namespace
}  // namespace uavsim::sim
