// The spellings the modules exchange: each enum's names are unique and read back to their value.
#include "shadowbench/vocabulary/exit_codes.h"
#include "shadowbench/vocabulary/names.h"

#include <gtest/gtest.h>

#include <set>

namespace sb {
namespace {

template <class E>
void expectRoundTrip(const std::vector<EnumName<E>>& table) {
  std::set<std::string_view> names;
  std::set<E> values;
  for (const auto& e : table) {
    EXPECT_TRUE(names.insert(e.name).second) << e.name;
    EXPECT_TRUE(values.insert(e.value).second) << e.name;
    EXPECT_EQ(toString(e.value), e.name);
  }
}

TEST(Names, TablesAreOneToOne) {
  expectRoundTrip(bufferNames());
  expectRoundTrip(regionNames());
  expectRoundTrip(passTable());
  EXPECT_EQ(passNames().size(), passTable().size());
  // The table runs in the order a frame runs the passes, which is the enum's order (reports sort by it).
  for (size_t i = 0; i < passTable().size(); ++i) EXPECT_EQ(static_cast<size_t>(passTable()[i].value), i);
  EXPECT_EQ(findPass("shadows"), Pass::Shadows);
  EXPECT_FALSE(findPass("shadow").has_value());
}

TEST(Names, ChannelsKeepTheirSpelling) {
  // These strings are in every cached reference EXR and every frame a user has kept: changing one is
  // a format change, not a refactoring.
  EXPECT_EQ(channelName(LightChannel::Visibility, 0), "V.0");
  EXPECT_EQ(channelName(LightChannel::StdError, 2), "V_stderr.2");
  EXPECT_EQ(channelName(LightChannel::HitT, 1), "hitT.1");
  EXPECT_EQ(channelName(LightChannel::Rays, 3), "rays.3");
  EXPECT_EQ(channelName(LightChannel::Denoised, 0), "denoised.0");
  EXPECT_EQ(channelName(LightChannel::Culled, 1), "culled.1");
  EXPECT_EQ(channelName(VectorChannel::Normal, 0), "N.X");
  EXPECT_EQ(channelName(VectorChannel::Position, 2), "P.Z");
  EXPECT_EQ(channelName(VectorChannel::Motion, 1), "motion.Y");
  EXPECT_EQ(bufferChannel(BufferName::Visibility), LightChannel::Visibility);
  EXPECT_EQ(bufferChannel(BufferName::Denoised), LightChannel::Denoised);
  EXPECT_FALSE(bufferChannel(BufferName::Final).has_value());
}

TEST(Names, VerdictsReadBack) {
  for (ControlVerdict v : {ControlVerdict::FailsAsExpected, ControlVerdict::Passed, ControlVerdict::Inconclusive, ControlVerdict::Error})
    EXPECT_EQ(parseControlVerdict(toString(v)), v);
  EXPECT_FALSE(parseControlVerdict("pass").has_value());
  EXPECT_STREQ(toString(Status::Inconclusive), "inconclusive");
  EXPECT_STREQ(toString(Verdict::Skipped), "skipped");
}

TEST(Names, ExitCodesAreTheDocumentedOnes) {
  EXPECT_EQ(kExitOk, 0);
  EXPECT_EQ(kExitGateFailed, 1);
  EXPECT_EQ(kExitBadInput, 2);
  EXPECT_EQ(kExitScenarioError, 3);
  EXPECT_EQ(kExitInconclusive, 4);
}

}  // namespace
}  // namespace sb
