#include "core/status.h"

#include <gtest/gtest.h>

namespace omniumi::core {
namespace {

TEST(Status, DefaultIsOk) {
  constexpr Status s;
  EXPECT_TRUE(s.ok());
  EXPECT_STREQ(StatusCodeName(s.code()), "ok");
}

TEST(Status, CarriesCodeAndStaticMessage) {
  const Status s(StatusCode::kFault, "non-finite input");
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.code(), StatusCode::kFault);
  EXPECT_STREQ(s.message(), "non-finite input");
  EXPECT_STREQ(StatusCodeName(s.code()), "fault");
}

}  // namespace
}  // namespace omniumi::core
