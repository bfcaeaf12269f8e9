// Every type on the flight path can go by data sharing: Fast DDS 2.9 sends a keyed or unbounded
// type through a transport instead, which between processes of one host was UDP loopback.
#include "common/messages.hpp"

#include <gtest/gtest.h>

namespace swiftlet {
namespace {

template <class T>
void expect_data_sharing_capable() {
  typename TypeSupportOf<T>::type support;
  EXPECT_TRUE(support.is_bounded()) << TypeSupportOf<T>::name;
  EXPECT_FALSE(support.m_isGetKeyDefined) << TypeSupportOf<T>::name << " is keyed";
  EXPECT_GT(support.m_typeSize, 4u) << TypeSupportOf<T>::name;
}

TEST(MessageTypes, EveryPipelineTypeIsBoundedAndUnkeyed) {
  expect_data_sharing_capable<msg::GroundTruth>();
  expect_data_sharing_capable<msg::ImuSample>();
  expect_data_sharing_capable<msg::MocapPose>();
  expect_data_sharing_capable<msg::StateEstimate>();
  expect_data_sharing_capable<msg::AttitudeSetpoint>();
  expect_data_sharing_capable<msg::GuidanceStatus>();
  expect_data_sharing_capable<msg::MotorCommand>();
  expect_data_sharing_capable<msg::Flightplan>();
  expect_data_sharing_capable<msg::Health>();
  expect_data_sharing_capable<msg::Clock>();
  expect_data_sharing_capable<msg::StepDone>();
}

}  // namespace
}  // namespace swiftlet
