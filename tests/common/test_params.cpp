#include "common/params.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>

#include <cstdio>
#include <fstream>

namespace {

using swiftlet::params::ParamError;

struct Inner {
  double k = 1.0;
  template <class V>
  void visit(V& v) {
    v.number("k", k, 0.0, 10.0, "1/s, gain");
  }
};

struct Demo {
  double rate_hz = 512.0;
  int substeps = 4;
  bool enabled = true;
  std::string mode = "truth";
  std::string file = "a.yaml";
  Eigen::Vector3d p{0.0, 0.0, 0.0};
  Inner inner;
  double lo = 0.0;
  double hi = 1.0;

  template <class V>
  void visit(V& v) {
    v.number("rate_hz", rate_hz, 1.0, 1000.0, "Hz, loop rate");
    v.number("substeps", substeps, 1, 16, "steps per tick");
    v.flag("enabled", enabled, "on/off");
    v.choice("mode", mode, {"truth", "estimator"}, "attitude source");
    v.text("file", file, "a path");
    v.vector("p", p, -5.0, 5.0, "m, position");
    v.group("inner", inner);
    v.number("lo", lo, -10.0, 10.0, "lower bound");
    v.number("hi", hi, -10.0, 10.0, "upper bound");
  }
  std::string validate() const { return lo < hi ? "" : "key 'lo' must be below key 'hi'"; }
};

std::string error_of(const std::string& yaml) {
  Demo d;
  try {
    swiftlet::params::apply_yaml(d, YAML::Load(yaml), "test.yaml");
  } catch (const ParamError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

TEST(Params, DefaultsAreValid) { EXPECT_TRUE(swiftlet::params::valid(Demo{})); }

TEST(Params, LoadsEveryKind) {
  Demo d;
  swiftlet::params::apply_yaml(
      d, YAML::Load("{rate_hz: 100, substeps: 2, enabled: false, mode: estimator, file: b.yaml, p: [1, 2, 3], "
                    "inner: {k: 2.5}}"),
      "test.yaml");
  EXPECT_EQ(d.rate_hz, 100.0);
  EXPECT_EQ(d.substeps, 2);
  EXPECT_FALSE(d.enabled);
  EXPECT_EQ(d.mode, "estimator");
  EXPECT_EQ(d.file, "b.yaml");
  EXPECT_EQ(d.p, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(d.inner.k, 2.5);
}

TEST(Params, UnknownKeyNamesFileKeyAndKnownKeys) {
  const auto e = error_of("{rate_hz: 100, rat_hz: 3}");
  EXPECT_TRUE(contains(e, "test.yaml")) << e;
  EXPECT_TRUE(contains(e, "unknown key 'rat_hz'")) << e;
  EXPECT_TRUE(contains(e, "rate_hz")) << e;
  EXPECT_TRUE(contains(error_of("{inner: {kk: 1}}"), "unknown key 'inner.kk'"));
}

TEST(Params, WrongTypeNamesKeyValueAndRange) {
  auto e = error_of("{rate_hz: fast}");
  EXPECT_TRUE(contains(e, "test.yaml: key 'rate_hz': value 'fast' is not a number")) << e;
  EXPECT_TRUE(contains(e, "[1, 1000]")) << e;
  EXPECT_TRUE(contains(error_of("{substeps: 2.5}"), "is not an integer"));
  EXPECT_TRUE(contains(error_of("{enabled: maybe}"), "is not a boolean"));
  EXPECT_TRUE(contains(error_of("{p: [1, 2]}"), "is not a list of 3 numbers"));
  EXPECT_TRUE(contains(error_of("{p: [1, x, 2]}"), "element 1"));
  EXPECT_TRUE(contains(error_of("{rate_hz: [1]}"), "is not a number"));
}

TEST(Params, OutOfRangeNamesKeyValueAndRange) {
  auto e = error_of("{rate_hz: 5000}");
  EXPECT_TRUE(contains(e, "test.yaml: key 'rate_hz': value 5000 is out of range; allowed: [1, 1000] (Hz, loop rate)")) << e;
  EXPECT_TRUE(contains(error_of("{inner: {k: -1}}"), "key 'inner.k': value -1 is out of range"));
  EXPECT_TRUE(contains(error_of("{p: [0, 0, 9]}"), "element 2 = 9 is out of range"));
  EXPECT_TRUE(contains(error_of("{rate_hz: .nan}"), "out of range"));
}

TEST(Params, ChoiceListsAllowedValues) {
  const auto e = error_of("{mode: magic}");
  EXPECT_TRUE(contains(e, "key 'mode': value 'magic' is not allowed; allowed: truth, estimator")) << e;
}

TEST(Params, CrossFieldValidation) {
  EXPECT_TRUE(contains(error_of("{lo: 2, hi: 1}"), "key 'lo' must be below key 'hi'"));
}

TEST(Params, ErrorLeavesParamsUnchanged) {
  Demo d;
  EXPECT_THROW(swiftlet::params::apply_yaml(d, YAML::Load("{rate_hz: 100, substeps: 99}"), "x"), ParamError);
  EXPECT_EQ(d.rate_hz, 512.0);
}

TEST(Params, AssignmentOverrides) {
  Demo d;
  swiftlet::params::apply_assignment(d, "inner.k=3");
  swiftlet::params::apply_assignment(d, "p=[1, 1, 1]");
  EXPECT_EQ(d.inner.k, 3.0);
  EXPECT_EQ(d.p, Eigen::Vector3d(1, 1, 1));
  EXPECT_THROW(swiftlet::params::apply_assignment(d, "novalue"), ParamError);
  try {
    swiftlet::params::apply_assignment(d, "bogus=1");
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_TRUE(contains(e.what(), "--set: unknown key 'bogus'")) << e.what();
  }
}

TEST(Params, FileErrorsNameTheFile) {
  Demo d;
  try {
    swiftlet::params::load_file(d, "/nonexistent/params.yaml");
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_TRUE(contains(e.what(), "/nonexistent/params.yaml: cannot open")) << e.what();
  }
  const std::string path = ::testing::TempDir() + "/bad_params.yaml";
  std::ofstream(path) << "rate_hz: [unclosed\n";
  try {
    swiftlet::params::load_file(d, path);
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_TRUE(contains(e.what(), path + ": not valid YAML")) << e.what();
  }
  std::remove(path.c_str());
}

TEST(Params, DumpRoundTrips) {
  Demo d;
  d.inner.k = 7.0;
  d.p = Eigen::Vector3d(1, 2, 3);
  const YAML::Node dumped = swiftlet::params::dump(d);
  EXPECT_EQ(dumped["inner"]["k"].as<double>(), 7.0);
  Demo e;
  swiftlet::params::apply_yaml(e, dumped, "dump");
  EXPECT_EQ(e.inner.k, 7.0);
  EXPECT_EQ(e.p, d.p);
  EXPECT_EQ(e.mode, d.mode);
}

}  // namespace
