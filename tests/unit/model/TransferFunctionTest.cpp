// Transfer functions (core/model/TransferFunction.hpp): the exact opacity correction, the JSON
// files and their interpolation, bad files rejected with the reason.
#include <cmath>

#include "TestUtil.hpp"
#include "core/Error.hpp"
#include "core/model/TransferFunction.hpp"

using namespace ves;
using namespace ves::test;

TEST(TransferFunction, OpacityCorrectionIsExactAtTheExtremes)
{
    EXPECT_EQ(correctedOpacity(0.0, 2.0), 0.0);
    EXPECT_EQ(correctedOpacity(1.0, 0.001), 1.0);
    EXPECT_EQ(correctedOpacity(-0.1, 1.0), 0.0);
    EXPECT_NEAR(correctedOpacity(0.5, 1.0), 0.5, 1e-15);
    EXPECT_NEAR(correctedOpacity(0.5, 2.0), 0.75, 1e-15);
    // Tiny opacity and step: no cancellation (the naive 1 - pow(1 - a, d) loses all digits).
    EXPECT_NEAR(correctedOpacity(1e-12, 0.25) / 0.25e-12, 1.0, 1e-9);
    // Composition of two half steps equals one full step.
    const double half = correctedOpacity(0.3, 0.5);
    EXPECT_NEAR(1.0 - (1.0 - half) * (1.0 - half), 0.3, 1e-15);
}

TEST(TransferFunction, JsonRoundTripAndInterpolation)
{
    const TransferFunction tf = parseTransferFunctionJson(
        R"({"color": [[-1000, 0, 0, 0], [1000, 1, 0.5, 0]], "opacity": [[0, 0], [100, 0.5]]})", "t");
    EXPECT_NEAR(tf.colorAt(0).r, 0.5f, 1e-6);
    EXPECT_NEAR(tf.opacityAt(50), 0.25, 1e-12);
    EXPECT_EQ(tf.opacityAt(-500), 0.0);
    EXPECT_EQ(tf.opacityAt(5000), 0.5);
    const TransferFunction back = parseTransferFunctionJson(writeTransferFunctionJson(tf), "w");
    EXPECT_EQ(back.color.size(), 2u);
    EXPECT_NEAR(back.opacityAt(50), 0.25, 1e-12);
}

TEST(TransferFunction, BadFilesAreRejected)
{
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"{", "malformed JSON"},
        {"[]", "JSON object"},
        {R"({"color": [[0,0,0,0]]})", "\"opacity\""},
        {R"({"color": [[0,0,0]], "opacity": [[0,1]]})", "array of 4"},
        {R"({"color": [[0,2,0,0]], "opacity": [[0,1]]})", "0..1"},
        {R"({"color": [[0,0,0,0]], "opacity": [[0,1.5]]})", "0..1"},
        {R"({"color": [[5,0,0,0],[1,0,0,0]], "opacity": [[0,1]]})", "sorted"},
        {R"({"color": [[0,0,0,0]], "opacity": [[0,1]], "extra": 1})", "unknown key"},
    };
    for (const auto& [json, fragment] : cases)
        expectThrowsWith([&] { parseTransferFunctionJson(json, "tf.json"); }, {"tf.json", fragment});
}
