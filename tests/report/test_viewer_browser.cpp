// The 3D viewer in a real browser: the demo robot fitted and validated through the
// `sphereguard` binary, then viewer.html opened from file:// in headless Chromium (software
// GL) in both modes. The page publishes what its first frame drew and every error it saw
// (viewer.js); a screenshot is checked too. Skips, with a message, where Chromium is missing
// (scripts/setup.sh installs it).
#include <gtest/gtest.h>

#include <cstdlib>
#include <nlohmann/json.hpp>
#include <regex>

#include "sphereguard/common/atomic_file.h"
#include "reliability/cli_runner.h"
#include "sphereguard/report/canvas.h"
#include "support/test_support.h"

namespace sg::report {
namespace {

namespace fs = std::filesystem;

std::optional<fs::path> chromium() {
  if (const char* env = std::getenv("SPHEREGUARD_CHROMIUM"); env != nullptr && *env != '\0') return fs::path(env);
  for (const char* candidate : {"/usr/bin/chromium", "/usr/bin/chromium-browser", "/usr/bin/google-chrome"})
    if (fs::exists(candidate)) return fs::path(candidate);
  return std::nullopt;
}

struct BrowserRun {
  int exit_code = -1;
  std::string stdout_text, stderr_text;
};

// Runs Chromium headless on `url` with `mode_args` (--dump-dom or --screenshot=FILE).
BrowserRun runChromium(const fs::path& binary, const fs::path& profile, const std::string& url,
                       const std::vector<std::string>& mode_args, const fs::path& log_stem) {
  std::vector<std::string> args{binary.string(), "--headless", "--no-sandbox", "--disable-gpu-sandbox",
                                "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--window-size=1280,800",
                                "--virtual-time-budget=8000", "--enable-logging=stderr", "--v=0",
                                "--user-data-dir=" + profile.string(), "--no-first-run", "--disable-extensions"};
  args.insert(args.end(), mode_args.begin(), mode_args.end());
  args.push_back(url);
  std::string command;
  for (const auto& a : args) command += "'" + a + "' ";
  const fs::path out = log_stem.string() + ".stdout", err = log_stem.string() + ".stderr";
  command += "> '" + out.string() + "' 2> '" + err.string() + "'";
  BrowserRun run;
  const int status = std::system(command.c_str());
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.stdout_text = fs::exists(out) ? readFile(out) : "";
  run.stderr_text = fs::exists(err) ? readFile(err) : "";
  return run;
}

// The page's data-viewer-status attribute, as --dump-dom prints it (HTML-escaped).
nlohmann::json viewerStatus(const std::string& dom) {
  const std::regex attribute("data-viewer-status=\"([^\"]*)\"");
  std::smatch match;
  if (!std::regex_search(dom, match, attribute)) return nullptr;
  std::string text = match[1];
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{{"&quot;", "\""}, {"&lt;", "<"}, {"&gt;", ">"}, {"&amp;", "&"}}) {
    for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
      text.replace(at, from.size(), to);
  }
  return nlohmann::json::parse(text);
}

// Share of the screenshot's pixels right of the side panel that differ from the background.
double drawnShare(const Image& image) {
  size_t drawn = 0, total = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 340; x < image.width; ++x) {
      const Color c = image.at(x, y);
      ++total;
      drawn += std::abs(c.r - 0xf4) + std::abs(c.g - 0xf5) + std::abs(c.b - 0xf7) > 24 ? 1 : 0;
    }
  return total == 0 ? 0 : static_cast<double>(drawn) / total;
}

TEST(ViewerInBrowser, DemoRobotDrawsBothModesWithoutErrors) {
  const auto browser = chromium();
  if (!browser) GTEST_SKIP() << "chromium not installed (scripts/setup.sh installs it): skipping the browser test";
  test::TempDir dir;
  const fs::path out = dir.path() / "demo";
  const auto fit = test::runCli({"fit", "--urdf", test::demoUrdf().string(), "--out", out.string(), "--spheres-per-arm",
                                 "6", "--seed", "3", "--threads", "2"},
                                dir.path() / "fit");
  ASSERT_EQ(fit.exit_code, 0) << fit.stderr_text;
  const auto validate = test::runCli({"validate", "--spheres", (out / "spheres.yaml").string(), "--batch", "1",
                                      "--duration", "4", "--no-sequential-check", "--threads", "2"},
                                     dir.path() / "validate");
  ASSERT_EQ(validate.exit_code, 0) << validate.stderr_text;
  const fs::path page = out / "report" / "viewer.html";
  ASSERT_TRUE(fs::exists(page)) << fit.stdout_text << fit.stderr_text;
  EXPECT_NE(readFile(out / "report" / "index.html").find("href=\"viewer.html\""), std::string::npos);

  for (const std::string mode : {"fit", "sim"}) {
    SCOPED_TRACE(mode);
    const std::string url = "file://" + page.string() + "#" + mode;
    const BrowserRun dom = runChromium(*browser, dir.path() / ("profile-" + mode), url, {"--dump-dom"},
                                       dir.path() / ("dom-" + mode));
    ASSERT_EQ(dom.exit_code, 0) << dom.stderr_text;
    const nlohmann::json status = viewerStatus(dom.stdout_text);
    ASSERT_FALSE(status.is_null()) << "the page published no status: its script did not finish\n" << dom.stderr_text;
    EXPECT_EQ(status["mode"], mode);
    EXPECT_TRUE(status["errors"].empty()) << status.dump();
    EXPECT_EQ(dom.stderr_text.find("Uncaught"), std::string::npos) << dom.stderr_text;
    EXPECT_GT(status["meshes"].get<int>() + (mode == "sim" ? 1 : 0), 0);
    if (mode == "fit") EXPECT_GT(status["spheres"].get<int>(), 12);
    if (mode == "sim") EXPECT_GE(status["runs"].get<int>(), 4);
    // The robot fills a good part of the view (framed to its bounds), not a few stray pixels.
    const double share = status["drawn"].get<double>() / status["pixels"].get<double>();
    EXPECT_GT(share, 0.05) << status.dump();

    const fs::path png = dir.path() / ("viewer-" + mode + ".png");
    const BrowserRun shot = runChromium(*browser, dir.path() / ("profile-shot-" + mode), url,
                                        {"--screenshot=" + png.string()}, dir.path() / ("shot-" + mode));
    ASSERT_EQ(shot.exit_code, 0) << shot.stderr_text;
    ASSERT_TRUE(fs::exists(png));
    EXPECT_GT(drawnShare(decodePng(readFile(png))), 0.05);
    if (const char* keep = std::getenv("SPHEREGUARD_KEEP_SCREENSHOTS"); keep != nullptr && *keep != '\0')
      fs::copy_file(png, fs::path(keep) / png.filename(), fs::copy_options::overwrite_existing);
  }
}

}  // namespace
}  // namespace sg::report
