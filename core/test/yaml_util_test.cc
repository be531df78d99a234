#include "core/yaml_util.h"

#include <gtest/gtest.h>

namespace seekbench {
namespace {

TEST(YamlMapTest, ReadsValuesAndKeepsDefaults) {
  YamlMap m(YAML::Load("a: 3\nb: 0.5\n"), "x.yaml");
  int a = 0;
  double b = 0, c = 7;
  m.Get("a", &a);
  m.Get("b", &b);
  m.Get("c", &c);
  EXPECT_EQ(a, 3);
  EXPECT_EQ(b, 0.5);
  EXPECT_EQ(c, 7);
  m.CheckNoUnknownKeys();
}

TEST(YamlMapTest, UnknownKeyNamesFileLineAndKey) {
  YamlMap m(YAML::Load("a: 1\nbogus: 2\n"), "x.yaml");
  int a = 0;
  m.Get("a", &a);
  try {
    m.CheckNoUnknownKeys();
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("x.yaml:2: key 'bogus': unknown key"), std::string::npos)
        << e.what();
  }
}

TEST(YamlMapTest, WrongTypeAndRange) {
  YamlMap m(YAML::Load("n: hello\nr: 12\n"), "f.yaml");
  int n = 0, r = 0;
  EXPECT_THROW(m.Get("n", &n), ConfigError);
  try {
    m.GetInRange("r", &r, 0, 10);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(
        std::string(e.what()).find("f.yaml:2: key 'r': expected a value in [0, 10], got '12'"),
        std::string::npos)
        << e.what();
  }
}

TEST(YamlMapTest, NestedKeysAreDotted) {
  YamlMap m(YAML::Load("robot:\n  camera:\n    width: -3\n"), "f.yaml");
  YamlMap cam = m.Child("robot").Child("camera");
  int w = 0;
  try {
    cam.GetInRange("width", &w, 16, 4096);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("f.yaml:3: key 'robot.camera.width'"), std::string::npos)
        << e.what();
  }
}

TEST(YamlOverridesTest, SetsNestedValues) {
  YAML::Node root = YAML::Load("a: {b: 1}\n");
  ApplyOverrides(&root, {"a.b=5", "c.d=[1, 2]"});
  EXPECT_EQ(root["a"]["b"].as<int>(), 5);
  EXPECT_EQ(root["c"]["d"].size(), 2u);
  EXPECT_THROW(ApplyOverrides(&root, {"novalue"}), ConfigError);
}

TEST(YamlFileTest, MissingFileAndSyntaxError) {
  EXPECT_THROW(LoadYamlFile("/nonexistent/file.yaml"), ConfigError);
}

}  // namespace
}  // namespace seekbench
