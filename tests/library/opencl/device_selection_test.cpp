// Device selection on the real driver: the default finds a device (PoCL's CPU here, a GPU where
// there is one), name and index requests match, and wrong requests fail with the list of what
// exists.
#include "btfcut/opencl/device_selection.h"

#include <gtest/gtest.h>

#include <string>

#include "btfcut/opencl/device_options.h"

namespace btf::opencl {
namespace {

TEST(DeviceOptions, ParsesTypesAndAppliesOverrides) {
  EXPECT_EQ(ParseDeviceType("GPU"), DeviceType::kGpu);
  EXPECT_EQ(ParseDeviceType("cpu"), DeviceType::kCpu);
  EXPECT_EQ(ParseDeviceType("any"), DeviceType::kAny);
  EXPECT_EQ(ParseDeviceType("fpga"), std::nullopt);

  DeviceOptions fromConfig;
  fromConfig.platform = "0";
  fromConfig.device = "1";
  fromConfig.origin = "tool.xml:7";
  const DeviceOptions same = ApplyDeviceOverrides(fromConfig, std::nullopt, std::nullopt);
  EXPECT_EQ(same.device, "1");
  EXPECT_EQ(same.origin, "tool.xml:7");
  const DeviceOptions overridden = ApplyDeviceOverrides(fromConfig, std::nullopt, std::string("pthread"));
  EXPECT_EQ(overridden.platform, "0");
  EXPECT_EQ(overridden.device, "pthread");
  EXPECT_EQ(overridden.origin, "--device (over tool.xml:7)");
}

TEST(DeviceSelection, DefaultFindsADeviceAndPrefersGpus) {
  const std::vector<AvailableDevice> devices = ListDevices();
  ASSERT_FALSE(devices.empty()) << "no OpenCL device: is PoCL installed?";
  const AvailableDevice chosen = SelectDevice({});
  bool anyGpu = false;
  for (const AvailableDevice& device : devices) anyGpu = anyGpu || device.info.type == DeviceType::kGpu;
  if (anyGpu) {
    EXPECT_EQ(chosen.info.type, DeviceType::kGpu);
  } else {
    EXPECT_EQ(chosen.info.deviceName, devices.front().info.deviceName);  // PoCL's CPU device here
  }
  EXPECT_FALSE(chosen.info.platformName.empty());
  EXPECT_FALSE(chosen.info.driverVersion.empty());
  EXPECT_NE(chosen.info.openclCVersion.find("OpenCL C"), std::string::npos);
  EXPECT_GT(chosen.info.computeUnits, 0u);
  EXPECT_GT(chosen.info.globalMemoryBytes, 0u);
}

TEST(DeviceSelection, MatchesByIndexAndNameSubstring) {
  const std::vector<AvailableDevice> devices = ListDevices();
  ASSERT_FALSE(devices.empty());
  const DeviceInfo& first = devices.front().info;

  DeviceOptions byIndex;
  byIndex.platform = std::to_string(first.platformIndex);
  byIndex.device = "0";
  EXPECT_EQ(SelectDevice(byIndex).info.deviceName, first.deviceName);

  DeviceOptions byName;
  byName.platform = first.platformName.substr(0, 8);  // substring, any case
  for (char& c : byName.platform) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  byName.device = first.deviceName.substr(1, 6);
  const AvailableDevice chosen = SelectDevice(byName);
  EXPECT_EQ(chosen.info.platformName, first.platformName);
  EXPECT_NE(chosen.info.deviceName.find(byName.device), std::string::npos);
}

TEST(DeviceSelection, BadDeviceIndexListsAvailableDevices) {
  const std::vector<AvailableDevice> devices = ListDevices();
  ASSERT_FALSE(devices.empty());
  DeviceOptions options;
  options.platform = "0";
  options.device = "99";
  options.origin = "--device";
  try {
    SelectDevice(options);
    FAIL() << "device 99 should not exist";
  } catch (const DeviceNotFoundError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("no device matches"), std::string::npos) << message;
    EXPECT_NE(message.find("device='99'"), std::string::npos) << message;
    EXPECT_NE(message.find("(from --device)"), std::string::npos) << message;
    EXPECT_NE(message.find("available OpenCL platforms and devices"), std::string::npos) << message;
    for (const AvailableDevice& device : devices) {
      EXPECT_NE(message.find(device.info.platformName), std::string::npos) << message;
      EXPECT_NE(message.find(device.info.deviceName), std::string::npos) << message;
    }
  }
}

TEST(DeviceSelection, BadPlatformNameListsAvailablePlatforms) {
  DeviceOptions options;
  options.platform = "no such platform";
  try {
    SelectDevice(options);
    FAIL() << "the platform should not exist";
  } catch (const DeviceNotFoundError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("no platform matches"), std::string::npos) << message;
    EXPECT_NE(message.find("platform 0 '"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace btf::opencl
