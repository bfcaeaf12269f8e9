// The registry's access table per process, and the governance and permissions XML made from it.
#include "common/topic_access.hpp"
#include "common/topics.hpp"
#include "tools/keys/keystore.hpp"
#include "tools/keys/security_documents.hpp"
#include "tools/launch/scenario.hpp"
#include "common/paths.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <regex>
#include <set>

namespace swiftlet {
namespace {

bool has(const std::vector<std::string>& v, const std::string& x) { return std::find(v.begin(), v.end(), x) != v.end(); }

// Every kind that may publish `topic`.
std::set<std::string> writers_of(const std::string& topic) {
  std::set<std::string> out;
  for (const char* k : kProcessKinds) {
    if (has(topic_access(k, k).publish, topic)) out.insert(k);
  }
  return out;
}

TEST(TopicAccess, OnlyTheOwnerWritesEachPipelineCommand) {
  EXPECT_EQ(writers_of(topics::kAttitudeSetpoint.name), (std::set<std::string>{"guidance"}));
  EXPECT_EQ(writers_of(topics::kMotorCommand.name), (std::set<std::string>{"attitude"}));
  EXPECT_EQ(writers_of(topics::kState.name), (std::set<std::string>{"estimator"}));
  EXPECT_EQ(writers_of(topics::kMocapPose.name), (std::set<std::string>{"mocap", "natnet"}));
  EXPECT_EQ(writers_of(topics::kFlightplan.name), (std::set<std::string>{"launcher", "operator"}));
  EXPECT_EQ(writers_of(topics::kParamRequest.name), (std::set<std::string>{"launcher", "operator"}));
}

TEST(TopicAccess, TheEstimatorWritesItsStateItsHealthAndItsParamRepliesOnly) {
  const TopicAccess a = topic_access("estimator", "standby");
  EXPECT_EQ(a.publish, (std::vector<std::string>{"estimator/state", "param/reply", "sim/step_done", "standby/health"}));
  EXPECT_EQ(a.subscribe, (std::vector<std::string>{"sensors/imu", "mocap/pose", "param/request", "sim/clock"}));
}

TEST(TopicAccess, TheOperatorReadsEveryRecordedTopicAndWritesOnlyCommands) {
  const TopicAccess a = topic_access("operator", "operator");
  EXPECT_EQ(a.publish, (std::vector<std::string>{"mission/flightplan", "param/request"}));
  topics::for_each([&](const auto& t) {
    if (!t.recorded) return;
    const std::string name = std::string(t.name) == topics::kHealth.name ? "*/health" : t.name;
    EXPECT_TRUE(has(a.subscribe, name)) << name;
  });
  EXPECT_FALSE(has(a.subscribe, topics::kClock.name));
}

TEST(TopicAccess, UnknownKindIsRefusedWithTheAllowedOnes) {
  try {
    topic_access("rogue", "x");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'rogue' is no kind of process; allowed: plant, mocap"), std::string::npos);
  }
}

// The topics of one element (publish or subscribe) of a permissions document.
std::vector<std::string> listed(const std::string& xml, const std::string& element) {
  const auto begin = xml.find("<" + element + ">");
  if (begin == std::string::npos) return {};
  const auto end = xml.find("</" + element + ">", begin);
  const std::string part = xml.substr(begin, end - begin);
  std::vector<std::string> out;
  const std::regex topic("<topic>([^<]*)</topic>");
  for (auto it = std::sregex_iterator(part.begin(), part.end(), topic); it != std::sregex_iterator(); ++it) {
    out.push_back((*it)[1]);
  }
  return out;
}

TEST(PermissionsXml, GrantsExactlyTheTableAndDeniesTheRest) {
  const auto access = topic_access("guidance", "guidance");
  const std::string xml = keys::permissions_xml("guidance", access, {"2026-01-01T00:00:00", "2027-01-01T00:00:00"});
  EXPECT_NE(xml.find("<grant name=\"guidance\">"), std::string::npos);
  EXPECT_NE(xml.find("<subject_name>CN=guidance</subject_name>"), std::string::npos);
  EXPECT_NE(xml.find("<not_before>2026-01-01T00:00:00</not_before>"), std::string::npos);
  EXPECT_NE(xml.find("<not_after>2027-01-01T00:00:00</not_after>"), std::string::npos);
  EXPECT_NE(xml.find("<min>0</min><max>232</max>"), std::string::npos);
  EXPECT_NE(xml.find("<default>DENY</default>"), std::string::npos);
  EXPECT_EQ(listed(xml, "publish"), access.publish);
  EXPECT_EQ(listed(xml, "subscribe"), access.subscribe);
  EXPECT_TRUE(has(listed(xml, "publish"), "guidance/attitude_setpoint"));
  EXPECT_FALSE(has(listed(xml, "publish"), "attitude/motor_command"));
  EXPECT_EQ(xml.find("<deny_rule>"), std::string::npos);
}

TEST(PermissionsXml, MocapMayNotWriteCommandsOrParamRequests) {
  const std::string xml = keys::permissions_xml("mocap", topic_access("mocap", "mocap"), {"a", "b"});
  const auto pub = listed(xml, "publish");
  for (const char* t : {"attitude/motor_command", "guidance/attitude_setpoint", "param/request", "mission/flightplan"}) {
    EXPECT_FALSE(has(pub, t)) << t;
  }
  EXPECT_TRUE(has(pub, "mocap/pose"));
  EXPECT_TRUE(has(pub, "mocap/health"));
}

TEST(GovernanceXml, RefusesTheUnauthenticatedAndProtectsEverything) {
  const std::string xml = keys::governance_xml();
  EXPECT_NE(xml.find("<allow_unauthenticated_participants>false</allow_unauthenticated_participants>"), std::string::npos);
  EXPECT_NE(xml.find("<enable_join_access_control>true</enable_join_access_control>"), std::string::npos);
  EXPECT_NE(xml.find("<discovery_protection_kind>ENCRYPT</discovery_protection_kind>"), std::string::npos);
  EXPECT_NE(xml.find("<liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>"), std::string::npos);
  // Every rule: access control both ways, data encrypted; the catch-all last.
  const std::regex rule("<topic_rule>[\\s\\S]*?</topic_rule>");
  int rules = 0;
  std::string last;
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), rule); it != std::sregex_iterator(); ++it, ++rules) {
    last = it->str();
    EXPECT_NE(last.find("<enable_read_access_control>true"), std::string::npos);
    EXPECT_NE(last.find("<enable_write_access_control>true"), std::string::npos);
    EXPECT_NE(last.find("<data_protection_kind>ENCRYPT"), std::string::npos);
  }
  EXPECT_EQ(rules, 7);
  EXPECT_NE(last.find("<topic_expression>*</topic_expression>"), std::string::npos);
}

