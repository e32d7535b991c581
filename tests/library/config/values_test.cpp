// Tests of typed attribute access: every supported type with good and bad values, overflow,
// NaN/Inf, byte sizes with every suffix, ranges, enums, fallbacks, and the exact error wording.
#include "config_test_files.h"

#include <gtest/gtest.h>

#include <clocale>
#include <cstdint>
#include <limits>

namespace btf::config {
namespace {

using testing::Config;
using testing::ConfigErrorOf;
using testing::Contains;
using testing::TestMarkers;

// A one-attribute config "<V v='...'/>" at line 3 of configs/x.xml.
class ConfigValues : public ::testing::Test {
 protected:
  Node With(const std::string& value) {
    document_ = Document::Parse(Config("  <Input v=\"" + value + "\"/>\n"), "configs/x.xml", TestMarkers());
    return document_.Root().Child("Input");
  }
  template <typename T>
  T Value(const std::string& value) {
    return With(value).Get<T>("v");
  }
  template <typename T>
  std::string ErrorFor(const std::string& value) {
    const Node node = With(value);
    return ConfigErrorOf([&] { node.Get<T>("v"); }).message;
  }
  static std::string Prefix() { return "configs/x.xml:3: attribute 'v' of <Input>: "; }

  Document document_;
};

TEST_F(ConfigValues, Bool) {
  EXPECT_TRUE(Value<bool>("true"));
  EXPECT_TRUE(Value<bool>("1"));
  EXPECT_FALSE(Value<bool>("false"));
  EXPECT_FALSE(Value<bool>("0"));
  EXPECT_EQ(ErrorFor<bool>("yes"), Prefix() + "expected true, false, 1 or 0, got 'yes'");
  EXPECT_FALSE(ErrorFor<bool>("True").empty());
  EXPECT_FALSE(ErrorFor<bool>("2").empty());
}

TEST_F(ConfigValues, SignedIntegers) {
  EXPECT_EQ(Value<int>("42"), 42);
  EXPECT_EQ(Value<int>("-7"), -7);
  EXPECT_EQ(Value<int>("+7"), 7);
  EXPECT_EQ(Value<int>(" 8 "), 8);
  EXPECT_EQ(Value<int>("2147483647"), std::numeric_limits<int>::max());
  EXPECT_EQ(Value<std::int64_t>("-9223372036854775808"), std::numeric_limits<std::int64_t>::min());
  EXPECT_EQ(ErrorFor<int>("abc"), Prefix() + "expected an integer, got 'abc'");
  EXPECT_EQ(ErrorFor<int>("12abc"), Prefix() + "expected an integer, got '12abc'");
  EXPECT_EQ(ErrorFor<int>("1.5"), Prefix() + "expected an integer, got '1.5'");
  EXPECT_EQ(ErrorFor<int>(""), Prefix() + "expected an integer, got ''");
  EXPECT_EQ(ErrorFor<int>("1 2"), Prefix() + "expected an integer, got '1 2'");
  EXPECT_EQ(ErrorFor<int>("+-1"), Prefix() + "expected an integer, got '+-1'");
  EXPECT_EQ(ErrorFor<int>("2147483648"),
            Prefix() + "expected an integer from -2147483648 to 2147483647, got '2147483648'");
  EXPECT_FALSE(ErrorFor<std::int64_t>("9223372036854775808").empty());
}

TEST_F(ConfigValues, UnsignedIntegers) {
  EXPECT_EQ(Value<unsigned>("4294967295"), std::numeric_limits<unsigned>::max());
  EXPECT_EQ(Value<std::uint64_t>("18446744073709551615"), std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(ErrorFor<unsigned>("-1"), Prefix() + "expected a non-negative integer, got '-1'");
  EXPECT_EQ(ErrorFor<unsigned>("4294967296"), Prefix() + "expected an integer from 0 to 4294967295, got '4294967296'");
  EXPECT_FALSE(ErrorFor<std::uint64_t>("18446744073709551616").empty());
}

TEST_F(ConfigValues, FloatingPoint) {
  EXPECT_DOUBLE_EQ(Value<double>("2.2"), 2.2);
  EXPECT_DOUBLE_EQ(Value<double>("-1e-3"), -1e-3);
  EXPECT_DOUBLE_EQ(Value<double>("+.5"), 0.5);
  EXPECT_FLOAT_EQ(Value<float>("0.25"), 0.25F);
  EXPECT_EQ(ErrorFor<double>("abc"), Prefix() + "expected a number, got 'abc'");
  EXPECT_EQ(ErrorFor<double>("1.5x"), Prefix() + "expected a number, got '1.5x'");
  EXPECT_EQ(ErrorFor<double>("1,5"), Prefix() + "expected a number, got '1,5'");
  EXPECT_EQ(ErrorFor<double>("nan"), Prefix() + "expected a finite number, got 'nan'");
  EXPECT_EQ(ErrorFor<double>("inf"), Prefix() + "expected a finite number, got 'inf'");
  EXPECT_EQ(ErrorFor<float>("-Infinity"), Prefix() + "expected a finite number, got '-Infinity'");
  EXPECT_EQ(ErrorFor<double>("1e999"), Prefix() + "expected a number within the range of double, got '1e999'");
  EXPECT_EQ(ErrorFor<float>("1e39"), Prefix() + "expected a number within the range of float, got '1e39'");
  EXPECT_DOUBLE_EQ(Value<double>("1e39"), 1e39);
}

TEST_F(ConfigValues, NumbersIgnoreTheProcessLocale) {
  // A German locale would read "2,5" and reject "2.5" in strtod; from_chars never looks at it.
  const std::string old = std::setlocale(LC_NUMERIC, nullptr);
  if (std::setlocale(LC_NUMERIC, "de_DE.UTF-8") == nullptr) std::setlocale(LC_NUMERIC, "C");
  EXPECT_DOUBLE_EQ(Value<double>("2.5"), 2.5);
  EXPECT_FALSE(ErrorFor<double>("2,5").empty());
  std::setlocale(LC_NUMERIC, old.c_str());
}

TEST_F(ConfigValues, Strings) {
  EXPECT_EQ(Value<std::string>(" keep  spaces "), " keep  spaces ");
  EXPECT_EQ(Value<std::string>(""), "");
  EXPECT_EQ(Value<std::string>("a &amp; b"), "a & b");
}

TEST_F(ConfigValues, ByteSizes) {
  EXPECT_EQ(Value<ByteSize>("1000000").bytes, 1000000U);
  EXPECT_EQ(Value<ByteSize>("0").bytes, 0U);
  EXPECT_EQ(Value<ByteSize>("17B").bytes, 17U);
  EXPECT_EQ(Value<ByteSize>("2KB").bytes, 2000U);
  EXPECT_EQ(Value<ByteSize>("2kB").bytes, 2000U);
  EXPECT_EQ(Value<ByteSize>("3MB").bytes, 3000000U);
  EXPECT_EQ(Value<ByteSize>("1.5GB").bytes, 1500000000U);
  EXPECT_EQ(Value<ByteSize>("2TB").bytes, 2000000000000U);
  EXPECT_EQ(Value<ByteSize>("64KiB").bytes, 65536U);
  EXPECT_EQ(Value<ByteSize>("512MiB").bytes, 512U << 20);
  EXPECT_EQ(Value<ByteSize>("2GiB").bytes, std::uint64_t{2} << 30);
  EXPECT_EQ(Value<ByteSize>("1.5GiB").bytes, std::uint64_t{3} << 29);
  EXPECT_EQ(Value<ByteSize>("1.1KB").bytes, 1100U);  // exact, not 1100.0000000000002 truncated
  EXPECT_EQ(Value<ByteSize>("1TiB").bytes, std::uint64_t{1} << 40);
  EXPECT_EQ(Value<ByteSize>(".5KiB").bytes, 512U);
  EXPECT_EQ(Value<ByteSize>("256 MiB").bytes, 256U << 20);
  EXPECT_EQ(Value<ByteSize>("18446744073709551615").bytes, std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(Value<ByteSize>("0.0009765625KiB").bytes, 1U);

  EXPECT_TRUE(Contains(ErrorFor<ByteSize>("lots"), "expected a byte size such as 1000000, 64KiB, 512MiB or 1.5GB"));
  EXPECT_TRUE(Contains(ErrorFor<ByteSize>("5XB"), "got '5XB'"));
  EXPECT_TRUE(Contains(ErrorFor<ByteSize>("5 kib"), "got '5 kib'"));
  EXPECT_TRUE(Contains(ErrorFor<ByteSize>("-5MB"), "got '-5MB'"));
  EXPECT_TRUE(Contains(ErrorFor<ByteSize>("MB"), "got 'MB'"));
  EXPECT_TRUE(Contains(ErrorFor<ByteSize>("1.2.3MB"), "got '1.2.3MB'"));
  EXPECT_EQ(ErrorFor<ByteSize>("0.3KiB"), Prefix() + "'0.3KiB' is not a whole number of bytes");
  EXPECT_EQ(ErrorFor<ByteSize>("1.5"), Prefix() + "'1.5' is not a whole number of bytes");
  EXPECT_TRUE(Contains(ErrorFor<ByteSize>("16777216TiB"), "at most 18446744073709551615 bytes"));
  EXPECT_TRUE(Contains(ErrorFor<ByteSize>("18446744073709551616"), "at most 18446744073709551615 bytes"));
  EXPECT_TRUE(Contains(ErrorFor<ByteSize>("99999999999999999999999GB"), "at most"));
}

TEST_F(ConfigValues, MissingRequiredAttribute) {
  const Node node = With("1");
  EXPECT_EQ(ConfigErrorOf([&] { node.Get<int>("gamma"); }).message, "configs/x.xml:3: <Input> needs attribute 'gamma'");
}

TEST_F(ConfigValues, FallbacksAndFind) {
  const Node node = With("5");
  EXPECT_EQ(node.Get<int>("absent", 9), 9);
  EXPECT_EQ(node.Get<int>("v", 9), 5);
  EXPECT_EQ(node.Get<std::string>("absent", "dflt"), "dflt");
  EXPECT_FALSE(node.Find<double>("absent").has_value());
  EXPECT_EQ(node.Find<double>("v"), 5.0);
  EXPECT_TRUE(node.Has("v"));
  EXPECT_FALSE(node.Has("absent"));
  // A present but bad value is an error even when a fallback exists.
  const Node bad = With("five");
  EXPECT_FALSE(ConfigErrorOf([&] { bad.Get<int>("v", 9); }).message.empty());
  EXPECT_FALSE(ConfigErrorOf([&] { bad.Find<int>("v"); }).message.empty());
}

TEST_F(ConfigValues, RangesAreStatedAndNotClamped) {
  const Node node = With("42");
  EXPECT_EQ(node.GetInRange("v", 0, 100), 42);
  EXPECT_EQ(node.GetInRange("v", 42, 42), 42);
  EXPECT_EQ(ConfigErrorOf([&] { node.GetInRange("v", 0, 10); }).message,
            Prefix() + "expected a value in [0, 10], got '42'");
  EXPECT_EQ(ConfigErrorOf([&] { node.GetInRange("v", 0.5, 1.5); }).message,
            Prefix() + "expected a value in [0.5, 1.5], got '42'");
  EXPECT_EQ(node.GetInRange("absent", 1U, 4U, 3U), 3U);
  EXPECT_FALSE(ConfigErrorOf([&] { node.GetInRange("v", 0, 10, 5); }).message.empty());

  const Node size = With("2GiB");
  EXPECT_EQ(size.GetInRange("v", ByteSize{0}, ByteSize{std::uint64_t{4} << 30}).bytes, std::uint64_t{2} << 30);
  EXPECT_EQ(ConfigErrorOf([&] { size.GetInRange("v", ByteSize{1}, ByteSize{1024}); }).message,
            Prefix() + "expected a value in [1, 1024], got '2GiB'");
}

enum class Order { kSequential, kHalton };

TEST_F(ConfigValues, EnumsListTheChoices) {
  const std::vector<std::pair<std::string, Order>> choices = {{"sequential", Order::kSequential},
                                                              {"halton", Order::kHalton}};
  EXPECT_EQ(With("halton").GetEnum("v", choices), Order::kHalton);
  EXPECT_EQ(With("sequential").GetEnum("v", choices, Order::kHalton), Order::kSequential);
  EXPECT_EQ(With("x").GetEnum("absent", choices, Order::kHalton), Order::kHalton);
  const Node node = With("Halton");
  EXPECT_EQ(ConfigErrorOf([&] { node.GetEnum("v", choices); }).message,
            Prefix() + "expected one of sequential, halton, got 'Halton'");
  EXPECT_EQ(ConfigErrorOf([&] { node.GetEnum("v", choices, Order::kSequential); }).message,
            Prefix() + "expected one of sequential, halton, got 'Halton'");
}

TEST_F(ConfigValues, TextAsEveryType) {
  document_ = Document::Parse(Config("  <A>true</A>\n  <B>-3</B>\n  <C>1.25</C>\n  <D>4KiB</D>\n  "
                                     "<E> word </E>\n  <F>nan</F>\n"),
                              "t.xml", TestMarkers());
  const Node root = document_.Root();
  EXPECT_TRUE(root.Child("A").TextAs<bool>());
  EXPECT_EQ(root.Child("B").TextAs<std::int64_t>(), -3);
  EXPECT_FLOAT_EQ(root.Child("C").TextAs<float>(), 1.25F);
  EXPECT_EQ(root.Child("D").TextAs<ByteSize>().bytes, 4096U);
  EXPECT_EQ(root.Child("E").TextAs<std::string>(), "word");
  EXPECT_EQ(ConfigErrorOf([&] { root.Child("F").TextAs<double>(); }).message,
            "t.xml:8: text of <F>: expected a finite number, got 'nan'");
}

}  // namespace
}  // namespace btf::config
