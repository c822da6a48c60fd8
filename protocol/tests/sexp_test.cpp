// The S-expression reader and writer both sides use.
#include "icp/protocol/sexp.hpp"

#include <gtest/gtest.h>

#include <string>

namespace icp::protocol {
namespace {

TEST(SExp, NestedListsAtomsAndStrings) {
  const auto s = read_sexp("(hear 12 our 3 \"a b\") ");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->head(), "hear");
  ASSERT_EQ(s->items.size(), 5u);
  EXPECT_EQ(s->items[1].number().value(), 12.0);
  EXPECT_TRUE(s->items[4].is_string());
  EXPECT_EQ(s->items[4].text, "a b");
  EXPECT_FALSE(s->items[4].number());
  const auto t = read_sexp("((b) 1 -2.5e-1)");
  ASSERT_TRUE(t);
  EXPECT_EQ(t->head(), "");
  EXPECT_EQ(t->at(0)->head(), "b");
  EXPECT_DOUBLE_EQ(t->at(2)->number().value(), -0.25);
  EXPECT_EQ(t->at(3), nullptr);
}

TEST(SExp, SeveralFormsInOneDatagramAndTheTrailingNul) {
  const auto r = read_sexps(std::string("(turn 10)(turn_neck -20) (done)\n\0", 33));
  ASSERT_TRUE(r.ok()) << r.error;
  ASSERT_EQ(r.forms.size(), 3u);
  EXPECT_TRUE(r.forms[2].is_form("done"));
  std::string error;
  EXPECT_FALSE(read_sexp("(a)(b)", &error));
  EXPECT_EQ(error, "more than one expression");
}

TEST(SExp, PrintsWhatItReads) {
  for (const char* text : {"(a (b c) \"d e\" ((f)) ())", "atom", "(init ICP (version 15))"}) {
    const auto e = read_sexp(text);
    ASSERT_TRUE(e) << text;
    EXPECT_EQ(to_string(*e), text);
    EXPECT_EQ(read_sexp(to_string(*e)), e);
  }
}

TEST(SExp, MalformedInputIsAClearErrorNotACrash) {
  const std::pair<std::string, std::string> cases[] = {
      {"(a (b)", "missing ')' at offset 6"},
      {"(a))", "unexpected ')' at offset 3"},
      {"", "no expression"},
      {std::string(200, '('), "nesting too deep at offset 33"},
      {"(a \"open)", "unterminated string at offset 9"},
      {std::string(kSExpMaxInput + 1, 'a'), "message longer than 65536 bytes"},
  };
  for (const auto& [text, message] : cases) {
    std::string error;
    EXPECT_FALSE(read_sexp(text, &error)) << text;
    EXPECT_EQ(error, message) << text.substr(0, 20);
  }
}

TEST(SExp, NumbersAreFiniteDecimalsOnly) {
  for (const char* good : {"1", "-2.5", "+3", "1e2", "-1.5E-1", "0.000123"}) {
    SExp e{SExp::Kind::Atom, good, {}};
    EXPECT_TRUE(e.number()) << good;
  }
  for (const char* bad : {"", "inf", "nan", "0x10", "1.5x", "--", "+", "1e999"}) {
    SExp e{SExp::Kind::Atom, bad, {}};
    EXPECT_FALSE(e.number()) << bad;
  }
}

}  // namespace
}  // namespace icp::protocol
