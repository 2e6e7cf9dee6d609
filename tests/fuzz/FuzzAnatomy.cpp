// Fuzz target: the anatomy description reader (parseAnatomyXml) on arbitrary bytes. A document it
// accepts must survive the writer: writeAnatomyXml's output parses again to the same description
// (same XML when written a second time, same number of labels).
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>
#include <string_view>

#include "FuzzCheck.hpp"
#include "core/Error.hpp"
#include "core/model/Anatomy.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string_view xml(reinterpret_cast<const char*>(data), size);
    ves::Anatomy anatomy;
    try {
        anatomy = ves::parseAnatomyXml(xml, "fuzz.xml");
    } catch (const ves::LoadError&) {
        return 0; // the documented error path
    } catch (const std::exception& e) {
        ves::fuzz::rejectedWithoutLoadError(e);
    }
    const std::string written = ves::writeAnatomyXml(anatomy);
    ves::Anatomy again;
    try {
        again = ves::parseAnatomyXml(written, "written.xml");
    } catch (const std::exception& e) {
        ves::fuzz::invariantBroken(std::string("the writer's output does not parse: ") + e.what() + "\n" + written);
    }
    ves::fuzz::require(again.labelCount() == anatomy.labelCount(), "the label count changed in a round trip");
    const std::string rewritten = ves::writeAnatomyXml(again);
    ves::fuzz::require(rewritten == written,
                       "writing the parsed output again differs:\n" + written + "\n---\n" + rewritten);
    return 0;
}
