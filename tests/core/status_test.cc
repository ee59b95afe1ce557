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

TEST(PrintableText, KeepsUtf8AndEscapesTheRest) {
  EXPECT_EQ(PrintableText("model crashed"), "model crashed");
  EXPECT_EQ(PrintableText("Kraft \xc3\xbc 10 N \xe2\x82\xac \xf0\x9f\x98\x80"),
            "Kraft \xc3\xbc 10 N \xe2\x82\xac \xf0\x9f\x98\x80");
  EXPECT_EQ(PrintableText("a\nb\x01"), "a\\x0ab\\x01");
  // A lone continuation byte, a truncated sequence, an overlong '/', a surrogate, > U+10FFFF.
  EXPECT_EQ(PrintableText("\x80"), "\\x80");
  EXPECT_EQ(PrintableText("\xe2\x82"), "\\xe2\\x82");
  EXPECT_EQ(PrintableText("\xc0\xaf"), "\\xc0\\xaf");
  EXPECT_EQ(PrintableText("\xed\xa0\x80"), "\\xed\\xa0\\x80");
  EXPECT_EQ(PrintableText("\xf4\x90\x80\x80"), "\\xf4\\x90\\x80\\x80");
  EXPECT_EQ(PrintableText(std::string(1000, 'x'), 5), "xxxxx...");
  EXPECT_EQ(PrintableText(std::string("a\0b", 3)), "a\\x00b");
}

}  // namespace
}  // namespace omniumi::core
