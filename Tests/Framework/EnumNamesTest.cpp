// The strict mapping of enumerations to JSON: names both ways, and anything else an error
// that lists the names allowed and, once inside a struct or a file, names the key and file.
#include "Framework/Config.h"
#include "Framework/Representation.h"
#include "TempConfig.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace tessera
{
enum class TestShape
{
  square,
  round,
  twoWords
};
TESSERA_ENUM(TestShape, {TestShape::square, "square"}, {TestShape::round, "round"}, {TestShape::twoWords, "two words"})

struct TestShapes
{
  TestShape shape = TestShape::square;
  std::vector<TestShape> more;
  struct Inner
  {
    TestShape shape = TestShape::round;
  } inner;

  void validate() const {}
};
TESSERA_SERIALIZE(TestShapes::Inner, shape)
TESSERA_SERIALIZE(TestShapes, shape, more, inner)
} // namespace tessera

using namespace tessera;
using ::testing::HasSubstr;

namespace
{
/** The ValueError that reading `j` as T throws, as "key|problem". */
template <typename T> std::string valueErrorOf(const nlohmann::json& j)
{
  try
  {
    j.get<T>();
  }
  catch(const ValueError& e)
  {
    return e.key() + "|" + e.problem();
  }
  return "no error";
}
} // namespace

TEST(EnumNames, ValuesAreWrittenAndReadByName)
{
  EXPECT_EQ(nlohmann::json(TestShape::round), "round");
  EXPECT_EQ(nlohmann::json(TestShape::twoWords), "two words");
  EXPECT_EQ(nlohmann::json("two words").get<TestShape>(), TestShape::twoWords);
  EXPECT_STREQ(enumName(TestShape::square), "square");
  EXPECT_EQ(enumFromName<TestShape>("round"), TestShape::round);
  EXPECT_EQ(enumFromName<TestShape>("Round"), std::nullopt);
  EXPECT_EQ(enumNameList<TestShape>(), R"("square", "round", "two words")");

  // Through a struct, JSON and MessagePack (what a log holds) give the value back.
  TestShapes shapes;
  shapes.shape = TestShape::twoWords;
  shapes.more = {TestShape::round, TestShape::square};
  shapes.inner.shape = TestShape::square;
  const nlohmann::json j = shapes;
  EXPECT_EQ(j.dump(), R"({"inner":{"shape":"square"},"more":["round","square"],"shape":"two words"})");
  const TestShapes back = nlohmann::json::from_msgpack(nlohmann::json::to_msgpack(j)).get<TestShapes>();
  EXPECT_EQ(back.shape, TestShape::twoWords);
  EXPECT_EQ(back.more, shapes.more);
  EXPECT_EQ(back.inner.shape, TestShape::square);
}

TEST(EnumNames, AnythingButANameIsAnErrorListingTheNames)
{
  // nlohmann's NLOHMANN_JSON_SERIALIZE_ENUM would give TestShape::square for all of these.
  EXPECT_EQ(valueErrorOf<TestShape>("hexagon"), R"(|expected one of "square", "round", "two words", got "hexagon")");
  EXPECT_EQ(valueErrorOf<TestShape>("Square"), R"(|expected one of "square", "round", "two words", got "Square")");
  EXPECT_EQ(valueErrorOf<TestShape>(0), R"(|expected one of "square", "round", "two words", got 0)");
  EXPECT_THROW(enumName(static_cast<TestShape>(7)), std::logic_error);
}

TEST(EnumNames, AnErrorInsideAStructNamesTheKeyPath)
{
  EXPECT_EQ(valueErrorOf<TestShapes>({{"shape", "oval"}}),
            R"(shape|expected one of "square", "round", "two words", got "oval")");
  EXPECT_EQ(valueErrorOf<TestShapes>({{"inner", {{"shape", "oval"}}}}),
            R"(inner.shape|expected one of "square", "round", "two words", got "oval")");
  EXPECT_THAT(valueErrorOf<TestShapes>({{"more", {"round", "oval"}}}), HasSubstr("more|"));
  // Missing keys keep their defaults.
  EXPECT_EQ(nlohmann::json::object().get<TestShapes>().inner.shape, TestShape::round);
}

TEST(EnumNames, AnUnknownNameInAFileNamesTheFileTheKeyAndTheNames)
{
  TempConfig dir;
  const auto file = dir.write("testShapes.json", R"({"inner": {"shape": "oval"}})");
  TestShapes shapes;
  try
  {
    Config::fromRoot(dir.root).loadInto("testShapes", shapes);
    FAIL() << "expected a ConfigError";
  }
  catch(const ConfigError& e)
  {
    EXPECT_EQ(std::string(e.what()),
              file.string() + R"(: key 'inner.shape': expected one of "square", "round", "two words", got "oval")");
  }
  dir.write("testShapes.json", R"({"shape": "two words", "more": ["round"]})");
  Config::fromRoot(dir.root).loadInto("testShapes", shapes);
  EXPECT_EQ(shapes.shape, TestShape::twoWords);
  EXPECT_EQ(shapes.more, std::vector<TestShape>{TestShape::round});
}
