// One EGL headless context (with KHR_debug) for a whole test program, and a GL error check per test.
#pragma once

#include <memory>

#include <gtest/gtest.h>

#include "sinew/render/context.hpp"
#include "sinew/render/gl_debug.hpp"
#include "sinew/render/renderer.hpp"

namespace sinew::render::test {

class HeadlessGlTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (context_ == nullptr) {
      ContextOptions options;
      options.debug = true;
      auto context = HeadlessContext::create(options);
      ASSERT_TRUE(context.ok()) << context.error().message;
      context_ = std::make_unique<HeadlessContext>(std::move(*context));
    }
    ASSERT_TRUE(context_->make_current());
  }
  void SetUp() override {
    ASSERT_NE(context_, nullptr) << "no headless GL context";
    errors_before_ = gl_error_count();
  }
  void TearDown() override {
    check_gl_errors("the test");
    EXPECT_EQ(gl_error_count(), errors_before_) << "GL errors (KHR_debug or glGetError) during the test";
  }
  // Makes the suite's context current again (after a test made another one current).
  static bool make_suite_context_current() { return context_ != nullptr && context_->make_current(); }
  static Renderer make_renderer(const RendererOptions& options = {}) {
    auto renderer = Renderer::create(options);
    EXPECT_TRUE(renderer.ok()) << (renderer.ok() ? "" : renderer.error().message);
    return std::move(*renderer);
  }

 private:
  static inline std::unique_ptr<HeadlessContext> context_;
  std::size_t errors_before_ = 0;
};

}  // namespace sinew::render::test
