#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/text/FontLocator.hpp"

using namespace ves;

TEST(FontLocator, FindsDejaVuSansRegularAndBold)
{
    const std::string regular = findFontFile();
    EXPECT_TRUE(std::filesystem::is_regular_file(regular)) << regular;
    EXPECT_NE(regular.find("DejaVuSans"), std::string::npos) << regular;
    const std::string bold = findFontFile("DejaVu Sans", true);
    EXPECT_TRUE(std::filesystem::is_regular_file(bold)) << bold;
    EXPECT_NE(bold, regular);
    EXPECT_NE(bold.find("Bold"), std::string::npos) << bold;
}

TEST(FontLocator, UnknownFamilyFallsBackToAnInstalledFont)
{
    const std::string file = findFontFile("No Such Family 4711");
    EXPECT_TRUE(std::filesystem::is_regular_file(file)) << file;
}

TEST(FontLocator, NoFontsThrowsWithWhatWasSearchedAndTheRemedy)
{
    // A private configuration whose only font directory is empty.
    const auto dir = std::filesystem::temp_directory_path() / "ves_font_locator_test";
    std::filesystem::create_directories(dir / "fonts");
    const auto conf = dir / "fonts.conf";
    std::ofstream(conf) << "<?xml version=\"1.0\"?>\n<fontconfig><dir>" << (dir / "fonts").string()
                        << "</dir><cachedir>" << (dir / "cache").string() << "</cachedir></fontconfig>\n";
    try {
        findFontFile("DejaVu Sans", false, conf);
        FAIL() << "expected std::runtime_error";
    } catch (const std::runtime_error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("DejaVu Sans"), std::string::npos) << message;
        EXPECT_NE(message.find("fontconfig"), std::string::npos) << message;
        EXPECT_NE(message.find("fonts-dejavu-core"), std::string::npos) << message;
    }
    EXPECT_THROW(findFontFile("DejaVu Sans", false, dir / "missing.conf"), std::runtime_error);
    std::filesystem::remove_all(dir);
}
