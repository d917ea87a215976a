// The SRDF writer: MoveIt's reasons for ours, one line per unordered pair, escaped names.
#include <gtest/gtest.h>

#include "sphereguard/common/error.h"
#include "sphereguard/config/srdf.h"

namespace sg::config {
namespace {

TEST(Srdf, ReasonsAreMoveItsAndUnknownOnesAreRefused) {
  EXPECT_EQ(moveitReason("adjacent"), "Adjacent");
  EXPECT_EQ(moveitReason("default"), "Default");
  EXPECT_EQ(moveitReason("always"), "Always");
  EXPECT_EQ(moveitReason("never"), "Never");
  EXPECT_EQ(moveitReason("always_near"), "Never");  // near, never touching: no collision to check
  EXPECT_EQ(moveitReason("user"), "User");
  EXPECT_THROW(moveitReason("sometimes"), Error);
}

TEST(Srdf, OnePairPerLineOrderedAndEscaped) {
  const std::string text = srdfText("r&d", {{"b", "a", "Never"}, {"a", "b", "Adjacent"}, {"a", "c<1>", "Default"},
                                            {"x", "x", "Adjacent"}},
                                    "why");
  EXPECT_EQ(text,
            "<?xml version=\"1.0\"?>\n"
            "<!-- why -->\n"
            "<robot name=\"r&amp;d\">\n"
            "  <disable_collisions link1=\"a\" link2=\"b\" reason=\"Never\"/>\n"
            "  <disable_collisions link1=\"a\" link2=\"c&lt;1&gt;\" reason=\"Default\"/>\n"
            "</robot>\n");
}

}  // namespace
}  // namespace sg::config
