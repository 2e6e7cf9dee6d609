// Fuzz target: the transfer function reader (parseTransferFunctionJson) on arbitrary bytes. An
// accepted TF must hold what the reader promises (sorted points, values in range), give finite
// colours and opacities in 0..1 over the CT domain, and round-trip exactly through the writer.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>
#include <string_view>

#include "FuzzCheck.hpp"
#include "core/Error.hpp"
#include "core/model/TransferFunction.hpp"

namespace {

using ves::fuzz::require;

bool inUnit(double v)
{
    return std::isfinite(v) && v >= 0.0 && v <= 1.0;
}

void checkPromises(const ves::TransferFunction& tf)
{
    require(!tf.color.empty() && !tf.opacity.empty(), "an accepted TF has an empty point list");
    for (std::size_t i = 0; i < tf.color.size(); ++i) {
        require(std::isfinite(tf.color[i].hu), "non-finite colour HU");
        require(i == 0 || tf.color[i - 1].hu <= tf.color[i].hu, "colour points not sorted");
        for (int c = 0; c < 3; ++c)
            require(inUnit(tf.color[i].rgb[c]), "colour component outside 0..1");
    }
    for (std::size_t i = 0; i < tf.opacity.size(); ++i) {
        require(std::isfinite(tf.opacity[i].hu), "non-finite opacity HU");
        require(i == 0 || tf.opacity[i - 1].hu <= tf.opacity[i].hu, "opacity points not sorted");
        require(inUnit(tf.opacity[i].opacityPerMm), "opacity outside 0..1");
    }
    // The TF table samples HU -1024..3071 (the texture domain); every sample must be usable.
    for (double hu = -1024.0; hu <= 3071.0; hu += 127.96875) {
        const glm::vec3 c = tf.colorAt(hu);
        for (int k = 0; k < 3; ++k)
            require(inUnit(c[k]), "colorAt(" + std::to_string(hu) + ") is outside 0..1");
        require(inUnit(tf.opacityAt(hu)), "opacityAt(" + std::to_string(hu) + ") is outside 0..1");
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string_view json(reinterpret_cast<const char*>(data), size);
    ves::TransferFunction tf;
    try {
        tf = ves::parseTransferFunctionJson(json, "fuzz.json");
    } catch (const ves::LoadError&) {
        return 0; // the documented error path
    } catch (const std::exception& e) {
        ves::fuzz::rejectedWithoutLoadError(e);
    }
    checkPromises(tf);
    const std::string written = ves::writeTransferFunctionJson(tf);
    ves::TransferFunction back;
    try {
        back = ves::parseTransferFunctionJson(written, "written.json");
    } catch (const std::exception& e) {
        ves::fuzz::invariantBroken(std::string("the writer's output does not parse: ") + e.what() + "\n" + written);
    }
    require(back.color.size() == tf.color.size() && back.opacity.size() == tf.opacity.size(),
            "point counts changed in a round trip");
    for (std::size_t i = 0; i < tf.color.size(); ++i)
        require(back.color[i].hu == tf.color[i].hu && back.color[i].rgb == tf.color[i].rgb,
                "a colour point changed in a round trip");
    for (std::size_t i = 0; i < tf.opacity.size(); ++i)
        require(back.opacity[i].hu == tf.opacity[i].hu && back.opacity[i].opacityPerMm == tf.opacity[i].opacityPerMm,
                "an opacity point changed in a round trip");
    return 0;
}
