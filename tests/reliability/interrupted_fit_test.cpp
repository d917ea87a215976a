// Atomic outputs: a `fit` killed (SIGKILL, no chance to clean up) while it is fitting leaves
// the previous spheres.yaml and metrics.json byte for byte, and nothing else that looks like
// an output. Outputs are written by writeFileAtomically: a hidden temporary
// ".NAME.tmp<pid>-<random>" in the output folder, renamed over NAME once complete.
#include <gtest/gtest.h>
#include <poll.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <string>
#include <vector>

#include "sphereguard/common/atomic_file.h"
#include "reliability/cli_runner.h"
#include "support/test_support.h"

namespace sg::test {
namespace {

namespace fs = std::filesystem;

TEST(InterruptedFit, KilledMidFitLeavesThePreviousOutputs) {
  TempDir dir;
  const fs::path out = dir.path() / "out";
  const std::string previous_spheres = "# previous spheres.yaml: must survive\nformat: sphereguard-spheres\n";
  const std::string previous_metrics = "{\"previous\": true}\n";
  writeFileAtomically(out / "spheres.yaml", previous_spheres);
  writeFileAtomically(out / "metrics.json", previous_metrics);

  int pipe_fds[2];
  ASSERT_EQ(pipe(pipe_fds), 0);
  const pid_t pid = spawnCli({"fit", "--urdf", demoUrdf().string(), "--config", (sourceDir() / "configs/demo.yaml").string(),
                              "--out", out.string(), "--threads", "1"},
                             {}, dir.path() / "fit.stderr", pipe_fds[1]);
  close(pipe_fds[1]);

  // Wait for the first finished link ("  left_link1   n= 2  excess ..."): fitting is under way.
  std::string printed;
  bool fitting = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(20);  // a hang guard, not a timing
  while (!fitting && std::chrono::steady_clock::now() < deadline) {
    pollfd fd{pipe_fds[0], POLLIN, 0};
    if (poll(&fd, 1, 1000) <= 0) continue;
    char buffer[4096];
    const ssize_t n = read(pipe_fds[0], buffer, sizeof buffer);
    if (n <= 0) break;  // the fit ended (or failed) before any link was done
    printed.append(buffer, static_cast<size_t>(n));
    fitting = printed.find(" n=") != std::string::npos;
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  close(pipe_fds[0]);
  ASSERT_TRUE(fitting) << "no link finished before the fit ended:\n" << printed << readFile(dir.path() / "fit.stderr");
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the fit was not killed mid-fit:\n" << printed;

  EXPECT_EQ(readFile(out / "spheres.yaml"), previous_spheres);
  EXPECT_EQ(readFile(out / "metrics.json"), previous_metrics);
  // Nothing else in the output folder: no new output, no visible partial file, and (killed
  // before writing began) no hidden temporary either.
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(out)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"metrics.json", "spheres.yaml"}));
}

// The two outputs are renamed into place one after the other (metrics.json first). A run
// killed between the renames leaves new metrics beside the older spheres.yaml: export must
// notice (metrics.json records the SHA-256 of its spheres.yaml) and not carry them over.
TEST(InterruptedFit, MetricsOfAnotherSpheresYamlAreNotCarriedIntoExport) {
  TempDir dir;
  const fs::path out = dir.path() / "out";
  const std::string urdf = demoUrdf().string(), config = (sourceDir() / "configs/demo.yaml").string();
  const CliResult fit = runCli({"fit", "--urdf", urdf, "--config", config, "--out", out.string(), "--links",
                                "left_link1,right_link1", "--spheres-per-link", "2", "--no-report"},
                               dir.path() / "fit");
  ASSERT_EQ(fit.exit_code, 0) << fit.stderr_text;
  const std::vector<std::string> export_args{"export", "--spheres", (out / "spheres.yaml").string(), "--urdf", urdf,
                                             "--config", config, "--out", (dir.path() / "control.yaml").string()};
  const CliResult paired = runCli(export_args, dir.path() / "paired");
  ASSERT_EQ(paired.exit_code, 0) << paired.stderr_text;
  EXPECT_EQ(paired.stderr_text.find("spheres_yaml_sha256"), std::string::npos) << paired.stderr_text;

  writeFileAtomically(out / "spheres.yaml", readFile(out / "spheres.yaml") + "# the previous fit's file\n");
  const CliResult stale = runCli(export_args, dir.path() / "stale");
  ASSERT_EQ(stale.exit_code, 0) << stale.stderr_text;
  EXPECT_NE(stale.stderr_text.find((out / "metrics.json").string() + ": spheres_yaml_sha256: describes another"),
            std::string::npos)
      << stale.stderr_text;
}

}  // namespace
}  // namespace sg::test
