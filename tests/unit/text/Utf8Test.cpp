#include <gtest/gtest.h>

#include <random>

#include "core/text/Utf8.hpp"

using namespace ves;

namespace {
constexpr char32_t kR = kReplacementCharacter;
} // namespace

TEST(Utf8, DecodesLabelsInSeveralScripts)
{
    EXPECT_EQ(decodeUtf8("Vertebra L3"), U"Vertebra L3");
    EXPECT_EQ(decodeUtf8("Matstrupe"), U"Matstrupe");
    const std::u32string oesophagus = decodeUtf8("\xC3\x96sophagus"); // "Ösophagus"
    ASSERT_EQ(oesophagus.size(), 9u);
    EXPECT_EQ(oesophagus[0], U'\u00D6');
    EXPECT_EQ(decodeUtf8("Matstrupe/Buksp\xC3\xB6ttk\xC3\xB6rtel"), U"Matstrupe/Buksp\u00F6ttk\u00F6rtel");
    EXPECT_EQ(decodeUtf8("\xE9\xA3\x9F\xE9\x81\x93"), U"\u98DF\u9053"); // CJK "oesophagus", 3-byte forms
    EXPECT_EQ(decodeUtf8("\xF0\x9F\xA6\xB4 bone"), U"\U0001F9B4 bone"); // 4-byte emoji
    EXPECT_EQ(decodeUtf8("\xF4\x8F\xBF\xBF"), U"\U0010FFFF");           // the largest code point
    EXPECT_EQ(decodeUtf8(""), U"");
}

TEST(Utf8, IllFormedSequencesBecomeReplacementCharacters)
{
    // Overlong forms: C0/C1 leads are never valid; E0 and F0 require a raised second byte.
    EXPECT_EQ(decodeUtf8("\xC0\xAF"), std::u32string({kR, kR}));
    EXPECT_EQ(decodeUtf8("\xE0\x80\xAF"), std::u32string({kR, kR, kR}));
    EXPECT_EQ(decodeUtf8("\xF0\x80\x80\xAF"), std::u32string({kR, kR, kR, kR}));
    // UTF-16 surrogates encoded as UTF-8 (CESU-8).
    EXPECT_EQ(decodeUtf8("\xED\xA0\x80"), std::u32string({kR, kR, kR}));
    // Above U+10FFFF.
    EXPECT_EQ(decodeUtf8("\xF4\x90\x80\x80"), std::u32string({kR, kR, kR, kR}));
    EXPECT_EQ(decodeUtf8("\xF5\xFF"), std::u32string({kR, kR}));
    // Stray continuation bytes.
    EXPECT_EQ(decodeUtf8("a\x80\xBF"
                         "b"),
              std::u32string({U'a', kR, kR, U'b'}));
    // Truncated sequences: one U+FFFD for the valid prefix, decoding resumes at the next byte.
    EXPECT_EQ(decodeUtf8("\xE9\xA3"), std::u32string({kR}));
    EXPECT_EQ(decodeUtf8("\xF0\x9F\xA6"), std::u32string({kR}));
    EXPECT_EQ(decodeUtf8("\xE9\xA3"
                         "A"),
              std::u32string({kR, U'A'}));
    EXPECT_EQ(decodeUtf8("\xC3"
                         "\xC3\x96"),
              std::u32string({kR, U'\u00D6'}));
    // Embedded NUL is a code point like any other.
    EXPECT_EQ(decodeUtf8(std::string_view("a\0b", 3)), std::u32string({U'a', 0, U'b'}));
}

TEST(Utf8, NeverReadsPastTheEnd)
{
    // A view into a larger buffer: a truncated lead at the view's end must not pick up the
    // continuation bytes that follow in memory.
    const std::string buffer = "x\xC3\x96";
    EXPECT_EQ(decodeUtf8(std::string_view(buffer.data(), 2)), std::u32string({U'x', kR}));
}

TEST(Utf8, EncodeRoundTripsAndRandomBytesAreSafe)
{
    std::mt19937 rng(7);
    std::uniform_int_distribution<std::uint32_t> cp(0, 0x10FFFF);
    std::u32string valid;
    for (int i = 0; i < 2000; ++i) {
        char32_t c = cp(rng);
        if (c >= 0xD800 && c <= 0xDFFF)
            c = U'x';
        valid.push_back(c);
    }
    EXPECT_EQ(decodeUtf8(encodeUtf8(valid)), valid);
    EXPECT_EQ(encodeUtf8(std::u32string({0xD800, 0x110000})), "\xEF\xBF\xBD\xEF\xBF\xBD");

    std::uniform_int_distribution<int> byte(0, 255), length(0, 40);
    for (int i = 0; i < 1000; ++i) {
        std::string s(static_cast<std::size_t>(length(rng)), '\0');
        for (char& ch : s)
            ch = static_cast<char>(byte(rng));
        const std::u32string decoded = decodeUtf8(s);
        EXPECT_LE(decoded.size(), s.size());
        for (char32_t c : decoded)
            EXPECT_TRUE(c <= 0x10FFFF && !(c >= 0xD800 && c <= 0xDFFF));
        // Decoding what we encode gives the same code points (replacements are themselves valid).
        EXPECT_EQ(decodeUtf8(encodeUtf8(decoded)), decoded);
    }
}
