// The main of every test executable: before any test, select lavapipe and force the Khronos validation
// layer on, so each render (in process or in an `airclay` child) is checked and device-independent,
// and point the user config at an empty folder.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

int main(int argc, char** argv) {
  setenv("VK_ICD_FILENAMES", "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json", 1);
  setenv("AIRCLAY_VALIDATION", "1", 1);
  // A user's saved view settings must not change what the tests see.
  setenv("XDG_CONFIG_HOME", AIRCLAY_TEST_OUTPUT "/config-home", 1);
  if (!std::getenv("XDG_RUNTIME_DIR")) {
    std::filesystem::create_directories(AIRCLAY_XDG_RUNTIME);
    std::filesystem::permissions(AIRCLAY_XDG_RUNTIME, std::filesystem::perms::owner_all);
    setenv("XDG_RUNTIME_DIR", AIRCLAY_XDG_RUNTIME, 1);
  }
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
