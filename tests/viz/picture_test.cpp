// lib/viz: camera maths, gnuplot scripts, tables, scene variants; and one
// real gnuplot run to SVG whose colours and elements are checked.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "core/error.h"
#include "core/file_io.h"
#include "support/check_refuses.h"
#include "support/temp_folder.h"
#include "support/test_meshes.h"
#include "viz/charts.h"
#include "viz/collect.h"
#include "viz/figures.h"
#include "viz/gnuplot.h"
#include "viz/picture.h"
#include "viz/render.h"
#include "viz/scene_variant.h"
#include "viz/table.h"
#include "viz/table_chart.h"

namespace tg {
namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TriangleMesh tetrahedron() { return testing::tetrahedron_mesh(1.0); }

TEST(Camera, DefaultGnuplotViewLooksFromTheFrontRightAbove) {
  // gnuplot's `set view 0,0` looks straight down with x to the right, y up.
  const Camera top = camera_for(0.0, 0.0);
  EXPECT_TRUE(top.toward_viewer_W.isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(top.right_W.isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_TRUE(top.up_W.isApprox(Eigen::Vector3d::UnitY()));
  // `set view 90,0` looks horizontally along +y (from -y), z up.
  const Camera side = camera_for(90.0, 0.0);
  EXPECT_NEAR((side.toward_viewer_W - Eigen::Vector3d(0, -1, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((side.up_W - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
  // Always a right-handed orthonormal frame.
  const Camera any = camera_for(65.0, 35.0);
  EXPECT_NEAR(any.right_W.cross(any.up_W).dot(any.toward_viewer_W), 1.0, 1e-12);
  EXPECT_NEAR(any.right_W.dot(any.up_W), 0.0, 1e-12);
}

TEST(Picture, ScriptHasOnePolygonPerTriangleAndPointAndEqualAxes) {
  Picture picture;
  picture.add_mesh(tetrahedron(), Rgb{200, 100, 50});
  picture.add_points({{0.2, 0.2, 0.2}, {0.3, 0.3, 0.3}}, {}, Rgb{255, 0, 0});
  picture.add_segment({0, 0, 0}, {1, 1, 1}, Rgb{0, 255, 0}, 2.0);
  picture.add_marker({1, 1, 1}, Rgb{0, 0, 0}, 1.5);
  picture.add_legend("it's a label", Rgb{0, 0, 255});
  ViewOptions view;
  const std::string script = picture.gnuplot_script(view, "svg size 400,300", "out.svg");
  EXPECT_EQ(count(script, " polygon from "), 4u + 2u);
  EXPECT_EQ(count(script, "noborder depthorder\n"), 6u);
  EXPECT_NE(script.find("set view equal xyz"), std::string::npos);
  EXPECT_EQ(count(script, "set arrow "), 1u);
  EXPECT_EQ(count(script, "set label "), 1u);
  EXPECT_NE(script.find("title 'it''s a label'"), std::string::npos);
  // Unshaded points keep their colour exactly.
  EXPECT_EQ(count(script, "fc rgb '#ff0000'"), 2u);
  // Equal ranges on all three axes (a cube): the extent is 1 m plus margins.
  std::smatch match;
  const std::regex range("set ([xyz])range \\[([-0-9.e]+):([-0-9.e]+)\\]");
  std::vector<double> lengths;
  for (auto it = std::sregex_iterator(script.begin(), script.end(), range); it != std::sregex_iterator(); ++it) {
    lengths.push_back(std::stod((*it)[3]) - std::stod((*it)[2]));
  }
  ASSERT_EQ(lengths.size(), 3u);
  EXPECT_NEAR(lengths[0], 1.0 * (1 + 2 * view.margin), 1e-5);
  EXPECT_NEAR(lengths[1], lengths[0], 1e-5);
  EXPECT_NEAR(lengths[2], lengths[0], 1e-5);
}

TEST(Picture, ShadingDependsOnTheNormalAgainstTheLight) {
  Picture facing, away;
  const Camera camera = camera_for(65.0, 35.0);
  facing.add_points({{0, 0, 0}}, {camera.toward_viewer_W}, Rgb{200, 200, 200});
  away.add_points({{0, 0, 0}}, {-camera.toward_viewer_W}, Rgb{200, 200, 200});
  const std::string lit = facing.gnuplot_script(ViewOptions{}, "svg", "a.svg");
  const std::string dark = away.gnuplot_script(ViewOptions{}, "svg", "b.svg");
  // Facing the viewer: lit above the ambient 0.35 (200 * 0.35 = 70 = #464646).
  EXPECT_EQ(lit.find("#464646"), std::string::npos);
  EXPECT_EQ(lit.find("#e9e9e9"), std::string::npos);
  // Facing away: the far side, faded 60% towards white (200 + 55 * 0.6 = 233).
  EXPECT_NE(dark.find("#e9e9e9"), std::string::npos);
}

TEST(Picture, BadViewOptionsAreInputErrors) {
  EXPECT_TRUE(testing::check_refuses<ViewOptions>([](auto& view) { view.width = 5; }));
  EXPECT_TRUE(testing::check_refuses<ViewOptions>([](auto& view) { view.elevation_deg = 200.0; }));
}

TEST(Charts, BarChartHasOneRowPerBarAndRejectsRaggedData) {
  BarChart chart;
  chart.labels = {"0.30", "0.40"};
  chart.values = {3, 5};
  chart.colors = {success_color(), failure_color()};
  chart.legend = {{"success", success_color()}};
  const std::string script = bar_chart_script(chart, "svg", "bars.svg");
  EXPECT_NE(script.find("0 \"0.30\" 3 0 " + std::to_string((30 << 16) | (80 << 8) | 210)), std::string::npos);
  EXPECT_NE(script.find("1 \"0.40\" 5 0 " + std::to_string((215 << 16) | (30 << 8) | 30)), std::string::npos);
  chart.colors.pop_back();
  EXPECT_THROW(bar_chart_script(chart, "svg", "bars.svg"), InputError);
}

TEST(Table, CsvRoundTripsWithQuotes) {
  Table table{{"dir", "reason"},
              {{"a", "no_path"}, {"b", "said \"no\", twice"}}};
  const std::string csv = format_csv(table);
  EXPECT_NE(csv.find("\"said \"\"no\"\", twice\""), std::string::npos);
  const Table back = parse_csv(csv, "t.csv");
  EXPECT_EQ(back.columns, table.columns);
  EXPECT_EQ(back.rows, table.rows);
  EXPECT_THROW(parse_csv("a,b\n1\n", "ragged.csv"), InputError);
  EXPECT_THROW(parse_csv("a,b\n\"1,2\n", "open.csv"), InputError);
}

TEST(Table, SummaryGivesMeanDeviationCountRateIntervalAndReasons) {
  Table table{{"object", "coverage", "success", "reason"},
              {{"box", "0.2", "true", "none"},
               {"box", "0.4", "false", "slipped"},
               {"sphere", "0.5", "true", "none"},
               {"box", "", "true", "none"},
               {"sphere", "0.7", "", ""}}};
  const Table summary = summarise(table, {"object"}, {"coverage"}, {"success"}, {"reason"}, "t.csv");
  ASSERT_EQ(summary.rows.size(), 2u);
  EXPECT_EQ(summary.columns,
            (std::vector<std::string>{"object", "runs", "coverage_mean", "coverage_std", "coverage_n", "success_count",
                                      "success_n", "success_rate", "success_ci_low", "success_ci_high", "reason_none",
                                      "reason_slipped"}));
  // box: 2 of 3 (Wilson 0.207660 .. 0.938508); sphere: 1 of 1, the empty cell left out.
  EXPECT_EQ(summary.rows[0], (std::vector<std::string>{"box", "3", "0.3", "0.141421", "2", "2", "3", "0.666667",
                                                       "0.20766", "0.938508", "2", "1"}));
  EXPECT_EQ(summary.rows[1], (std::vector<std::string>{"sphere", "2", "0.6", "0.141421", "2", "1", "1", "1",
                                                       "0.206549", "1", "1", "0"}));
  const Table readable = readable_summary(summary, {"object"}, {"coverage"}, {"success"});
  EXPECT_EQ(readable.columns, (std::vector<std::string>{"object", "runs", "coverage (mean ± sd, n)",
                                                        "success (k/n = rate [95 % Wilson])", "reason_none",
                                                        "reason_slipped"}));
  EXPECT_EQ(readable.rows[0],
            (std::vector<std::string>{"box", "3", "0.300 ± 0.141 (2)", "2/3 = 0.67 [0.21, 0.94]", "2", "1"}));
  table.rows[0][1] = "lots";
  EXPECT_THROW(summarise(table, {"object"}, {"coverage"}, {}, {}, "t.csv"), InputError);
}

TEST(Table, ManifestNeedsDirFirstAndEqualRows) {
  const testing::TempFolder temp;
  const std::string& folder = temp.path();
  write_file_atomically(folder + "/runs.tsv", "dir\tdistance_m\nresults/a\t0.3\nresults/b\t0.4\n");
  const Table manifest = read_manifest(folder + "/runs.tsv");
  EXPECT_EQ(manifest.rows.size(), 2u);
  EXPECT_EQ(manifest.rows[1], (std::vector<std::string>{"results/b", "0.4"}));
  write_file_atomically(folder + "/bad.tsv", "run\tx\n");
  EXPECT_THROW(read_manifest(folder + "/bad.tsv"), InputError);
  write_file_atomically(folder + "/ragged.tsv", "dir\tx\nresults/a\n");
  EXPECT_THROW(read_manifest(folder + "/ragged.tsv"), InputError);
}

TEST(TableChart, SuccessColumnColoursBarsBlueAndRed) {
  Table table{{"distance_m", "affordances", "success"},
              {{"0.3", "4", "true"}, {"0.4", "2", "false"}}};
  TableChartOptions options;
  options.label_columns = {"distance_m"};
  options.value_column = "affordances";
  options.success_column = "success";
  const BarChart chart = bar_chart_from_table(table, options, "t.csv");
  EXPECT_EQ(chart.values, (std::vector<double>{4, 2}));
  EXPECT_EQ(chart.colors[0].hex(), success_color().hex());
  EXPECT_EQ(chart.colors[1].hex(), failure_color().hex());
  table.rows[1][2] = "maybe";
  EXPECT_THROW(bar_chart_from_table(table, options, "t.csv"), InputError);
  options.value_column = "nonsense";
  EXPECT_THROW(bar_chart_from_table(table, options, "t.csv"), InputError);
}

TEST(TableChart, AMissingValueOfAStackedCategoryCountsZeroButAMissingColumnIsAnError) {
  // summarise() writes only the reasons that occur: no run lifted, so there
  // is no best_reason_none column, and its segment is zero.
  Table table{{"object", "best_reason_no_valid_grasp", "best_reason_slipped"},
              {{"box", "2", "1"}, {"sphere", "0", "3"}}};
  TableChartOptions options;
  options.label_columns = {"object"};
  options.stack_columns = {"best_reason_none", "best_reason_*"};
  const BarChart chart = bar_chart_from_table(table, options, "t.csv");
  ASSERT_EQ(chart.stack.size(), 3u);
  EXPECT_EQ(chart.stack[0].label, "none");
  EXPECT_EQ(chart.stack[0].values, (std::vector<double>{0, 0}));
  EXPECT_EQ(chart.stack[2].values, (std::vector<double>{1, 3}));
  // A named column outside every listed category is a typo, not a zero.
  options.stack_columns = {"best_reasn_none", "best_reason_*"};
  EXPECT_THROW(bar_chart_from_table(table, options, "t.csv"), InputError);
}

TEST(SceneVariant, MovesTurnsAndReseedsTheObjectAndItsExplicitBox) {
  Scene base;
  base.object.mesh = "/data/objects/receiver.off";
  base.object.position = {0.4, 0.0, 0.2};
  base.estimate.has_explicit_box = true;
  base.estimate.center = {0.41, 0.0, 0.2};
  SceneVariation variation;
  variation.position = Eigen::Vector3d(0.5, 0.0, 0.2);
  variation.translation = {0.0, 0.01, 0.0};
  variation.yaw_deg = 90.0;
  variation.seed = 7;
  const Scene scene = vary_scene(base, variation);
  EXPECT_TRUE(scene.object.position.isApprox(Eigen::Vector3d(0.5, 0.01, 0.2)));
  EXPECT_TRUE((scene.object.orientation * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY()));
  // The box centre keeps its offset from the object, turned with it.
  EXPECT_NEAR((scene.estimate.center - Eigen::Vector3d(0.5, 0.02, 0.2)).norm(), 0.0, 1e-12);
  EXPECT_EQ(scene.seed, 7u);
  variation.yaw_deg = std::nan("");
  EXPECT_THROW(vary_scene(base, variation), InputError);
}

TEST(Gnuplot, RendersAnSvgWithTheRankColoursAndRefusesUnknownTypes) {
  const testing::TempFolder temp;
  const std::string& folder = temp.path();
  Picture picture;
  picture.add_mesh(tetrahedron(), Rgb{180, 180, 180});
  for (std::size_t rank = 0; rank < rank_colors().size(); ++rank) {
    picture.add_points({{0.1 * rank, 0.5, 0.5}}, {}, rank_colors()[rank]);
  }
  picture.add_marker({0.5, 0.5, 0.5}, Rgb{0, 0, 0}, 1.5);
  const std::string svg = folder + "/picture.svg";
  render_picture(picture, ViewOptions{}, svg, "gnuplot");
  const std::string text = read_file(svg);
  for (const Rgb& c : rank_colors()) {
    const std::string fill = "rgb(" + std::string(c.r < 100 ? (c.r < 10 ? "  " : " ") : "") + std::to_string(c.r) + ",";
    EXPECT_NE(text.find(fill), std::string::npos) << c.hex();
  }
  EXPECT_THROW(render_picture(picture, ViewOptions{}, folder + "/picture.gif", "gnuplot"), InputError);
  // A missing gnuplot is a WorkError and leaves no output.
  EXPECT_THROW(render_picture(picture, ViewOptions{}, folder + "/none.png", "no-such-gnuplot-here"), WorkError);
  EXPECT_FALSE(std::filesystem::exists(folder + "/none.png"));
}

TEST(Gnuplot, PngIsDeterministic) {
  const testing::TempFolder temp;
  const std::string& folder = temp.path();
  Picture picture;
  picture.add_mesh(tetrahedron(), Rgb{180, 180, 180});
  render_picture(picture, ViewOptions{}, folder + "/a.png", "gnuplot");
  render_picture(picture, ViewOptions{}, folder + "/b.png", "gnuplot");
  const std::string a = read_file(folder + "/a.png");
  EXPECT_EQ(a.substr(1, 3), "PNG");
  EXPECT_EQ(a, read_file(folder + "/b.png"));
}

}  // namespace
}  // namespace tg
