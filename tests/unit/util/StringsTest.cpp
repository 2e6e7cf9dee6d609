// The shared ASCII string helpers, against hand-written expectations (no other implementation).
#include <gtest/gtest.h>

#include <clocale>
#include <string>
#include <vector>

#include "core/util/Strings.hpp"

namespace {

using ves::splitLines;
using ves::splitOn;

std::vector<std::string> strings(const std::vector<std::string_view>& views)
{
    return {views.begin(), views.end()};
}

TEST(Strings, LowerCaseIsAsciiOnlyAndLeavesUtf8Alone)
{
    EXPECT_EQ(ves::toLowerAscii("LIVER_Left 12"), "liver_left 12");
    EXPECT_EQ(ves::toLowerAscii(""), "");
    // "Ä" in UTF-8 is C3 84: both bytes pass through (a locale-dependent tolower may change them).
    EXPECT_EQ(ves::toLowerAscii("\xC3\x84X"), "\xC3\x84x");
    EXPECT_EQ(ves::upperAscii('z'), 'Z');
    EXPECT_EQ(ves::upperAscii('{'), '{');
    EXPECT_EQ(ves::lowerAscii('@'), '@'); // the byte before 'A'
    EXPECT_EQ(ves::lowerAscii('['), '['); // the byte after 'Z'
}

TEST(Strings, TrimRemovesEveryAsciiSpaceAndNothingElse)
{
    EXPECT_EQ(ves::trimView(" \t\r\n\f\vkidney \n"), "kidney");
    EXPECT_EQ(ves::trimView("  "), "");
    EXPECT_EQ(ves::trimView(""), "");
    EXPECT_EQ(ves::trimView("a b"), "a b");
    EXPECT_EQ(ves::trimView("\xC2\xA0x"), "\xC2\xA0x"); // a UTF-8 no-break space is not ASCII space
    EXPECT_EQ(ves::trimmedString("\tx\t"), "x");
}

TEST(Strings, SuffixTests)
{
    EXPECT_TRUE(ves::endsWith("ct.nii.gz", ".nii.gz"));
    EXPECT_FALSE(ves::endsWith("ct.NII.GZ", ".nii.gz"));
    EXPECT_TRUE(ves::endsWithNoCase("ct.NII.GZ", ".nii.gz"));
    EXPECT_TRUE(ves::endsWith("x", ""));
    EXPECT_FALSE(ves::endsWith("gz", ".gz")); // suffix longer than the string
    EXPECT_FALSE(ves::endsWithNoCase("", ".nii"));
}

TEST(Strings, SplitKeepsEmptyFields)
{
    EXPECT_EQ(strings(splitOn("a,,b", ',')), (std::vector<std::string>{"a", "", "b"}));
    EXPECT_EQ(strings(splitOn("", ',')), (std::vector<std::string>{""}));
    EXPECT_EQ(strings(splitOn(",", ',')), (std::vector<std::string>{"", ""}));
    EXPECT_EQ(strings(splitOn("abc", ',')), (std::vector<std::string>{"abc"}));
}

TEST(Strings, LinesAcceptLfCrlfAndABom)
{
    EXPECT_EQ(strings(splitLines("\xEF\xBB\xBFone\r\ntwo\nthree")), (std::vector<std::string>{"one", "two", "three"}));
    EXPECT_EQ(strings(splitLines("one\n")), (std::vector<std::string>{"one"}));
    EXPECT_EQ(strings(splitLines("one\n\n")), (std::vector<std::string>{"one", ""}));
    EXPECT_TRUE(splitLines("").empty());
    EXPECT_EQ(strings(splitLines("a\r")), (std::vector<std::string>{"a"}));
    EXPECT_EQ(strings(splitLines("a\rb")), (std::vector<std::string>{"a\rb"})); // a lone CR is not a line end
}

} // namespace
