// The output vocabulary: RFC 4180 CSV fields and the one JSON pose / number encoding.
#include "test_support.hpp"

#include <graspbench/csv.hpp>
#include <graspbench/error.hpp>
#include <graspbench/json_io.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace graspbench {
namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(Csv, QuotesOnlyWhatRfc4180Requires) {
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csv_field(" padded"), "\" padded\"");  // spreadsheets strip unquoted spaces
  EXPECT_EQ(csv_field(""), "");
}

TEST(Csv, RealsReadBackExactlyAndNonFiniteIsEmpty) {
  for (double v : {0.1, 1.0 / 3.0, -2.5e-300, 6.02214076e23, 0.0}) {
    const std::string f = csv_field(v);
    EXPECT_EQ(std::strtod(f.c_str(), nullptr), v) << f;
  }
  EXPECT_EQ(csv_field(0.5), "0.5");  // shortest form, not 0.50000000000000000
  EXPECT_EQ(csv_field(kNaN), "");
  EXPECT_EQ(csv_field(std::numeric_limits<double>::infinity()), "");
  EXPECT_EQ(csv_field(true), "1");
  EXPECT_EQ(csv_field(-7), "-7");
}

TEST(Csv, WriterChecksRowWidth) {
  const test::TempDir dir;
  const auto file = dir.path() / "t.csv";
  {
    CsvWriter csv(file, {"name", "value_m"});
    csv << "a,b" << 0.25;
    csv.end_row();
    csv << "only one";
    EXPECT_THROW(csv.end_row(), Error);
  }
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "name,value_m\n\"a,b\",0.25\n");
}

Eigen::Isometry3d awkward_pose() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(0.1, -1.0 / 3.0, 2e-17);
  return T;
}

TEST(JsonIo, PoseRoundTripsBitForBitThroughText) {
  const Eigen::Isometry3d T = awkward_pose();
  const Json parsed = Json::parse(json_line(pose_to_json(T)));
  const Eigen::Isometry3d back = pose_from_json(parsed, "pose");
  EXPECT_TRUE(back.matrix() == T.matrix());
  EXPECT_TRUE(parsed.contains("position_m"));
  EXPECT_TRUE(parsed.contains("rotation_matrix"));
}

TEST(JsonIo, ReadsTheOldEncodings) {
  const Eigen::Isometry3d T = awkward_pose();
  const Eigen::Quaterniond q(T.linear());
  const Json old_record = {{"position_m", {0.1, -1.0 / 3.0, 2e-17}}, {"quaternion_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
  EXPECT_TRUE(pose_from_json(old_record, "p").isApprox(T, 1e-12));
  Json rows = Json::array();
  for (int r = 0; r < 3; ++r) rows.push_back({T.linear()(r, 0), T.linear()(r, 1), T.linear()(r, 2)});
  const Json old_grasps = {{"xyz", {0.1, -1.0 / 3.0, 2e-17}}, {"rotation", rows}};
  EXPECT_TRUE(pose_from_json(old_grasps, "p").matrix() == T.matrix());
}

TEST(JsonIo, RejectsWhatIsNotAPoseNamingTheField) {
  Json pose = pose_to_json(Eigen::Isometry3d::Identity());
  pose["rotation_matrix"][0][0] = 2.0;
  try {
    pose_from_json(pose, "grasp.T_world_grasp");
    ADD_FAILURE() << "a scaled matrix was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("grasp.T_world_grasp.rotation_matrix"), std::string::npos) << e.what();
  }
  pose = pose_to_json(Eigen::Isometry3d::Identity());
  pose.erase("position_m");
  EXPECT_THROW(pose_from_json(pose, "p"), Error);
  pose = pose_to_json(Eigen::Isometry3d::Identity());
  pose["position_m"][1] = nullptr;  // a NaN written out
  EXPECT_THROW(pose_from_json(pose, "p"), Error);
}

TEST(JsonIo, NonFiniteNumbersAreNullNeverNan) {
  Diagnostics d;
  d.values["ratio"] = kNaN;
  d.values["inf"] = std::numeric_limits<double>::infinity();
  d.add_time("step", kNaN);
  const std::string line = json_line({{"x", json_number(kNaN)}, {"d", diagnostics_to_json(d)},
                                      {"v", vector_to_json(Eigen::Vector3d(kNaN, 1, 2))}});
  EXPECT_EQ(line.find("nan"), std::string::npos) << line;
  EXPECT_TRUE(Json::parse(line)["d"]["values"]["inf"].is_null());
  const Json back = Json::parse(line);  // valid JSON
  EXPECT_TRUE(back["x"].is_null());
  const Diagnostics read = diagnostics_from_json(back["d"], "d");
  EXPECT_TRUE(std::isnan(read.values.at("ratio")));
  ASSERT_EQ(read.step_times_s.size(), 1u);
  EXPECT_EQ(read.step_times_s[0].first, "step");
}

TEST(JsonIo, InvalidUtf8InAMessageDoesNotMakeARecordUnwritable) {
  const std::string line = json_line({{"message", std::string("bad \xff byte")}});
  EXPECT_NO_THROW(Json::parse(line));
}

}  // namespace
}  // namespace graspbench
