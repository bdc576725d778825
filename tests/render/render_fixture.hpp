// The fixture the render tests share: one headless renderer per suite (lavapipe, validation layer on
// through test_main.cpp), and a check after every test that the layer reported nothing.
#pragma once

#include <gtest/gtest.h>

#include "render/frame.hpp"

namespace airclay::test {

template <uint32_t Width, uint32_t Height>
class RenderFixture : public ::testing::Test {
 protected:
  static constexpr uint32_t kWidth = Width, kHeight = Height;
  static void SetUpTestSuite() { renderer_ = new HeadlessRenderer({{Width, Height}, 4, ""}); }
  static void TearDownTestSuite() {
    delete renderer_;
    renderer_ = nullptr;
  }
  void SetUp() override {
    ASSERT_TRUE(renderer_->context().validation_enabled()) << "tests run with AIRCLAY_VALIDATION=1";
    messages_before_ = renderer_->context().validation_messages();
  }
  void TearDown() override {
    EXPECT_EQ(renderer_->context().validation_messages(), messages_before_) << "validation layer messages";
  }
  static inline HeadlessRenderer* renderer_ = nullptr;
  unsigned messages_before_ = 0;
};

}  // namespace airclay::test
