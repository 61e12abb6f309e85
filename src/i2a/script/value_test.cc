// Values as the host sees them: factories, reprs, equality and hashing, dicts, summaries, and
// destruction of deep structures.

#include "i2a/script/value.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "i2a/script/host.h"

namespace i2a::script {
namespace {

TEST(Value, FactoriesAndAccessors) {
  EXPECT_TRUE(Value().is_none());
  EXPECT_TRUE(Value::Bool(true).AsBool());
  EXPECT_EQ(Value::Bool(true).AsInt(), 1);
  EXPECT_EQ(Value::Int(-5).AsInt(), -5);
  EXPECT_EQ(Value::Int(2).AsFloat(), 2.0);
  EXPECT_EQ(Value::Str("héllo").AsStrObject().length(), 5u);
  EXPECT_FALSE(Value::Str("héllo").AsStrObject().ascii());
  Value list = Value::NewList({Value::Int(1), Value::Str("a")});
  list.AsList().items.push_back(Value());
  EXPECT_EQ(Repr(list), "[1, 'a', None]");
  EXPECT_TRUE(Value::Bool(false).is_integer());
  EXPECT_FALSE(Value::Float(1).is_integer());
  EXPECT_TRUE(Value::Float(1).is_number());
}

TEST(Value, TypeNamesAreCPythons) {
  EXPECT_EQ(TypeName(Value()), "NoneType");
  EXPECT_EQ(TypeName(Value::Bool(true)), "bool");
  EXPECT_EQ(TypeName(Value::Int(1)), "int");
  EXPECT_EQ(TypeName(Value::Float(1)), "float");
  EXPECT_EQ(TypeName(Value::Str("")), "str");
  EXPECT_EQ(TypeName(Value::NewList()), "list");
  EXPECT_EQ(TypeName(Value::NewTuple()), "tuple");
  EXPECT_EQ(TypeName(Value::NewDict()), "dict");
  auto f = std::make_shared<const HostFunction>(HostFunction{.name = "f"});
  EXPECT_EQ(TypeName(Value::Host(f)), "builtin_function_or_method");
  EXPECT_EQ(Repr(Value::Host(f)), "<built-in function f>");
  EXPECT_EQ(TypeName(Value::Object(std::make_shared<Module>("m"))), "module");
}

TEST(Value, FloatReprIsShortestRoundTrip) {
  struct Case {
    double value;
    const char* repr;
  };
  for (Case c : {Case{0.1, "0.1"},
                 Case{0.1 + 0.2, "0.30000000000000004"},
                 Case{1.0, "1.0"},
                 Case{-1.5, "-1.5"},
                 Case{100.0, "100.0"},
                 Case{1e16, "1e+16"},
                 Case{1e15, "1000000000000000.0"},
                 Case{123456789.123, "123456789.123"},
                 Case{0.0001, "0.0001"},
                 Case{0.00001, "1e-05"},
                 Case{1.5e-7, "1.5e-07"},
                 Case{1e22, "1e+22"},
                 Case{1e100, "1e+100"},
                 Case{5e-324, "5e-324"},
                 Case{1.7976931348623157e308, "1.7976931348623157e+308"},
                 Case{0.0, "0.0"},
                 Case{-0.0, "-0.0"},
                 Case{2.0 * (1ll << 62), "9.223372036854776e+18"},
                 Case{std::numeric_limits<double>::infinity(), "inf"},
                 Case{-std::numeric_limits<double>::infinity(), "-inf"},
                 Case{std::nan(""), "nan"}}) {
    EXPECT_EQ(FloatRepr(c.value), c.repr);
  }
}

TEST(Value, StrReprQuotesLikePython) {
  EXPECT_EQ(StrRepr("abc"), "'abc'");
  EXPECT_EQ(StrRepr("it's"), "\"it's\"");
  EXPECT_EQ(StrRepr("say \"hi\""), "'say \"hi\"'");
  EXPECT_EQ(StrRepr("both ' and \""), "'both \\' and \"'");
  EXPECT_EQ(StrRepr("a\tb\nc\\"), "'a\\tb\\nc\\\\'");
  EXPECT_EQ(StrRepr(std::string("\x00\x7f", 2)), "'\\x00\\x7f'");
  EXPECT_EQ(StrRepr("é日本"), "'é日本'");
  EXPECT_EQ(StrRepr("\xc2\xa0"), "'\\xa0'");
  EXPECT_EQ(StrRepr("\xe2\x80\xa8"), "'\\u2028'");
}

TEST(Value, ContainerReprs) {
  Value t1 = Value::NewTuple({Value::Int(1)});
  EXPECT_EQ(Repr(t1), "(1,)");
  EXPECT_EQ(Repr(Value::NewTuple()), "()");
  Value d = Value::NewDict();
  d.AsDict().Set(Value::Str("a"), Value::Int(1));
  d.AsDict().Set(Value::Int(2), Value::NewList({Value::Float(0.5)}));
  EXPECT_EQ(Repr(d), "{'a': 1, 2: [0.5]}");
  EXPECT_EQ(ToString(Value::Str("x")), "x");
  EXPECT_EQ(ToString(d), Repr(d));
  Value self = Value::NewList();
  self.AsList().items.push_back(self);
  EXPECT_EQ(Repr(self), "[[...]]");
  self.AsList().items.clear();  // break the cycle the test made
}

TEST(Value, EqualityIsDeepAndNumeric) {
  EXPECT_TRUE(Equals(Value::Int(1), Value::Float(1.0)));
  EXPECT_TRUE(Equals(Value::Int(1), Value::Bool(true)));
  EXPECT_FALSE(Equals(Value::Int(1), Value::Str("1")));
  EXPECT_FALSE(Equals(Value::Int((1ll << 53) + 1), Value::Float(static_cast<double>(1ll << 53))));
  EXPECT_FALSE(Equals(Value::Float(std::nan("")), Value::Float(std::nan(""))));
  EXPECT_TRUE(Equals(Value::NewList({Value::Int(1), Value::NewList({Value::Str("a")})}),
                     Value::NewList({Value::Float(1), Value::NewList({Value::Str("a")})})));
  EXPECT_FALSE(Equals(Value::NewList({Value::Int(1)}), Value::NewTuple({Value::Int(1)})));
  Value a = Value::NewDict(), b = Value::NewDict();
  a.AsDict().Set(Value::Str("x"), Value::Int(1));
  a.AsDict().Set(Value::Str("y"), Value::Int(2));
  b.AsDict().Set(Value::Str("y"), Value::Int(2));
  b.AsDict().Set(Value::Str("x"), Value::Float(1));
  EXPECT_TRUE(Equals(a, b));
  EXPECT_TRUE(Identical(a, a));
  EXPECT_FALSE(Identical(a, b));
  EXPECT_TRUE(Identical(Value(), Value()));
}

TEST(Value, HashAgreesWithEquality) {
  EXPECT_EQ(Hash(Value::Int(1)), Hash(Value::Float(1.0)));
  EXPECT_EQ(Hash(Value::Int(1)), Hash(Value::Bool(true)));
  EXPECT_EQ(Hash(Value::Int(0)), Hash(Value::Float(-0.0)));
  EXPECT_EQ(Hash(Value::NewTuple({Value::Int(1), Value::Str("a")})),
            Hash(Value::NewTuple({Value::Float(1), Value::Str("a")})));
  try {
    Hash(Value::NewList());
    FAIL() << "lists are unhashable";
  } catch (const ScriptError& e) {
    EXPECT_EQ(e.type(), "TypeError");
    EXPECT_EQ(e.message(), "unhashable type: 'list'");
  }
  EXPECT_THROW(Hash(Value::NewTuple({Value::NewDict()})), ScriptError);
}

TEST(Dict, KeepsInsertionOrderThroughUpdatesAndErasures) {
  Value v = Value::NewDict();
  Dict& d = v.AsDict();
  for (int i = 0; i < 100; ++i) d.Set(Value::Int(i), Value::Int(i * i));
  d.Set(Value::Float(5.0), Value::Str("five"));  // the same key as 5: value replaced in place
  d.Set(Value::Bool(true), Value::Str("one"));
  for (int i = 10; i < 90; ++i) EXPECT_TRUE(d.Erase(Value::Int(i)));
  EXPECT_FALSE(d.Erase(Value::Int(50)));
  EXPECT_EQ(d.size(), 20u);
  d.Set(Value::Int(50), Value::Int(-1));
  std::vector<int64_t> keys;
  for (const Dict::Entry* e : d.Entries()) keys.push_back(e->key.AsInt());
  std::vector<int64_t> expected{0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  for (int i = 90; i < 100; ++i) expected.push_back(i);
  expected.push_back(50);
  EXPECT_EQ(keys, expected);
  EXPECT_EQ(d.Find(Value::Int(5))->AsStr(), "five");
  EXPECT_EQ(d.Find(Value::Float(1.0))->AsStr(), "one");
  EXPECT_EQ(d.Find(Value::Int(10)), nullptr);
  uint64_t version = d.version();
  d.Set(Value::Int(0), Value::Int(7));  // replacing a value is not a change of keys
  EXPECT_EQ(d.version(), version);
  d.Erase(Value::Int(0));
  EXPECT_NE(d.version(), version);
  d.Clear();
  EXPECT_EQ(d.size(), 0u);
}

TEST(Value, TruthinessFollowsPython) {
  EXPECT_FALSE(Truthy(Value()));
  EXPECT_FALSE(Truthy(Value::Int(0)));
  EXPECT_TRUE(Truthy(Value::Float(-0.5)));
  EXPECT_FALSE(Truthy(Value::Str("")));
  EXPECT_TRUE(Truthy(Value::Str("0")));
  EXPECT_FALSE(Truthy(Value::NewList()));
  EXPECT_TRUE(Truthy(Value::NewTuple({Value()})));
  EXPECT_FALSE(Truthy(Value::NewDict()));
}

TEST(Value, SummariesAreShortAndNeverThrow) {
  std::vector<Value> many;
  for (int i = 0; i < 1000; ++i) many.push_back(Value::Int(i));
  std::string s = Summarize(Value::NewList(many));
  EXPECT_LE(s.size(), 80u);
  EXPECT_EQ(s.substr(0, 4), "[0, ");
  EXPECT_NE(s.find("(1000 items)]"), std::string::npos);
  EXPECT_EQ(Summarize(Value::Str(std::string(200, 'x')), 20), "'xxxxxxxxxxxxxxx...'");
  EXPECT_EQ(Summarize(Value::NewTuple({Value::Int(1)})), "(1,)");
  Value nested =
      Value::NewList({Value::NewList({Value::NewList({Value::NewList({Value::Int(1)})})})});
  EXPECT_EQ(Summarize(nested), "[[[...]]]");
  Value self = Value::NewList();
  self.AsList().items.push_back(self);
  EXPECT_EQ(Summarize(self), "[[[...]]]");
  self.AsList().items.clear();
}

TEST(Value, DeepStructuresAreDestroyedWithoutRecursion) {
  // a million levels would overflow the native stack if destruction recursed
  Value v = Value::NewList();
  for (int i = 0; i < 1'000'000; ++i) v = Value::NewList({v});
  Value d = Value::NewDict();
  for (int i = 0; i < 300'000; ++i) {
    Value next = Value::NewDict();
    next.AsDict().Set(Value::Str("next"), d);
    d = next;
  }
  v = Value();
  d = Value();
  SUCCEED();
}

TEST(Module, AttributesKeepTheirOrder) {
  Module m("m");
  m.Set("b", Value::Int(1));
  m.Set("a", Value::Int(2));
  m.Set("b", Value::Int(3));
  ASSERT_EQ(m.attributes().size(), 2u);
  EXPECT_EQ(m.attributes()[0].first, "b");
  EXPECT_EQ(m.GetAttr("b")->AsInt(), 3);
  EXPECT_FALSE(m.GetAttr("c"));
  EXPECT_EQ(m.Repr(), "<module 'm'>");
}

}  // namespace
}  // namespace i2a::script
