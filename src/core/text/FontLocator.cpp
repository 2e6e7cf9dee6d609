#include "core/text/FontLocator.hpp"

#include <memory>
#include <stdexcept>
#include <system_error>

#include <fontconfig/fontconfig.h>

namespace ves {

namespace {

struct PatternDeleter {
    void operator()(FcPattern* p) const { FcPatternDestroy(p); }
};
using PatternPtr = std::unique_ptr<FcPattern, PatternDeleter>;

struct ConfigDeleter {
    void operator()(FcConfig* c) const { FcConfigDestroy(c); }
};
using ConfigPtr = std::unique_ptr<FcConfig, ConfigDeleter>;

std::string describe(const std::string& family, bool bold)
{
    return "'" + family + "' (" + (bold ? "bold" : "regular") + ", scalable)";
}

[[noreturn]] void fail(const std::string& family, bool bold, const std::string& why)
{
    throw std::runtime_error("findFontFile: looked for a font " + describe(family, bold) + " but " + why +
                             ". Install a scalable font, e.g. `apt-get install fonts-dejavu-core`, and "
                             "check `fc-match \"" +
                             family + "\"`.");
}

// `config` may be null: fontconfig then uses its current (system) configuration.
std::string match(FcConfig* config, const std::string& family, bool bold)
{
    PatternPtr pattern(FcPatternCreate());
    if (!pattern)
        fail(family, bold, "fontconfig could not allocate a pattern");
    FcPatternAddString(pattern.get(), FC_FAMILY, reinterpret_cast<const FcChar8*>(family.c_str()));
    FcPatternAddInteger(pattern.get(), FC_WEIGHT, bold ? FC_WEIGHT_BOLD : FC_WEIGHT_REGULAR);
    FcPatternAddInteger(pattern.get(), FC_SLANT, FC_SLANT_ROMAN);
    FcPatternAddBool(pattern.get(), FC_SCALABLE, FcTrue);
    if (!FcConfigSubstitute(config, pattern.get(), FcMatchPattern))
        fail(family, bold, "fontconfig could not apply its substitution rules");
    FcDefaultSubstitute(pattern.get());

    FcResult result = FcResultNoMatch;
    PatternPtr font(FcFontMatch(config, pattern.get(), &result));
    if (!font || result != FcResultMatch)
        fail(family, bold, "fontconfig found nothing (no fonts installed or configured?)");

    // FC_SCALABLE in the request is only a preference; bitmap-only fonts cannot be sized freely.
    FcBool scalable = FcFalse;
    if (FcPatternGetBool(font.get(), FC_SCALABLE, 0, &scalable) != FcResultMatch || !scalable)
        fail(family, bold, "fontconfig found only non-scalable (bitmap) fonts");
    FcChar8* file = nullptr;
    if (FcPatternGetString(font.get(), FC_FILE, 0, &file) != FcResultMatch || !file)
        fail(family, bold, "fontconfig's match has no file name");
    std::string path(reinterpret_cast<const char*>(file));
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        fail(family, bold, "fontconfig's match '" + path + "' is not an existing file (stale cache? run fc-cache)");
    return path;
}

} // namespace

std::string findFontFile(const std::string& family, bool bold)
{
    if (!FcInit())
        fail(family, bold, "fontconfig could not be initialised");
    return match(nullptr, family, bold);
}

std::string findFontFile(const std::string& family, bool bold, const std::filesystem::path& configFile)
{
    ConfigPtr config(FcConfigCreate());
    if (!config)
        fail(family, bold, "fontconfig could not create a configuration");
    if (!FcConfigParseAndLoad(config.get(), reinterpret_cast<const FcChar8*>(configFile.c_str()), FcTrue))
        fail(family, bold, "fontconfig could not read the configuration '" + configFile.string() + "'");
    if (!FcConfigBuildFonts(config.get()))
        fail(family, bold, "fontconfig could not build the font list of '" + configFile.string() + "'");
    return match(config.get(), family, bold);
}

} // namespace ves
