// Tests of config lists (Node::GetList, TextAsList): the separators, empty lists and empty items,
// a bad item named with its file, line, attribute and position, and a German locale while parsing.
#include "config_test_files.h"

#include <gtest/gtest.h>

#include <clocale>
#include <cstdint>
#include <string>
#include <vector>

namespace btf::config {
namespace {

using testing::Config;
using testing::ConfigErrorOf;
using testing::ConfigFiles;
using testing::TestMarkers;

// A one-attribute config "<Input v='...'/>" at line 3 of configs/x.xml.
class ConfigLists : public ::testing::Test {
 protected:
  template <typename T>
  std::vector<T> List(const std::string& value) {
    return With(value).GetList<T>("v");
  }
  template <typename T>
  std::string ErrorFor(const std::string& value) {
    const Node node = With(value);
    return ConfigErrorOf([&] { node.GetList<T>("v"); }).message;
  }
  static std::string Prefix() { return "configs/x.xml:3: attribute 'v' of <Input>: "; }

 private:
  Node With(const std::string& value) {
    document_ = Document::Parse(Config("  <Input v=\"" + value + "\"/>\n"), "configs/x.xml", TestMarkers());
    return document_.Root().Child("Input");
  }
  Document document_;
};

TEST_F(ConfigLists, CommasWhiteSpaceOrBothSeparateItems) {
  const std::vector<double> expected = {0.8, 0.5, 0.3};
  EXPECT_EQ(List<double>("0.8 0.5 0.3"), expected);
  EXPECT_EQ(List<double>("0.8,0.5,0.3"), expected);
  EXPECT_EQ(List<double>(" 0.8 , 0.5,\t0.3 "), expected);
  EXPECT_EQ(List<double>("0.8\n  0.5   0.3"), expected);  // an attribute written over several lines
  EXPECT_EQ(List<std::uint64_t>("0,5,17"), (std::vector<std::uint64_t>{0, 5, 17}));
  EXPECT_EQ(List<int>("-1 +2 3"), (std::vector<int>{-1, 2, 3}));
  EXPECT_EQ(List<unsigned>("7"), std::vector<unsigned>{7});
  EXPECT_EQ(List<float>("1e-4, 1e4"), (std::vector<float>{1e-4F, 1e4F}));
  EXPECT_EQ(List<std::string>("R G  B"), (std::vector<std::string>{"R", "G", "B"}));
  EXPECT_EQ(List<std::string>("diffuse.R,diffuse.G"), (std::vector<std::string>{"diffuse.R", "diffuse.G"}));
}

TEST_F(ConfigLists, ABlankValueIsAnEmptyList) {
  EXPECT_TRUE(List<double>("").empty());
  EXPECT_TRUE(List<int>("   ").empty());
  EXPECT_TRUE(List<std::string>("").empty());
}

TEST_F(ConfigLists, AnEmptyItemIsAnError) {
  EXPECT_EQ(ErrorFor<int>("1,,2"), Prefix() + "item 2 of '1,,2' is empty");
  EXPECT_EQ(ErrorFor<int>("1, ,2"), Prefix() + "item 2 of '1, ,2' is empty");
  EXPECT_EQ(ErrorFor<int>(",1"), Prefix() + "item 1 of ',1' is empty");
  EXPECT_EQ(ErrorFor<int>("1 2,"), Prefix() + "item 3 of '1 2,' is empty");
  EXPECT_EQ(ErrorFor<std::string>(","), Prefix() + "item 1 of ',' is empty");
}

TEST_F(ConfigLists, ABadItemIsNamedWithItsPosition) {
  EXPECT_EQ(ErrorFor<double>("1 x 3"), Prefix() + "item 2 of '1 x 3': expected a number, got 'x'");
  EXPECT_EQ(ErrorFor<double>("1;2"), Prefix() + "item 1 of '1;2': expected a number, got '1;2'");
  EXPECT_EQ(ErrorFor<double>("0 nan"), Prefix() + "item 2 of '0 nan': expected a finite number, got 'nan'");
  EXPECT_EQ(ErrorFor<unsigned>("3 -1"), Prefix() + "item 2 of '3 -1': expected a non-negative integer, got '-1'");
  EXPECT_EQ(ErrorFor<int>("1 2.5"), Prefix() + "item 2 of '1 2.5': expected an integer, got '2.5'");
  EXPECT_EQ(ErrorFor<std::uint64_t>("0 18446744073709551616"),
            Prefix() +
                "item 2 of '0 18446744073709551616': expected an integer from 0 to "
                "18446744073709551615, got '18446744073709551616'");
}

TEST_F(ConfigLists, NumbersIgnoreTheProcessLocale) {
  // Under de_DE strtod reads "2,5" as 2.5 and stops at "2.5"; lists must read neither way.
  const std::string old = std::setlocale(LC_NUMERIC, nullptr);
  if (std::setlocale(LC_NUMERIC, "de_DE.UTF-8") == nullptr) std::setlocale(LC_NUMERIC, "C");
  EXPECT_EQ(List<double>("2.5 0.125"), (std::vector<double>{2.5, 0.125}));
  EXPECT_EQ(List<double>("2,5"), (std::vector<double>{2, 5}));  // a comma separates, always
  EXPECT_EQ(ErrorFor<double>("2.5 1.5e"), Prefix() + "item 2 of '2.5 1.5e': expected a number, got '1.5e'");
  std::setlocale(LC_NUMERIC, old.c_str());
}

TEST(ConfigListText, TextListsAndTheirErrors) {
  const Document document =
      Document::Parse(Config("  <A>1 2\n     3</A>\n  <B>0.5, x</B>\n  <C/>\n"), "t.xml", TestMarkers());
  const Node root = document.Root();
  EXPECT_EQ(root.Child("A").TextAsList<int>(), (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(ConfigErrorOf([&] { root.Child("B").TextAsList<double>(); }).message,
            "t.xml:5: text of <B>: item 2 of '0.5, x': expected a number, got 'x'");
  EXPECT_EQ(ConfigErrorOf([&] { root.Child("C").TextAsList<double>(); }).message, "t.xml:6: <C> needs text content");
}

TEST(ConfigListFile, AnIncludedListIsLocatedInItsOwnFile) {
  ConfigFiles files;
  files.Write("light.xml", "<Light\n   color=\"1 1 one\"/>\n");
  const std::string main = files.Write("main.xml", Config("  <Light src=\"light.xml\"/>\n"));
  const Document document = Document::Load(main, TestMarkers());
  const testing::CaughtError error = ConfigErrorOf([&] { document.Root().Child("Light").GetList<float>("color"); });
  EXPECT_EQ(error.file, files.Path("light.xml"));
  EXPECT_EQ(error.line, 2);
  EXPECT_EQ(error.message, files.Path("light.xml") +
                               ":2: attribute 'color' of <Light>: item 3 of '1 1 one': expected a "
                               "number, got 'one'");
}

}  // namespace
}  // namespace btf::config
