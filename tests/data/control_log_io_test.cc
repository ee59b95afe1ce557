// The gripper columns of raw/: written and read back exactly, a column of the wrong length
// named, and an older log without the motor angle and applied current.
#include "data/control_log_io.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "common/user_error.h"

namespace omniumi::data {
namespace {

using omniumi::test_util::ErrorOf;

const GripperColumns kNames = {"t", "angle", "vel", "cur", "applied", "width"};

std::vector<hal::GripperState> Readings() {
  std::vector<hal::GripperState> r(3);
  for (std::size_t k = 0; k < r.size(); ++k) {
    const double x = static_cast<double>(k);
    r[k].stamp = 0.001 * x;
    r[k].motor_angle = 0.1 + x;
    r[k].motor_velocity = -0.2 * x;
    r[k].motor_current = 0.3 + 1e-9 * x;
    r[k].current_command = 0.4 * x;
    r[k].width = 0.05 - 1e-3 * x;
  }
  return r;
}

class GripperColumnsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = (std::filesystem::path(::testing::TempDir()) /
             ("gripper_columns_" + std::to_string(::getpid()) + ".hdf5"))
                .string();
  }
  void TearDown() override { std::filesystem::remove(path_); }
  std::string path_;
};

TEST_F(GripperColumnsTest, ReadBackWhatWasWrittenBitForBit) {
  {
    const H5File f = H5File::Create(path_);
    WriteGripperColumns(f.Root().Create("raw"), Readings(), kNames);
  }
  const H5File f = H5File::OpenReadOnly(path_);
  bool complete = false;
  const auto back = ReadGripperColumns(f.Root().Open("raw"), kNames, path_, true, &complete);
  EXPECT_TRUE(complete);
  const auto want = Readings();
  ASSERT_EQ(back.size(), want.size());
  for (std::size_t k = 0; k < want.size(); ++k) {
    EXPECT_EQ(back[k].stamp, want[k].stamp);
    EXPECT_EQ(back[k].motor_angle, want[k].motor_angle);
    EXPECT_EQ(back[k].motor_velocity, want[k].motor_velocity);
    EXPECT_EQ(back[k].motor_current, want[k].motor_current);
    EXPECT_EQ(back[k].current_command, want[k].current_command);
    EXPECT_EQ(back[k].width, want[k].width);
  }
}

TEST_F(GripperColumnsTest, AShortColumnIsNamedAndAnOlderLogReadsWithoutTheMotorColumns) {
  const std::vector<double> two = {1.0, 2.0}, three = {1.0, 2.0, 3.0};
  {
    const H5File f = H5File::Create(path_);
    const H5Group g = f.Root().Create("raw");
    for (const char* name : {"t", "vel", "cur"}) g.Write(name, H5Type::kF64, {3}, three.data());
    g.Write("width", H5Type::kF64, {2}, two.data());
  }
  const H5File f = H5File::OpenReadOnly(path_);
  const H5Group g = f.Root().Open("raw");
  EXPECT_EQ(ErrorOf([&] { ReadGripperColumns(g, kNames, "x.hdf5", true); }),
            "x.hdf5: /raw/width: shape does not match its stamps");
  GripperColumns older = kNames;
  older.width = "vel";
  bool complete = true;
  const auto back = ReadGripperColumns(g, older, "x.hdf5", true, &complete);
  EXPECT_FALSE(complete);
  ASSERT_EQ(back.size(), 3U);
  EXPECT_EQ(back[2].motor_angle, 0.0);
  EXPECT_EQ(back[2].width, 3.0);
  // Where the motor columns are required, their absence is an error.
  EXPECT_THROW(ReadGripperColumns(g, older, "x.hdf5"), core::UserError);
}

}  // namespace
}  // namespace omniumi::data
