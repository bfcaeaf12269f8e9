// The secured start-up check (tools/launch/secured_start.hpp): which components a secured launch
// restarts before it flies, from what each one's Health says it has found.
#include "tools/launch/secured_start.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace swiftlet::launch {
namespace {

using Names = std::vector<std::string>;
const Names kStarted = {"plant", "mocap", "estimator", "guidance", "attitude", "recorder"};

// Every component has found every other and the launcher.
PeersSeen all_paired() {
  PeersSeen p;
  for (const auto& c : kStarted) {
    Names others = {kLauncherParticipant};
    for (const auto& o : kStarted) {
      if (o != c) others.push_back(o);
    }
    p[c] = others;
  }
  return p;
}

void lose(PeersSeen& p, const std::string& who, const std::string& whom) {
  auto& v = *p[who];
  v.erase(std::remove(v.begin(), v.end(), whom), v.end());
}

TEST(SecuredStart, NothingToRestartWhenEveryPairHasFoundEachOther) {
  EXPECT_TRUE(components_to_restart(kStarted, all_paired()).empty());
  EXPECT_EQ(describe_lost_pairs(kStarted, all_paired()), "");
}

TEST(SecuredStart, PeersBeyondTheRunDoNotMatter) {
  PeersSeen p = all_paired();
  p["guidance"]->push_back("operator-tool");
  EXPECT_TRUE(components_to_restart(kStarted, p).empty());
}

TEST(SecuredStart, ALostPairRestartsTheOneStartedLater) {
  // The case seen on 2026-12-23 (bench/run, secured rectangle): the recorder never matched
  // guidance's writers.
  PeersSeen p = all_paired();
  lose(p, "recorder", "guidance");
  lose(p, "guidance", "recorder");
  EXPECT_EQ(components_to_restart(kStarted, p), Names{"recorder"});
  EXPECT_EQ(describe_lost_pairs(kStarted, p), "guidance has not found recorder, recorder has not found guidance");
}

TEST(SecuredStart, AOneSidedLossStillRestartsTheLaterOne) {
  PeersSeen p = all_paired();
  lose(p, "plant", "estimator");  // estimator has found the plant, not the other way round
  EXPECT_EQ(components_to_restart(kStarted, p), Names{"estimator"});
  EXPECT_EQ(describe_lost_pairs(kStarted, p), "plant has not found estimator");
}

TEST(SecuredStart, OneNotHeardFromIsRestartedAloneNotThoseThatMissIt) {
  PeersSeen p = all_paired();
  p["mocap"] = std::nullopt;
  for (const auto& c : kStarted) {
    if (c != "mocap") lose(p, c, "mocap");
  }
  EXPECT_EQ(components_to_restart(kStarted, p), Names{"mocap"});
  EXPECT_EQ(describe_lost_pairs(kStarted, p), "mocap not heard from");
}

TEST(SecuredStart, OneThatHasNotFoundTheLauncherIsRestarted) {
  PeersSeen p = all_paired();
  lose(p, "plant", kLauncherParticipant);
  EXPECT_EQ(components_to_restart(kStarted, p), Names{"plant"});
  EXPECT_EQ(describe_lost_pairs(kStarted, p), "plant has not found the launcher");
}

TEST(SecuredStart, SeveralLossesRestartEachLaterSideOnceInStartOrder) {
  PeersSeen p = all_paired();
  lose(p, "recorder", "plant");
  lose(p, "attitude", "mocap");
  lose(p, "recorder", "mocap");
  EXPECT_EQ(components_to_restart(kStarted, p), (Names{"attitude", "recorder"}));
}

TEST(SecuredStart, AComponentMissingFromTheMapIsNotHeardFrom) {
  PeersSeen p = all_paired();
  p.erase("attitude");
  EXPECT_EQ(components_to_restart(kStarted, p), Names{"attitude"});
}

}  // namespace
}  // namespace swiftlet::launch
