// write → read → write gives the same bytes, and what is read back is the model written.
#include <gtest/gtest.h>

#include <sstream>

#include "sphereguard/common/atomic_file.h"
#include "sphereguard/common/error.h"
#include "sphereguard/config/control_yaml.h"
#include "sphereguard/config/number_text.h"
#include "sphereguard/config/rpy.h"
#include "sphereguard/config/yaml_text.h"
#include "support/test_support.h"
#include "synthetic_model.h"

namespace {

using sg::config::ControlDocument;

TEST(NumberText, ShortestRoundTripAndYaml11Friendly) {
  EXPECT_EQ(sg::config::formatDouble(0.1), "0.1");
  EXPECT_EQ(sg::config::formatDouble(1.0), "1.0");
  EXPECT_EQ(sg::config::formatDouble(-0.0), "0.0");
  EXPECT_EQ(sg::config::formatDouble(1e-5), "1.0e-05");
  EXPECT_EQ(sg::config::formatDouble(2.5e-7), "2.5e-07");
  EXPECT_EQ(sg::config::formatDouble(1e20), "1.0e+20");
  EXPECT_EQ(sg::config::formatDouble(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(sg::config::formatDouble(std::numeric_limits<double>::infinity()), ".inf");
  for (double v : {0.1 + 0.2, 1.0 / 3.0, 5e-324, 1e-300, 1.7976931348623157e308, -M_PI, 123456789.125}) {
    const auto back = sg::config::parseDouble(sg::config::formatDouble(v));
    ASSERT_TRUE(back.has_value()) << v;
    EXPECT_EQ(*back, v);
  }
  EXPECT_FALSE(sg::config::parseDouble("1.0x").has_value());
  EXPECT_FALSE(sg::config::parseDouble("nan").has_value());
  EXPECT_FALSE(sg::config::parseDouble("").has_value());
  EXPECT_TRUE(std::isnan(*sg::config::parseDouble(".NaN")));
  EXPECT_EQ(*sg::config::parseDouble("-.inf"), -std::numeric_limits<double>::infinity());
}

TEST(Rpy, ConversionsAreInverseIncludingGimbalLock) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-M_PI, M_PI);
  for (int i = 0; i < 2000; ++i) {
    Eigen::Vector3d rpy(u(rng), u(rng) / 2, u(rng));
    if (i % 10 == 0) rpy.y() = M_PI / 2 * (i % 20 == 0 ? 1 : -1);  // gimbal lock
    const Eigen::Matrix3d r = sg::config::rotationFromRpy(rpy);
    EXPECT_LT((sg::config::rotationFromRpy(sg::config::rpyFromRotation(r)) - r).norm(), 1e-11) << rpy.transpose();
  }
  // URDF convention, by hand: roll about x first, then pitch about y, then yaw about z.
  const Eigen::Matrix3d rz = sg::config::rotationFromRpy({0, 0, M_PI / 2});
  EXPECT_LT((rz * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  const Eigen::Matrix3d rxz = sg::config::rotationFromRpy({M_PI / 2, 0, M_PI / 2});
  // x stays x under roll, then yaw takes it to y; y goes to z under roll, yaw keeps z.
  EXPECT_LT((rxz * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  EXPECT_LT((rxz * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
}

// The model the runtime reads: arms, body, pairs, controller.
void expectSameRuntimeModel(const sg::config::ControlModel& a, const sg::config::ControlModel& b) {
  ASSERT_EQ(a.arms.size(), b.arms.size());
  EXPECT_EQ(a.robot_name, b.robot_name);
  for (size_t i = 0; i < a.arms.size(); ++i) {
    const auto& x = a.arms[i];
    const auto& y = b.arms[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.tool_frame, y.tool_frame);
    ASSERT_EQ(x.chain.dof(), y.chain.dof());
    EXPECT_LT((x.chain.mount().matrix() - y.chain.mount().matrix()).norm(), 1e-12);
    for (int k = 0; k < x.chain.dof(); ++k) {
      const auto& jx = x.chain.joints()[static_cast<size_t>(k)];
      const auto& jy = y.chain.joints()[static_cast<size_t>(k)];
      EXPECT_EQ(jx.name, jy.name);
      EXPECT_EQ(jx.type, jy.type);
      EXPECT_EQ(jx.link, jy.link);
      EXPECT_EQ(jx.origin.translation(), jy.origin.translation());  // translations are exact
      EXPECT_LT((jx.origin.linear() - jy.origin.linear()).norm(), 1e-12);
      EXPECT_LT((jx.axis - jy.axis).norm(), 1e-15);
      EXPECT_EQ(jx.lower, jy.lower);
      EXPECT_EQ(jx.upper, jy.upper);
      EXPECT_EQ(jx.max_velocity, jy.max_velocity);
    }
    ASSERT_EQ(x.spheres.size(), y.spheres.size());
    for (size_t s = 0; s < x.spheres.size(); ++s) {
      EXPECT_EQ(x.spheres[s].link, y.spheres[s].link);
      EXPECT_EQ(x.spheres[s].frame, y.spheres[s].frame);
      EXPECT_EQ(x.spheres[s].center + Eigen::Vector3d::Zero(), y.spheres[s].center + Eigen::Vector3d::Zero());
      EXPECT_EQ(x.spheres[s].radius, y.spheres[s].radius);
      EXPECT_EQ(x.spheres[s].margin, y.spheres[s].margin);
    }
    ASSERT_EQ(x.attached_links.size(), y.attached_links.size());
  }
  EXPECT_EQ(a.body.size(), b.body.size());
  EXPECT_EQ(a.ignored_pairs.size(), b.ignored_pairs.size());
  const sg::config::ControllerParameters& ca = a.controller;
  const sg::config::ControllerParameters& cb = b.controller;
  EXPECT_EQ(ca.rate_hz, cb.rate_hz);
  EXPECT_EQ(ca.v_max, cb.v_max);
  EXPECT_EQ(ca.alpha, cb.alpha);
  EXPECT_EQ(ca.rho, cb.rho);
  EXPECT_EQ(ca.damping, cb.damping);
  EXPECT_EQ(ca.mode, cb.mode);
  EXPECT_EQ(ca.beta_guard, cb.beta_guard);
  EXPECT_EQ(ca.guard_clearance, cb.guard_clearance);
  EXPECT_EQ(ca.nullspace, cb.nullspace);
  EXPECT_EQ(ca.all_active_pairs, cb.all_active_pairs);
  EXPECT_EQ(ca.intra_arm_pairs, cb.intra_arm_pairs);
  EXPECT_EQ(ca.body_pairs, cb.body_pairs);
  EXPECT_EQ(ca.yielding, cb.yielding);
  EXPECT_EQ(ca.yield_rule, cb.yield_rule);
  EXPECT_EQ(ca.yield_arm, cb.yield_arm);
  EXPECT_EQ(ca.yield_after, cb.yield_after);
  EXPECT_EQ(ca.yield_speed, cb.yield_speed);
}

void expectSameModel(const ControlDocument& a, const ControlDocument& b) {
  expectSameRuntimeModel(a, b);
  EXPECT_EQ(a.urdf, b.urdf);
  EXPECT_EQ(a.source_hash, b.source_hash);
  EXPECT_EQ(a.source_files, b.source_files);
  EXPECT_EQ(a.geometry, b.geometry);
  ASSERT_EQ(a.metrics.size(), b.metrics.size());
  EXPECT_EQ(a.metrics[0].gap_p95, b.metrics[0].gap_p95);
  EXPECT_EQ(a.metrics[0].fit_seconds, b.metrics[0].fit_seconds);
}

TEST(ControlYamlRoundTrip, AwkwardDoublesGiveIdenticalBytes) {
  const ControlDocument model = sg::test::syntheticModel(0);
  const std::string first = sg::config::toControlYamlText(model);
  const ControlDocument read_back = sg::config::parseControlDocument(first, "first.yaml");
  expectSameModel(model, read_back);
  const std::string second = sg::config::toControlYamlText(read_back);
  EXPECT_EQ(first, second);
  EXPECT_NE(first.find("0.30000000000000004"), std::string::npos);
  EXPECT_NE(first.find("5.0e-324"), std::string::npos);
  EXPECT_NE(first.find("robot: \"synthetic robot\""), std::string::npos);
}

TEST(ControlYamlRoundTrip, RandomModelsGiveIdenticalBytes) {
  for (unsigned seed = 1; seed <= 50; ++seed) {
    const ControlDocument model = sg::test::syntheticModel(seed);
    const std::string first = sg::config::toControlYamlText(model);
    const ControlDocument read_back = sg::config::parseControlDocument(first, "seed.yaml");
    expectSameModel(model, read_back);
    const std::string second = sg::config::toControlYamlText(read_back);
    ASSERT_EQ(first, second) << "seed " << seed;
    const std::string third = sg::config::toControlYamlText(sg::config::parseControlDocument(second, "again.yaml"));
    ASSERT_EQ(second, third) << "seed " << seed;
  }
}

TEST(ControlYamlRoundTrip, WriteThenReadTheFile) {
  sg::test::TempDir dir;
  const auto path = dir.path() / "out" / "spheres.yaml";
  const ControlDocument model = sg::test::syntheticModel(0);
  sg::config::writeControlYaml(path, model);
  const ControlDocument read_back = sg::config::readControlDocument(path);
  expectSameModel(model, read_back);
  sg::config::writeControlYaml(dir.path() / "again.yaml", read_back);
  EXPECT_EQ(sg::readFile(path), sg::readFile(dir.path() / "again.yaml"));
}

// The runtime's reader (control_yaml.h) returns the document's model without its metadata,
// and checks the metadata as strictly as the tools' reader: a file the tools would reject is
// never one a robot controller runs on.
TEST(ControlYamlRoundTrip, TheRuntimeReaderGivesTheDocumentsModel) {
  sg::test::TempDir dir;
  const auto path = dir.path() / "spheres.yaml";
  const ControlDocument document = sg::test::syntheticModel(3);
  sg::config::writeControlYaml(path, document);
  const sg::config::ControlModel model = sg::config::readControlYaml(path);
  expectSameRuntimeModel(model, sg::config::readControlDocument(path));
  expectSameRuntimeModel(model, document);

  std::string text = sg::readFile(path);
  const std::string hash_line = "source_hash: " + sg::config::yamlString(document.source_hash);
  ASSERT_NE(text.find(hash_line), std::string::npos) << text.substr(0, 400);
  text.replace(text.find(hash_line), hash_line.size(), "source_hash: \"md5:0\"");
  try {
    (void)sg::config::parseControlYaml(text, "bad_hash.yaml");
    ADD_FAILURE() << "the runtime's reader accepted a malformed source_hash";
  } catch (const sg::Error& e) {
    EXPECT_EQ(e.kind(), sg::ErrorKind::ControlYaml);
    EXPECT_NE(std::string(e.what()).find("source_hash"), std::string::npos) << e.what();
  }
}

TEST(ControlYamlRoundTrip, AccelerationLimitsRoundTripAndDefaultWhenAbsent) {
  sg::test::TempDir dir;
  ControlDocument model = sg::test::syntheticModel(0);
  std::vector<sg::kin::ChainJoint> joints = model.arms[0].chain.joints();
  joints[1].max_acceleration = 7.25;
  const sg::kin::Chain& chain = model.arms[0].chain;
  model.arms[0].chain = sg::kin::Chain(chain.baseLink(), chain.mount(), joints, chain.tipLink(), chain.tipOffset());
  const auto path = dir.path() / "limits.yaml";
  sg::config::writeControlYaml(path, model);
  const ControlDocument read_back = sg::config::readControlDocument(path);
  EXPECT_EQ(read_back.arms[0].chain.joints()[1].max_acceleration, 7.25);
  // A joint without one is written with the default, max_velocity / 0.25 s.
  const double velocity = model.arms[0].chain.joints()[0].max_velocity;
  EXPECT_DOUBLE_EQ(read_back.arms[0].chain.joints()[0].max_acceleration, velocity / 0.25);
  // A file from before acceleration limits (no max_acceleration key) reads the default.
  std::string text = sg::readFile(path);
  std::string older;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);)
    if (line.find("max_acceleration:") == std::string::npos) older += line + "\n";
  sg::writeFileAtomically(dir.path() / "older.yaml", older);
  const ControlDocument old_model = sg::config::readControlDocument(dir.path() / "older.yaml");
  EXPECT_DOUBLE_EQ(old_model.arms[0].chain.joints()[1].max_acceleration,
                   old_model.arms[0].chain.joints()[1].max_velocity / 0.25);
  // A bad value names its element.
  std::string bad = text;
  const size_t at = bad.find("max_acceleration: [");
  ASSERT_NE(at, std::string::npos);
  bad.insert(at + std::string("max_acceleration: [").size(), "-1, ");
  const size_t close = bad.find(']', at);
  const size_t last_comma = bad.rfind(',', close);
  bad.erase(last_comma, close - last_comma);  // keep dof entries
  sg::writeFileAtomically(dir.path() / "bad.yaml", bad);
  try {
    (void)sg::config::readControlDocument(dir.path() / "bad.yaml");
    FAIL() << "a negative acceleration limit was accepted";
  } catch (const sg::Error& e) {
    EXPECT_NE(std::string(e.what()).find("max_acceleration[0]"), std::string::npos) << e.what();
  }
}

TEST(ControlYamlRoundTrip, WriterRefusesAnInvalidModel) {
  sg::test::TempDir dir;
  ControlDocument model = sg::test::syntheticModel(0);
  model.arms[1].spheres[2].radius = -1;
  try {
    sg::config::writeControlYaml(dir.path() / "bad.yaml", model);
    FAIL() << "an invalid model was written";
  } catch (const sg::Error& e) {
    EXPECT_EQ(e.kind(), sg::ErrorKind::ControlYaml);
    EXPECT_NE(std::string(e.what()).find("arms.right.spheres[2].radius"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "bad.yaml"));
}

}  // namespace
