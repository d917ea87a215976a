// Every file of malformed/ breaks valid_minimal.yaml in one place; each must be rejected
// with sg::Error(ControlYaml) naming the file, the line and the element path.
#include <gtest/gtest.h>

#include <string>

#include "sphereguard/common/error.h"
#include "sphereguard/config/control_yaml.h"
#include "support/test_support.h"

namespace {

const std::filesystem::path kDir = sg::test::sourceDir() / "tests/config";

struct MalformedCase {
  const char* file;
  int line;
  const char* element;  // exact element path
  const char* what;     // substring of the explanation
};

const MalformedCase kCases[] = {
    {"wrong_version", 3, "version", "unsupported version 2"},
    {"wrong_format", 2, "format", "unsupported format 'curobo-spheres'"},
    {"unknown_key", 17, "arms.left.gain", "unknown key"},
    {"missing_key", 11, "arms.left.tip_link", "missing"},
    {"wrong_type", 16, "arms.left.dof", "must be an integer, got 'three'"},
    {"nan_radius", 40, "arms.left.spheres[1].radius", "NaN"},
    {"negative_radius", 41, "arms.left.spheres[2].radius", "must be > 0"},
    {"zero_radius", 39, "arms.left.spheres[0].radius", "must be > 0"},
    {"negative_margin", 42, "arms.left.spheres[3].margin", "must be >= 0"},
    {"inf_center", 40, "arms.left.spheres[1].center[1]", "must be finite"},
    {"frame_out_of_range", 41, "arms.left.spheres[2].frame", "out of range: arm 'left' has frames 0..3"},
    {"frame_mismatch", 40, "arms.left.spheres[1].frame", "is on frame 2 of arm 'left', not 1"},
    {"joint_count_mismatch", 35, "arms.left.max_velocity", "has 2 entries but must have 3"},
    {"joints_vs_dof", 18, "arms.left.joints", "has 3 entries but must have 4"},
    {"unknown_controller_mode", 53, "controller.mode", "unknown controller mode 'aggressive'"},
    {"syntax_error", 49, "(syntax)", "malformed YAML"},
    {"sphere_link_not_in_chain", 40, "arms.left.spheres[1].link", "'right_link2' is not in arm 'left'"},
    {"unknown_joint_type", 29, "arms.left.joints[2].type", "unknown joint type 'ball'"},
    {"lower_above_upper", 34, "arms.left.upper[1]", "must be >= lower[1]"},
    {"finite_limit_required", 33, "arms.left.lower[0]", "must be finite"},
    {"quoted_number", 39, "arms.left.spheres[0].radius", "must be a number"},
    {"unknown_ignored_link", 50, "ignored_pairs[1].link_a", "unknown link 'forarm_link'"},
    {"duplicate_key", 17, "arms.left.dof", "duplicate key"},
    {"zero_axis", 27, "arms.left.joints[1].axis", "zero vector"},
    {"body_link_not_listed", 47, "body.spheres[0].link", "not listed in body.links"},
    {"bad_hash", 6, "source_hash", "64 lower-case hex digits"},
    {"velocity_not_positive", 35, "arms.left.max_velocity[1]", "must be > 0"},
    {"vector_length", 41, "arms.left.spheres[2].center", "list of 3 numbers"},
    {"beta_guard_range", 54, "controller.beta_guard", "(0, 1]"},
    {"bool_type", 54, "controller.body_pairs", "true or false"},
    {"unknown_yield_rule", 54, "controller.yield_rule",
     "unknown yield rule 'politest' (expected priority, nearer_target or frees_sooner)"},
    {"yield_arm_not_an_arm", 54, "controller.yield_arm", "'right' is not an arm (the arms are: left)"},
    {"yield_after_not_positive", 54, "controller.yield_after", "must be > 0"},
    {"nullspace_both_names", 55, "controller.null_space_repulsion", "older name of nullspace"},
};

TEST(ControlYamlMalformed, TheValidBaseIsAccepted) {
  const auto model = sg::config::readControlYaml(kDir / "valid_minimal.yaml");
  ASSERT_EQ(model.arms.size(), 1u);
  EXPECT_EQ(model.arms[0].chain.dof(), 3);
  EXPECT_EQ(model.arms[0].spheres.size(), 4u);
  EXPECT_TRUE(std::isinf(model.arms[0].chain.joints()[2].upper));
  EXPECT_EQ(model.body.size(), 1u);
  EXPECT_EQ(model.ignored_pairs.size(), 2u);
  // Controller keys absent from the file take their documented defaults.
  EXPECT_EQ(model.controller.v_max, 0.25);
  EXPECT_EQ(model.controller.alpha, 6.0);
  EXPECT_EQ(model.controller.beta_guard, 0.3);
}

TEST(ControlYamlMalformed, EveryCaseFileIsTested) {
  size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kDir / "malformed")) {
    ++files;
    bool listed = false;
    for (const auto& c : kCases) listed = listed || entry.path().stem() == c.file;
    EXPECT_TRUE(listed) << entry.path() << " has no expectation";
  }
  EXPECT_EQ(files, std::size(kCases));
  EXPECT_GE(files, 12u);
}

class MalformedFile : public testing::TestWithParam<MalformedCase> {};

TEST_P(MalformedFile, IsRejectedWithFileLineAndElement) {
  const MalformedCase& c = GetParam();
  const std::filesystem::path path = kDir / "malformed" / (std::string(c.file) + ".yaml");
  try {
    sg::config::readControlYaml(path);
    FAIL() << path << " was accepted";
  } catch (const sg::Error& e) {
    EXPECT_EQ(e.kind(), sg::ErrorKind::ControlYaml);
    const std::string message = e.what();
    const std::string prefix = path.string() + ": line " + std::to_string(c.line) + ": " + c.element + ": ";
    EXPECT_EQ(message.substr(0, prefix.size()), prefix) << message;
    EXPECT_NE(message.find(c.what), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, MalformedFile, testing::ValuesIn(kCases),
                         [](const testing::TestParamInfo<MalformedCase>& info) { return std::string(info.param.file); });

TEST(ControlYamlMalformed, EmptyAndNonMapDocumentsAreRejected) {
  for (const char* text : {"", "just a string", "- 1\n- 2\n", "format: sphereguard-control-points\n---\nother: 1\n"}) {
    try {
      sg::config::parseControlYaml(text, "x.yaml");
      FAIL() << "accepted: " << text;
    } catch (const sg::Error& e) {
      EXPECT_EQ(e.kind(), sg::ErrorKind::ControlYaml);
      EXPECT_EQ(std::string(e.what()).rfind("x.yaml: line ", 0), 0u) << e.what();
    }
  }
}

TEST(ControlYamlMalformed, MissingFileIsAnIoError) {
  try {
    sg::config::readControlYaml(kDir / "malformed" / "does_not_exist.yaml");
    FAIL();
  } catch (const sg::Error& e) {
    EXPECT_EQ(e.kind(), sg::ErrorKind::Io);
  }
}

}  // namespace
