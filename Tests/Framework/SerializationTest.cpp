#include "Framework/Blackboard.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "Representations/Infrastructure/Image.h"
#include "Representations/Modeling/RobotPose.h"
#include "TestModules.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

using namespace tessera;

TEST(Serialization, RepresentationRoundTripsThroughJsonAndMessagePack)
{
  RobotPose pose;
  pose.pose = Pose2f(0.5f, 1.25f, -2.f);
  pose.covariance(0, 1) = 0.125f;
  pose.isValid = true;
  pose.validity = 0.75f;
  pose.timestamp = 12.5;

  const nlohmann::json json = pose;
  EXPECT_EQ(json["pose"]["translation"], nlohmann::json({1.25, -2.0}));
  for(const nlohmann::json& copy : {json, nlohmann::json::from_msgpack(nlohmann::json::to_msgpack(json))})
  {
    const RobotPose back = copy.get<RobotPose>();
    EXPECT_EQ(back.pose.translation, pose.pose.translation);
    EXPECT_EQ(back.pose.rotation, pose.pose.rotation);
    EXPECT_EQ(back.covariance, pose.covariance);
    EXPECT_EQ(back.isValid, pose.isValid);
    EXPECT_EQ(back.validity, pose.validity);
    EXPECT_EQ(back.timestamp, pose.timestamp);
  }
}

TEST(Serialization, MissingKeysKeepDefaults)
{
  const FieldDimensions field = nlohmann::json{{"fieldLength", 9.0}}.get<FieldDimensions>();
  EXPECT_FLOAT_EQ(field.fieldLength, 9.f);
  EXPECT_FLOAT_EQ(field.fieldWidth, FieldDimensions{}.fieldWidth);
}

TEST(Serialization, ImagePixelsAreOneBinaryBlob)
{
  Image image;
  image.resize(4, 2);
  for(std::size_t i = 0; i < image.yuyv.size(); ++i)
    image.yuyv[i] = static_cast<std::uint8_t>(i * 7);
  const std::vector<std::uint8_t> packed = nlohmann::json::to_msgpack(nlohmann::json(image));
  // 16 pixel bytes plus a small header: a binary blob, not an array of 16 numbers.
  EXPECT_LT(packed.size(), 16u + 80u);
  const Image back = nlohmann::json::from_msgpack(packed).get<Image>();
  EXPECT_EQ(back.yuyv, image.yuyv);
  EXPECT_EQ(back.width, 4);
  EXPECT_EQ(back.y(1, 1), image.yuyv[(1 * 4 + 1) * 2]);
  EXPECT_EQ(back.u(1, 1), image.yuyv[(1 * 4 + 0) * 2 + 1]);
  EXPECT_EQ(back.v(1, 1), image.yuyv[(1 * 4 + 0) * 2 + 3]);
}

TEST(Serialization, ImageWithWrongSizeIsRejected)
{
  nlohmann::json json = Image{};
  json["width"] = 2;
  json["height"] = 2;
  EXPECT_THROW(json.get<Image>(), std::invalid_argument);
}

TEST(Serialization, IsometryRoundTrip)
{
  const Eigen::Isometry3f t = Eigen::Translation3f(1, 2, 3) * Eigen::AngleAxisf(0.3f, Eigen::Vector3f::UnitZ());
  const Eigen::Isometry3f back = nlohmann::json(t).get<Eigen::Isometry3f>();
  EXPECT_TRUE(back.isApprox(t));
  EXPECT_EQ(nlohmann::json(t)[3], 1.0);
}

TEST(Serialization, BlackboardEntriesSerializeByName)
{
  Blackboard blackboard;
  blackboard.provide<Trace>().ran = {"a", "b"};
  const nlohmann::json json = blackboard.entry("Trace").toJson();
  EXPECT_EQ(json["ran"], nlohmann::json({"a", "b"}));
  blackboard.entry("Trace").fromJson({{"ran", {"c"}}});
  EXPECT_EQ(blackboard.get<Trace>().ran, std::vector<std::string>{"c"});
}
