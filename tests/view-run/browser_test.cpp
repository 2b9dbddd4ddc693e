// The page of view-run in a real browser: headless Chromium (Debian's
// `chromium`, WebGL drawn by SwiftShader). Each test starts the browser once
// or twice (seconds each), so there are few of them. A missing browser fails
// the test: it never passes by skipping.
//
// The page writes what it shows into #tg-status (data-* attributes): the
// contacts drawn, the object's centre (from the scene) projected into the
// window, the errors it caught. --dump-dom prints the DOM after load.

#include <gtest/gtest.h>
#include <png.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include "core/ply_io.h"

namespace {

namespace fs = std::filesystem;

const std::string kSource = TOUCHGRASP_SOURCE_DIR;
const std::string kBinary = TOUCHGRASP_BINARY_DIR;
const std::string kCases = kSource + "/tests/view-run/cases";
constexpr int kWidth = 800, kHeight = 600;

struct CommandRun {
  int status = -1;
  std::string out, err;
};

// Runs a shell command, stdout and stderr captured into files of `folder`.
CommandRun run(const std::string& command, const fs::path& folder) {
  const fs::path out = folder / "stdout.txt", err = folder / "stderr.txt";
  CommandRun r;
  r.status = std::system((command + " >" + out.string() + " 2>" + err.string()).c_str());
  std::ifstream o(out), e(err);
  std::stringstream so, se;
  so << o.rdbuf();
  se << e.rdbuf();
  r.out = so.str();
  r.err = se.str();
  return r;
}

fs::path fresh_folder(const std::string& name) {
  const fs::path folder = fs::path(kBinary) / "tests" / "view-run-browser" / name;
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

std::string chromium(const fs::path& folder, const std::string& mode, const std::string& url) {
  const fs::path profile = folder / "profile";
  fs::create_directories(profile);
  return "chromium --headless=new --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader "
         "--disable-gpu-sandbox --no-first-run --disable-background-networking --disable-component-update "
         "--disable-sync --enable-logging=stderr --v=0 --user-data-dir=" + profile.string() +
         " --window-size=" + std::to_string(kWidth) + "," + std::to_string(kHeight) +
         " --virtual-time-budget=5000 " + mode + " '" + url + "'";
}

bool have_chromium() { return std::system("command -v chromium >/dev/null 2>&1") == 0; }

// The page of the sphere's first 300 exploration steps (cases/README.md).
fs::path make_page(const fs::path& folder) {
  const fs::path page = folder / "view.html";
  const CommandRun r = run(kBinary + "/bin/view-run " + kSource + "/data/scenes/sphere.json -o " + page.string() +
                        " --contacts " + kCases + "/sphere-300.contacts.ply --poses " + kCases +
                        "/sphere-300.poses.json",
                    folder);
  EXPECT_EQ(r.status, 0) << r.err;
  return page;
}

// data-* attributes of #tg-status in a dumped DOM.
std::map<std::string, std::string> page_status(const std::string& dom) {
  std::map<std::string, std::string> values;
  const std::size_t at = dom.find("id=\"tg-status\"");
  if (at == std::string::npos) return values;
  const std::size_t begin = dom.rfind('<', at), end = dom.find('>', at);
  const std::string tag = dom.substr(begin, end - begin);
  const std::regex attribute("data-([a-z-]+)=\"([^\"]*)\"");
  for (std::sregex_iterator it(tag.begin(), tag.end(), attribute), stop; it != stop; ++it)
    values[(*it)[1]] = (*it)[2];
  return values;
}

// Console lines that report an error (uncaught exceptions, console.error).
std::string console_errors(const std::string& err) {
  std::string found;
  std::istringstream lines(err);
  for (std::string line; std::getline(lines, line);)
    if (line.find("CONSOLE") != std::string::npos &&
        (line.find("rror") != std::string::npos || line.find("Uncaught") != std::string::npos))
      found += line + "\n";
  return found;
}

struct Image {
  int width = 0, height = 0;
  std::vector<std::array<int, 3>> rgb;
  const std::array<int, 3>& at(int x, int y) const { return rgb[static_cast<std::size_t>(y) * width + x]; }
};

// Success when chromium's --dump-dom run `r` exited 0 and the page finished
// drawing without an error, on the page or on the console; `status` gets the
// page's status attributes.
::testing::AssertionResult drawn_without_errors(const CommandRun& r, std::map<std::string, std::string>& status) {
  if (r.status != 0) return ::testing::AssertionFailure() << "chromium exited " << r.status << "\n" << r.err;
  status = page_status(r.out);
  if (status.count("ready") != 1) {
    return ::testing::AssertionFailure() << "the page did not finish drawing\n" << r.err.substr(0, 4000);
  }
  if (status.at("errors") != "0") return ::testing::AssertionFailure() << status.at("errors") << " errors on the page";
  const std::string console = console_errors(r.err);
  if (!console.empty()) return ::testing::AssertionFailure() << "errors on the console:\n" << console;
  return ::testing::AssertionSuccess();
}

Image read_png(const fs::path& path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  Image out;
  if (!png_image_begin_read_from_file(&image, path.c_str())) return out;
  image.format = PNG_FORMAT_RGB;
  std::vector<unsigned char> buffer(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, buffer.data(), 0, nullptr)) return out;
  out.width = static_cast<int>(image.width);
  out.height = static_cast<int>(image.height);
  for (std::size_t i = 0; i + 2 < buffer.size(); i += 3) out.rgb.push_back({buffer[i], buffer[i + 1], buffer[i + 2]});
  return out;
}

// The object is drawn in 0x5078dc, lit: blue clearly above red and green.
bool object_blue(const std::array<int, 3>& c) { return c[2] > c[0] + 40 && c[2] > c[1] + 20; }

TEST(ViewRunBrowser, ScrubbingShowsExactlyTheContactsUpToTheStepWithoutErrors) {
  ASSERT_TRUE(have_chromium()) << "chromium is not installed (scripts/install-deps.sh installs it)";
  const fs::path folder = fresh_folder("scrub");
  const fs::path page = make_page(folder);
  const tg::OrientedCloud cloud = tg::read_cloud_ply(kCases + "/sphere-300.contacts.ply");
  ASSERT_TRUE(cloud.has_steps());
  for (const unsigned step : {184u, 300u}) {
    std::size_t expected = 0;
    for (std::uint32_t s : cloud.steps) expected += s <= step ? 1 : 0;
    const CommandRun r = run(chromium(folder, "--dump-dom", "file://" + page.string() + "?step=" + std::to_string(step)), folder);
    std::map<std::string, std::string> status;
    ASSERT_TRUE(drawn_without_errors(r, status));
    EXPECT_EQ(status.at("span"), "exploration");
    EXPECT_EQ(status.at("step"), std::to_string(step));
    EXPECT_EQ(status.at("shown-contacts"), std::to_string(expected)) << "step " << step;
    // Step 184 splits the cloud, and three contacts have exactly that step:
    // "up to N" includes N.
    if (step == 184u) {
      EXPECT_GT(expected, 0u);
      EXPECT_LT(expected, cloud.size());
    }
  }
}

TEST(ViewRunBrowser, ScreenshotShowsTheObjectWhereTheSceneIs) {
  ASSERT_TRUE(have_chromium()) << "chromium is not installed (scripts/install-deps.sh installs it)";
  const fs::path folder = fresh_folder("screenshot");
  const fs::path page = make_page(folder);
  // Step 0: no contacts yet, the robot at its first pose, away from the object.
  const std::string url = "file://" + page.string() + "?step=0";
  const CommandRun dom = run(chromium(folder, "--dump-dom", url), folder);
  ASSERT_EQ(dom.status, 0) << dom.err;
  const auto status = page_status(dom.out);
  ASSERT_EQ(status.count("object-x"), 1u) << dom.err.substr(0, 4000);
  EXPECT_EQ(status.at("errors"), "0");
  EXPECT_EQ(console_errors(dom.err), "");
  // The projected centre, as a fraction of the window, in the screenshot's pixels.
  const double px = std::stod(status.at("object-x")) * kWidth, py = std::stod(status.at("object-y")) * kHeight;
  ASSERT_GT(px, 10.0);
  ASSERT_LT(px, kWidth - 10.0);
  ASSERT_GT(py, 10.0);
  ASSERT_LT(py, kHeight - 10.0);

  const fs::path png = folder / "shot.png";
  const CommandRun shot = run("cd " + folder.string() + " && " + chromium(folder, "--screenshot=" + png.string(), url), folder);
  ASSERT_EQ(shot.status, 0) << shot.err;
  EXPECT_EQ(console_errors(shot.err), "");
  const Image image = read_png(png);
  ASSERT_EQ(image.width, kWidth);
  ASSERT_EQ(image.height, kHeight);
  // Not blank: the background is one colour, a drawing has many pixels off it.
  const std::array<int, 3> background = image.at(kWidth - 1, kHeight / 2);
  std::size_t off_background = 0;
  for (const auto& c : image.rgb) off_background += c != background ? 1 : 0;
  EXPECT_GT(off_background, image.rgb.size() / 20);
  // The object around its projected centre: most of a 9 x 9 window is its blue.
  int blue = 0, total = 0;
  for (int dy = -4; dy <= 4; ++dy)
    for (int dx = -4; dx <= 4; ++dx) {
      ++total;
      blue += object_blue(image.at(static_cast<int>(px) + dx, static_cast<int>(py) + dy)) ? 1 : 0;
    }
  EXPECT_GT(blue, total * 3 / 4) << "at (" << px << ", " << py << ")";
  // And the object is not everywhere: the window's corners show the ground or the background.
  EXPECT_FALSE(object_blue(image.at(5, kHeight - 5)));
}

TEST(ViewRunBrowser, AFullRunLoadsWithoutErrorsAndScrubsIntoTheExecution) {
  ASSERT_TRUE(have_chromium()) << "chromium is not installed (scripts/install-deps.sh installs it)";
  const fs::path folder = fresh_folder("full");
  const fs::path page = folder / "view.html";
  // Every kind of input: faces, grasps, a result and the execution's poses.
  const CommandRun made = run(kBinary + "/bin/view-run " + kSource + "/data/scenes/box.json -o " + page.string() +
                                  " --contacts " + kCases + "/box-contacts.ply --faces " + kCases +
                                  "/box.faces.json --grasps " + kCases + "/box.grasps.json --result " + kCases +
                                  "/box.result.json --poses " + kCases + "/box.execute-poses.json",
                              folder);
  ASSERT_EQ(made.status, 0) << made.err;
  // The sampled cloud has no steps (all 0): the exploration span is step 0
  // alone, attempt 1 follows, so position 201 is its control step 200.
  const CommandRun r = run(chromium(folder, "--dump-dom", "file://" + page.string() + "?step=201"), folder);
  std::map<std::string, std::string> status;
  ASSERT_TRUE(drawn_without_errors(r, status));
  EXPECT_EQ(status.at("span"), "attempt 1");
  EXPECT_EQ(status.at("step"), "200");
  EXPECT_EQ(status.at("shown-contacts"), "1500");
}

}  // namespace
