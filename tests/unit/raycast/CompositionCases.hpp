#pragma once
// The hard cases of the composition model (core/raycast/Composition.hpp): importance differences
// of +-1e4, opacities exactly 0 and 1, accumulated opacity 0, 1e-30 and 1 - 1e-7, both
// compositions. Shared by the unit tests of the C++ twin (CompositionStabilityTest.cpp) and the
// GPU test that runs the same cases through the GLSL functions (tests/gpu/StabilityGpuTest.cpp).
#include <sstream>
#include <string>
#include <vector>

#include "core/raycast/Composition.hpp"

namespace ves::test {

struct Case {
    glm::dvec3 accColor;
    double accAlpha, accImportance;
    glm::dvec3 color;
    double alpha, importance;
    int mode; // 0 front-to-back, 1 importance-aware
};

struct Result {
    glm::dvec3 color;
    double alpha, importance;
};

inline std::vector<Case> hardCases()
{
    std::vector<Case> cases;
    const double alphasAcc[] = {0.0, 1e-30, 1e-7, 0.3, 0.5, 1.0 - 1e-7, 1.0};
    const double alphas[] = {0.0, 1e-30, 1e-6, 0.01, 0.5, 1.0 - 1e-7, 1.0};
    const double importanceDiffs[] = {-1e4, -50.0, -1.0, -1e-6, 0.0, 1e-6, 1.0, 50.0, 1e4};
    const double baseImportances[] = {0.0, 1.0, 1e4};
    for (double accA : alphasAcc)
        for (double a : alphas)
            for (double di : importanceDiffs)
                for (double j : baseImportances)
                    for (int mode = 0; mode < 2; ++mode) {
                        // A premultiplied colour can never exceed its opacity.
                        const glm::dvec3 accC = glm::dvec3(0.2, 0.7, 1.0) * accA;
                        cases.push_back({accC, accA, j, {0.9, 0.1, 0.5}, a, j + di, mode});
                    }
    return cases;
}

// One composition step of the C++ twin in T (float as the shader, double as the reference).
template <typename T> Result evaluate(const Case& c)
{
    RayState<T> s;
    s.color = glm::vec<3, T>(c.accColor);
    s.alpha = static_cast<T>(c.accAlpha);
    s.importance = static_cast<T>(c.accImportance);
    const glm::vec<3, T> color(c.color);
    if (c.mode == 0)
        compositeFrontToBack(s, color, static_cast<T>(c.alpha));
    else
        compositeImportanceAware(s, color, static_cast<T>(c.alpha), static_cast<T>(c.importance));
    return {glm::dvec3(s.color), static_cast<double>(s.alpha), static_cast<double>(s.importance)};
}

inline std::string describe(const Case& c)
{
    std::ostringstream s;
    s << (c.mode ? "importance" : "front-to-back") << " A=" << c.accAlpha << " J=" << c.accImportance
      << " a=" << c.alpha << " I=" << c.importance;
    return s.str();
}

} // namespace ves::test
