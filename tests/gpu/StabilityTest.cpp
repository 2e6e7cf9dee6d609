// Numerical stability of the composition model: the GLSL functions (through a compute-shader
// harness), the C++ twin in float, and the double reference, on the hard cases: importance
// differences of +-1e4, opacities exactly 0 and 1, accumulated opacity 0, 1e-30 and 1 - 1e-7.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "GpuTestSupport.hpp"
#include "core/Composition.hpp"
#include "render/GlObjects.hpp"
#include "render/ShaderProgram.hpp"
#include "tools/EglContext.hpp"

using namespace ves;

namespace {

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

std::vector<Case> hardCases()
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

std::vector<Result> evaluateOnGpu(const std::vector<Case>& cases)
{
    context();
    gl::Program program = buildComputeProgram("tests/composition_harness.comp", {});
    std::vector<float> in;
    for (const Case& c : cases) {
        const float v[12] = {float(c.accColor.r),    float(c.accColor.g), float(c.accColor.b), float(c.accAlpha),
                             float(c.accImportance), float(c.color.r),    float(c.color.g),    float(c.color.b),
                             float(c.alpha),         float(c.importance), float(c.mode),       0.0f};
        in.insert(in.end(), v, v + 12);
    }
    gl::Buffer input = gl::createBuffer(), output = gl::createBuffer();
    glNamedBufferData(input.id(), static_cast<GLsizeiptr>(in.size() * 4), in.data(), GL_STATIC_DRAW);
    glNamedBufferData(output.id(), static_cast<GLsizeiptr>(cases.size() * 8 * 4), nullptr, GL_STATIC_READ);
    glUseProgram(program.id());
    glProgramUniform1ui(program.id(), glGetUniformLocation(program.id(), "u_count"), static_cast<GLuint>(cases.size()));
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, input.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, output.id());
    glDispatchCompute(static_cast<GLuint>((cases.size() + 63) / 64), 1, 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    std::vector<float> out(cases.size() * 8);
    glGetNamedBufferSubData(output.id(), 0, static_cast<GLsizeiptr>(out.size() * 4), out.data());
    glUseProgram(0);
    gl::checkGlError("running the composition harness");
    std::vector<Result> results;
    for (std::size_t i = 0; i < cases.size(); ++i)
        results.push_back({{out[i * 8], out[i * 8 + 1], out[i * 8 + 2]}, out[i * 8 + 3], out[i * 8 + 4]});
    return results;
}

std::string describe(const Case& c)
{
    std::ostringstream s;
    s << (c.mode ? "importance" : "front-to-back") << " A=" << c.accAlpha << " J=" << c.accImportance
      << " a=" << c.alpha << " I=" << c.importance;
    return s.str();
}

// Every output finite and in range: colour channels in [0, A], A in [0, 1], J >= previous J.
void expectValid(const Result& r, const Case& c, const std::string& who)
{
    for (int k = 0; k < 3; ++k) {
        ASSERT_TRUE(std::isfinite(r.color[k])) << who << " " << describe(c);
        EXPECT_GE(r.color[k], -1e-6) << who << " " << describe(c);
        EXPECT_LE(r.color[k], r.alpha + 1e-5) << who << " " << describe(c);
    }
    ASSERT_TRUE(std::isfinite(r.alpha)) << who << " " << describe(c);
    EXPECT_GE(r.alpha, c.accAlpha - 1e-6) << who << " " << describe(c);
    EXPECT_LE(r.alpha, 1.0) << who << " " << describe(c);
    ASSERT_TRUE(std::isfinite(r.importance)) << who << " " << describe(c);
    EXPECT_GE(r.importance, c.accImportance * (1 - 1e-6) - 1e-6) << who << " " << describe(c);
}

} // namespace

TEST(Stability, CppFloatAndGlslAgreeWithTheDoubleReferenceOnHardCases)
{
    const std::vector<Case> cases = hardCases();
    const std::vector<Result> gpu = evaluateOnGpu(cases);
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const Case& c = cases[i];
        const Result ref = evaluate<double>(c);
        const Result cpuFloat = evaluate<float>(c);
        expectValid(ref, c, "double");
        expectValid(cpuFloat, c, "float");
        expectValid(gpu[i], c, "glsl");
        // Tolerance: float rounding of inputs like 1 - 1e-7 (which is 1 - 1.19e-7 in float)
        // moves results by up to ~1e-6 in colour and opacity; J is compared relative to its size.
        for (const Result* r : {&cpuFloat, &gpu[i]}) {
            const char* who = r == &cpuFloat ? "float" : "glsl";
            for (int k = 0; k < 3; ++k)
                EXPECT_NEAR(r->color[k], ref.color[k], 2e-5) << who << " " << describe(c);
            EXPECT_NEAR(r->alpha, ref.alpha, 2e-6) << who << " " << describe(c);
            EXPECT_NEAR(r->importance, ref.importance, 1e-5 * (1.0 + std::abs(ref.importance)))
                << who << " " << describe(c);
        }
    }
}

TEST(Stability, ZeroGlobalWeightIsExactlyFrontToBack)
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

TEST(Stability, HundredThousandSamplesStayBounded)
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

TEST(Stability, SilhouettenessIsFiniteAtTheExtremes)
{
    for (double g : {0.0, 1e-30, 0.5, 1.0})
        for (double vn : {-1.0, 0.0, 1.0})
            for (double s2 : {0.4, 3.0}) {
                const double v = silhouetteness(g, vn, 0.4, s2, 0.5);
                EXPECT_TRUE(std::isfinite(v));
                EXPECT_GE(v, 0.0);
                EXPECT_LE(v, 1.0);
            }
    EXPECT_EQ(silhouetteness(1.0, 1.0, 0.4, 3.0, 0.5), 0.0); // facing the viewer: no silhouette
    EXPECT_GT(silhouetteness(1.0, 0.0, 0.4, 3.0, 0.5), 0.0); // grazing: silhouette
}
