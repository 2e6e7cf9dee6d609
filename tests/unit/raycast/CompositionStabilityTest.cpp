// Numerical stability of the composition model's C++ twin (core/raycast/Composition.hpp) on the
// hard cases, without GL. tests/gpu/StabilityGpuTest.cpp runs the same cases through the GLSL
// functions and compares both with the double reference.
#include <cmath>

#include <gtest/gtest.h>

#include "CompositionCases.hpp"

using namespace ves;
using namespace ves::test;

TEST(CompositionStability, ZeroGlobalWeightIsExactlyFrontToBack)
{
    // With every importance 0 the importance-aware path reduces to front-to-back bit for bit.
    for (const Case& c : hardCases()) {
        Case plain = c, importance = c;
        plain.mode = 0;
        importance.mode = 1;
        plain.accImportance = importance.accImportance = 0.0;
        plain.importance = importance.importance = 0.0;
        const Result a = evaluate<float>(plain), b = evaluate<float>(importance);
        EXPECT_EQ(a.alpha, b.alpha) << describe(c);
        for (int k = 0; k < 3; ++k)
            EXPECT_EQ(a.color[k], b.color[k]) << describe(c);
    }
}

TEST(CompositionStability, HundredThousandSamplesStayBounded)
{
    RayState<float> s;
    RayState<double> ref;
    for (int i = 0; i < 100000; ++i) {
        const float a = (i % 7 == 0) ? 0.0f : 1e-5f * static_cast<float>(i % 13);
        const float importance = static_cast<float>((i * 7919) % 1000) * 0.01f;
        compositeImportanceAware(s, glm::vec3(0.5f, 0.25f, 1.0f), a, importance);
        compositeImportanceAware(ref, glm::dvec3(0.5, 0.25, 1.0), static_cast<double>(a),
                                 static_cast<double>(importance));
    }
    EXPECT_TRUE(std::isfinite(s.alpha) && s.alpha <= 1.0f);
    EXPECT_NEAR(s.alpha, ref.alpha, 1e-3);
    for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(s.color[k], ref.color[k], 1e-3);
}

TEST(CompositionStability, SilhouettenessIsFiniteAtTheExtremes)
{
    for (double g : {0.0, 1e-30, 0.5, 1.0})
        for (double vn : {-1.0, 0.0, 1.0})
            for (double s2 : {0.4, 3.0})
                for (double p : {0.0, 0.5, 10.0}) { // the ends of the exponent's declared range
                    const double v = silhouetteness(g, vn, 0.4, s2, p);
                    EXPECT_TRUE(std::isfinite(v));
                    EXPECT_GE(v, 0.0);
                    EXPECT_LE(v, 1.0);
                }
    EXPECT_EQ(silhouetteness(1.0, 1.0, 0.4, 3.0, 0.5), 0.0); // facing the viewer: no silhouette
    EXPECT_GT(silhouetteness(1.0, 0.0, 0.4, 3.0, 0.5), 0.0); // grazing: silhouette
}