TEST(GovernanceXml, SignedPipelineSignsOnlyThe512HzTopics) {
  const std::string xml = keys::governance_xml(keys::PipelineProtection::Sign);
  const std::regex rule("<topic_expression>([^<]*)</topic_expression>[\\s\\S]*?<data_protection_kind>([A-Z]+)<");
  std::map<std::string, std::string> kind;
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), rule); it != std::sregex_iterator(); ++it) {
    kind[(*it)[1]] = (*it)[2];
  }
  EXPECT_EQ(kind["attitude/motor_command"], "SIGN");
  EXPECT_EQ(kind["sensors/imu"], "SIGN");
  EXPECT_EQ(kind["mocap/pose"], "");  // the 120 Hz mocap falls to the catch-all
  EXPECT_EQ(kind["*"], "ENCRYPT");
}

TEST(KeystoreIdentities, RectangleGetsEveryComponentTheRecorderTheLauncherAndTheOperator) {
  const auto s = launch::load_scenario(deploy_dir() + "/scenarios/rectangle.yaml");
  std::vector<std::string> names;
  for (const auto& id : keys::identities_of(s)) names.push_back(id.enclave + ":" + id.kind);
  EXPECT_EQ(names, (std::vector<std::string>{"plant:plant", "mocap:mocap", "estimator:estimator", "guidance:guidance",
                                             "attitude:attitude", "recorder:recorder", "launcher:launcher",
                                             "operator:operator"}));
}

TEST(KeystoreIdentities, AStandbyIsItsExecutablesKind) {
  const auto s = launch::load_scenario(deploy_dir() + "/scenarios/hot-standby.yaml");
  bool standby = false;
  for (const auto& id : keys::identities_of(s)) {
    if (id.enclave != id.kind && id.kind != "operator") {
      EXPECT_TRUE(is_process_kind(id.kind)) << id.enclave;
      standby = true;
    }
  }
  EXPECT_TRUE(standby);
}

}  // namespace
}  // namespace swiftlet
