// Every case of the hostile-input catalogue through the core loaders, as the app and the CLI
// load them: rejected cases throw a LoadError holding every fragment and change nothing (a
// session leaves the scene byte-for-byte as it was); warned cases load with the warning. Messages
// stay readable: one line-sized message, a handful of warnings, however large the input.
#include <chrono>
#include <iostream>
#include <set>

#include "HostileCatalogue.hpp"
#include "TestUtil.hpp"
#include "core/Error.hpp"
#include "core/io/SessionFile.hpp"

using namespace ves;
using namespace ves::hostile;

namespace {

constexpr std::size_t kMaxMessageChars = 600;
constexpr std::size_t kMaxWarnings = 3;

std::string joined(const std::vector<std::string>& lines)
{
    std::string out;
    for (const std::string& l : lines)
        out += l + "\n";
    return out;
}

// Loads the case as the window does: the data set, then the session over its initial scene.
// Returns the error message, or "" when everything loaded; `warnings` collects the warnings.
std::string load(const HostileCase& c, std::vector<std::string>& warnings, bool& sceneUnchanged)
{
    sceneUnchanged = true;
    Diagnostics diagnostics;
    try {
        const Dataset data = loadDataset(c.spec, diagnostics);
        if (!c.session.empty()) {
            Scene scene = makeInitialScene(data);
            const std::string before = writeSessionJson(scene);
            try {
                loadSessionFile(scene, c.session, diagnostics);
            } catch (const LoadError&) {
                sceneUnchanged = writeSessionJson(scene) == before;
                throw;
            }
        }
    } catch (const LoadError& e) {
        warnings = diagnostics.warnings;
        return e.what();
    }
    warnings = diagnostics.warnings;
    return "";
}

} // namespace

TEST(HostileCatalogue, EveryCaseGetsItsMessageAndChangesNothing)
{
    test::TempDir dir;
    const auto written = std::chrono::steady_clock::now();
    const std::vector<HostileCase> cases = writeCatalogue(dir.path());
    std::cout << "wrote " << cases.size() << " hostile inputs in "
              << std::chrono::duration<double>(std::chrono::steady_clock::now() - written).count() << " s\n";
    ASSERT_GE(cases.size(), 70u) << "the catalogue lost cases";
    std::set<std::string> names;
    // The good data set itself loads cleanly, so each case fails only for what it breaks.
    {
        HostileCase good;
        good.spec = baseSpec(dir.path());
        std::vector<std::string> warnings;
        bool unchanged = true;
        ASSERT_EQ(load(good, warnings, unchanged), "");
        EXPECT_TRUE(warnings.empty()) << joined(warnings);
    }
    for (const HostileCase& c : cases) {
        SCOPED_TRACE(c.name + ": " + c.input);
        EXPECT_TRUE(names.insert(c.name).second) << "name given twice";
        EXPECT_FALSE(c.fragments.empty()) << "a case must say what message it expects";
        std::vector<std::string> warnings;
        bool sceneUnchanged = true;
        const auto start = std::chrono::steady_clock::now();
        const std::string error = load(c, warnings, sceneUnchanged);
        // Not a timed assertion: a case that takes long is worth knowing about.
        if (const auto s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); s > 1.0)
            std::cout << c.name << " took " << s << " s\n";
        const std::string text = c.outcome == Outcome::Rejected ? error : joined(warnings);
        if (c.outcome == Outcome::Rejected) {
            EXPECT_FALSE(error.empty()) << "loaded although it should be rejected";
            EXPECT_TRUE(sceneUnchanged) << "a rejected session changed the scene";
            EXPECT_LE(error.size(), kMaxMessageChars) << error;
        } else {
            EXPECT_EQ(error, "") << "rejected although a warning would do";
            EXPECT_LE(warnings.size(), kMaxWarnings) << text;
            for (const std::string& w : warnings)
                EXPECT_LE(w.size(), kMaxMessageChars) << w;
        }
        for (const std::string& f : c.fragments)
            EXPECT_NE(text.find(f), std::string::npos) << "message lacks \"" << f << "\":\n" << text;
    }
}
