// Numerical stability of the composition model: the GLSL functions (through a compute-shader
// harness), the C++ twin in float, and the double reference, on the hard cases: importance
// differences of +-1e4, opacities exactly 0 and 1, accumulated opacity 0, 1e-30 and 1 - 1e-7.
// The checks of the C++ twin alone are unit tests (tests/unit/raycast/CompositionStabilityTest.cpp).
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../unit/raycast/CompositionCases.hpp"
#include "GpuTestSupport.hpp"
#include "core/raycast/Composition.hpp"
#include "render/GlObjects.hpp"
#include "render/ShaderProgram.hpp"
#include "tools/EglContext.hpp"

using namespace ves;
using namespace ves::test;

namespace {

// Runs a harness compute shader: 12 input floats per case, 8 output floats per case.
std::vector<float> runHarness(const char* shader, const std::vector<float>& in, void (*setUniforms)(GLuint program))
{
    context();
    gl::Program program = buildComputeProgram(shader, {});
    const std::size_t count = in.size() / 12;
    gl::Buffer input = gl::createBuffer(), output = gl::createBuffer();
    glNamedBufferData(input.id(), static_cast<GLsizeiptr>(in.size() * 4), in.data(), GL_STATIC_DRAW);
    glNamedBufferData(output.id(), static_cast<GLsizeiptr>(count * 8 * 4), nullptr, GL_STATIC_READ);
    glUseProgram(program.id());
    glProgramUniform1ui(program.id(), glGetUniformLocation(program.id(), "u_count"), static_cast<GLuint>(count));
    if (setUniforms)
        setUniforms(program.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, input.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, output.id());
    glDispatchCompute(static_cast<GLuint>((count + 63) / 64), 1, 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    std::vector<float> out(count * 8);
    glGetNamedBufferSubData(output.id(), 0, static_cast<GLsizeiptr>(out.size() * 4), out.data());
    glUseProgram(0);
    gl::checkGlError(shader);
    return out;
}

std::vector<Result> evaluateOnGpu(const std::vector<Case>& cases)
{
    std::vector<float> in;
    for (const Case& c : cases) {
        const float v[12] = {float(c.accColor.r),    float(c.accColor.g), float(c.accColor.b), float(c.accAlpha),
                             float(c.accImportance), float(c.color.r),    float(c.color.g),    float(c.color.b),
                             float(c.alpha),         float(c.importance), float(c.mode),       0.0f};
        in.insert(in.end(), v, v + 12);
    }
    const std::vector<float> out = runHarness("tests/composition_harness.comp", in, nullptr);
    std::vector<Result> results;
    for (std::size_t i = 0; i < cases.size(); ++i)
        results.push_back({{out[i * 8], out[i * 8 + 1], out[i * 8 + 2]}, out[i * 8 + 3], out[i * 8 + 4]});
    return results;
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

// The GLSL silhouetteness at the ends of the exponent's declared range (0..10): pow(0, 0) is
// undefined in GLSL (NaN on llvmpipe, black pixels once darkened); the shader must give what the
// C++ twin gives: 1 for p = 0 and 0 for p > 0 at |g| = 0.
TEST(Stability, SilhouetteExponentAtTheEndsOfItsRangeAgreesWithTheTwin)
{
    static double exponent = 0.0; // read by the uniform setter (a plain function pointer)
    for (const double p : {0.0, 10.0}) {
        exponent = p;
        std::vector<float> in;
        const double magnitudes[] = {0.0, 1e-30, 0.5, 1.0};
        for (const double g : magnitudes) {
            const float v[12] = {1, 0, 0, 0, 0, 1, 1, 1, 1, float(g), 0, 0}; // grazing: smoothstep > 0
            in.insert(in.end(), v, v + 12);
        }
        const std::vector<float> out = runHarness("tests/shading_harness.comp", in, [](GLuint program) {
            glProgramUniform3f(program, glGetUniformLocation(program, "u_silhouette"), 0.4f, 3.0f, float(exponent));
        });
        for (std::size_t i = 0; i < std::size(magnitudes); ++i) {
            const double expected = silhouetteness(magnitudes[i], 0.0, 0.4, 3.0, p);
            ASSERT_TRUE(std::isfinite(out[i * 8 + 6])) << "p " << p << ", |g| " << magnitudes[i];
            EXPECT_NEAR(out[i * 8 + 6], expected, 1e-5) << "p " << p << ", |g| " << magnitudes[i];
        }
    }
}

namespace {

// Lighting, tone and silhouette parameters of the shading harness (the scene defaults).
constexpr double kAmbient = 0.3, kDiffuse = 0.7, kSpecular = 0.25, kShininess = 24.0;
constexpr double kWarmFactor = 0.8, kCoolFactor = 0.3, kS1 = 0.4, kS2 = 3.0, kP = 0.5;
const glm::dvec3 kWarm(0.3, 0.15, 0.0), kCool(0.0, 0.0, 0.35);

void setShadingUniforms(GLuint program)
{
    const auto loc = [program](const char* name) { return glGetUniformLocation(program, name); };
    glProgramUniform1f(program, loc("u_lighting.ambient"), float(kAmbient));
    glProgramUniform1f(program, loc("u_lighting.diffuse"), float(kDiffuse));
    glProgramUniform1f(program, loc("u_lighting.specular"), float(kSpecular));
    glProgramUniform1f(program, loc("u_lighting.shininess"), float(kShininess));
    glProgramUniform3f(program, loc("u_tone.warm"), float(kWarm.r), float(kWarm.g), float(kWarm.b));
    glProgramUniform3f(program, loc("u_tone.cool"), float(kCool.r), float(kCool.g), float(kCool.b));
    glProgramUniform1f(program, loc("u_tone.warmFactor"), float(kWarmFactor));
    glProgramUniform1f(program, loc("u_tone.coolFactor"), float(kCoolFactor));
    glProgramUniform3f(program, loc("u_silhouette"), float(kS1), float(kS2), float(kP));
}

struct ShadingCase {
    glm::dvec3 normal, view, color;
    double gradientMagnitude;
};

struct Shaded {
    glm::dvec3 phong, tone;
    double silhouette;
};

template <typename T> Shaded shade(const ShadingCase& c)
{
    using V = glm::vec<3, T>;
    const V n(c.normal), v(c.view), color(c.color);
    const V phong = shadeBlinnPhong(color, n, v, T(kAmbient), T(kDiffuse), T(kSpecular), T(kShininess));
    const V tone = shadeTone(color, n, v, T(kAmbient), T(kDiffuse), T(kSpecular), T(kShininess), V(kWarm), V(kCool),
                             T(kWarmFactor), T(kCoolFactor));
    const T sil = silhouetteness(T(c.gradientMagnitude), glm::dot(v, n), T(kS1), T(kS2), T(kP));
    return {glm::dvec3(phong), glm::dvec3(tone), double(sil)};
}

// V exactly parallel (both signs) and perpendicular to N, and within 1e-7 of either, for several
// view directions, colours 0 and 1 and gradient magnitudes 0 .. 1.
std::vector<ShadingCase> shadingCases()
{
    std::vector<ShadingCase> cases;
    const glm::dvec3 views[] = {{0, 0, 1}, {1, 0, 0}, glm::normalize(glm::dvec3(1, -2, 3))};
    for (const glm::dvec3& v : views) {
        const glm::dvec3 side =
            glm::normalize(glm::cross(v, std::abs(v.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
        const glm::dvec3 normals[] = {v,
                                      -v,
                                      side,
                                      -side,
                                      glm::normalize(v + 1e-7 * side),
                                      glm::normalize(side + 1e-7 * v),
                                      glm::normalize(side - 1e-7 * v),
                                      glm::normalize(v + side)};
        for (const glm::dvec3& n : normals)
            for (const glm::dvec3 color : {glm::dvec3(0.0), glm::dvec3(1.0), glm::dvec3(0.9, 0.1, 0.5)})
                for (double g : {0.0, 1e-30, 0.5, 1.0})
                    cases.push_back({n, v, color, g});
    }
    return cases;
}

} // namespace

TEST(Stability, ShadingWithViewParallelAndPerpendicularToTheNormal)
{
    const std::vector<ShadingCase> cases = shadingCases();
    std::vector<float> in;
    for (const ShadingCase& c : cases) {
        const float v[12] = {float(c.normal.x),
                             float(c.normal.y),
                             float(c.normal.z),
                             float(c.view.x),
                             float(c.view.y),
                             float(c.view.z),
                             float(c.color.r),
                             float(c.color.g),
                             float(c.color.b),
                             float(c.gradientMagnitude),
                             0.0f,
                             0.0f};
        in.insert(in.end(), v, v + 12);
    }
    const std::vector<float> out = runHarness("tests/shading_harness.comp", in, setShadingUniforms);
    // The brightest any shading can get: full ambient, diffuse and specular on a white sample.
    const double brightest = kAmbient + kDiffuse * (1.0 + kWarmFactor) + kSpecular;
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const ShadingCase& c = cases[i];
        const Shaded ref = shade<double>(c), cpu = shade<float>(c);
        const Shaded gpu{{out[i * 8], out[i * 8 + 1], out[i * 8 + 2]},
                         {out[i * 8 + 3], out[i * 8 + 4], out[i * 8 + 5]},
                         out[i * 8 + 6]};
        std::ostringstream what;
        what << "N.V=" << glm::dot(c.normal, c.view) << " colour " << c.color.r << " |g|=" << c.gradientMagnitude;
        for (const Shaded* r : {&ref, &cpu, &gpu}) {
            for (int k = 0; k < 3; ++k) {
                ASSERT_TRUE(std::isfinite(r->phong[k]) && std::isfinite(r->tone[k])) << what.str();
                EXPECT_GE(r->phong[k], 0.0) << what.str();
                EXPECT_LE(r->phong[k], brightest) << what.str();
                EXPECT_GE(r->tone[k], 0.0) << what.str();
                EXPECT_LE(r->tone[k], brightest) << what.str();
            }
            ASSERT_TRUE(std::isfinite(r->silhouette)) << what.str();
            EXPECT_GE(r->silhouette, 0.0) << what.str();
            EXPECT_LE(r->silhouette, 1.0) << what.str();
        }
        // Float rounding of N and V near parallel moves pow(N.V, 24) by ~1e-5.
        for (const Shaded* r : {&cpu, &gpu})
            for (int k = 0; k < 3; ++k) {
                EXPECT_NEAR(r->phong[k], ref.phong[k], 2e-5) << what.str();
                EXPECT_NEAR(r->tone[k], ref.tone[k], 2e-5) << what.str();
            }
        // Silhouetteness has |g|^0.5: float error is largest for tiny |g|, relative to sqrt.
        EXPECT_NEAR(cpu.silhouette, ref.silhouette, 1e-5) << what.str();
        EXPECT_NEAR(gpu.silhouette, ref.silhouette, 1e-5) << what.str();
    }
    // The exact cases, checked against their closed forms.
    const ShadingCase facing{{0, 0, 1}, {0, 0, 1}, {1, 1, 1}, 1.0};
    const ShadingCase grazing{{1, 0, 0}, {0, 0, 1}, {1, 1, 1}, 1.0};
    EXPECT_NEAR(shade<double>(facing).phong.r, kAmbient + kDiffuse + kSpecular, 1e-12);
    EXPECT_NEAR(shade<double>(grazing).phong.r, kAmbient, 1e-12); // no diffuse, no specular
    EXPECT_NEAR(shade<double>(grazing).tone.b, kAmbient + kDiffuse * 0.5 * (kCool.b + kCoolFactor + kWarmFactor),
                1e-12);
    EXPECT_EQ(shade<double>(facing).silhouette, 0.0);
    const double t = (1.0 - kS1) / (kS2 - kS1); // 1 - |V.N| = 1 at grazing
    EXPECT_NEAR(shade<double>(grazing).silhouette, t * t * (3.0 - 2.0 * t), 1e-12);
}
