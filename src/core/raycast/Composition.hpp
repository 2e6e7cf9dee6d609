#pragma once
// The composition model of docs/RENDERING.md ("Composition and its numerical form"), evaluated in a form that is stable
// for every input (exact 0 and 1 opacities, importance differences of 1e4, accumulated opacity near 0 or 1). Templated
// on the scalar so tests can run it in float (as the GPU does) and double (the reference). The GLSL twin is
// shaders/lib/compositing.glsl; tests/gpu/StabilityGpuTest.cpp checks that both agree.
#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace ves {

template <typename T> struct RayState {
    glm::vec<3, T> color{T(0)}; // accumulated premultiplied colour C
    T alpha = T(0);             // accumulated opacity A
    T importance = T(0);        // accumulated importance J (importance-aware only)
};

// Front-to-back: C += (1 - A) a c, A += (1 - A) a.
template <typename T> void compositeFrontToBack(RayState<T>& s, const glm::vec<3, T>& color, T alpha)
{
    const T w = (T(1) - s.alpha) * alpha;
    s.color += w * color;
    s.alpha += w;
}

// Importance-aware composition (Pinto & Freitas 2010) for a sample of opacity `alpha` (after
// opacity correction), colour `color` and importance `sampleImportance`.
//  - a sample with alpha <= 0 changes nothing (its limit: C, A and J stay as they are);
//  - vis = 1 - exp(J - I) is only needed when I > J, where exp(J - I) is in (0, 1];
//  - m = (1 - vis) / A = exp(J - I) / A is only used when A > 1 - vis = exp(J - I), so A > 0 and
//    m is in [0, 1); if exp underflows, m = 0, which is the limit;
//  - the colour is rescaled by A_i / Ah_i with Ah_i >= alpha > 0;
//  - J_i = I + ln(a + (1 - a) exp(J - I)) >= J when I > J, and J otherwise.
template <typename T>
void compositeImportanceAware(RayState<T>& s, const glm::vec<3, T>& color, T alpha, T sampleImportance)
{
    if (!(alpha > T(0)))
        return;
    alpha = std::min(alpha, T(1));
    const T d = s.importance - sampleImportance; // J - I
    T m = T(1);
    T expD = T(1);
    if (d < T(0)) {
        expD = std::exp(d);               // in [0, 1)
        if (T(1) - s.alpha < T(1) - expD) // 1 - A < vis
            m = expD / s.alpha;           // A > expD >= 0
    }
    const T mA = m * s.alpha;
    const glm::vec<3, T> ch = m * s.color + (T(1) - mA) * alpha * color;
    const T ah = mA + (T(1) - mA) * alpha;
    const T newAlpha = s.alpha + (T(1) - s.alpha) * alpha;
    s.color = ch * (newAlpha / ah);
    s.alpha = newAlpha;
    if (d < T(0)) {
        const T inside = alpha + (T(1) - alpha) * expD; // >= alpha > 0
        s.importance = std::max(s.importance, sampleImportance + std::log(inside));
    }
}

// Blinn-Phong with a headlight (L = H = V), two-sided normal. Twin of shadeBlinnPhong in
// shaders/lib/shading.glsl.
template <typename T>
glm::vec<3, T> shadeBlinnPhong(const glm::vec<3, T>& color, glm::vec<3, T> n, const glm::vec<3, T>& v, T ambient,
                               T diffuse, T specular, T shininess)
{
    if (glm::dot(n, v) < T(0))
        n = -n;
    const T nDotL = std::max(glm::dot(n, v), T(0));
    const T spec = nDotL > T(0) ? std::pow(nDotL, shininess) : T(0);
    return color * (ambient + diffuse * nDotL) + glm::vec<3, T>(specular * spec);
}

// Gooch tone shading with a headlight: the diffuse term blends a cool and a warm tone by
// t = (1 + N.L) / 2; ambient and specular as in Blinn-Phong. Twin of shadeTone in shading.glsl.
template <typename T>
glm::vec<3, T> shadeTone(const glm::vec<3, T>& color, glm::vec<3, T> n, const glm::vec<3, T>& v, T ambient, T diffuse,
                         T specular, T shininess, const glm::vec<3, T>& warm, const glm::vec<3, T>& cool, T warmFactor,
                         T coolFactor)
{
    if (glm::dot(n, v) < T(0))
        n = -n;
    const T nDotL = glm::dot(n, v);
    const T t = (T(1) + nDotL) * T(0.5);
    const glm::vec<3, T> kCool = cool + coolFactor * color;
    const glm::vec<3, T> kWarm = warm + warmFactor * color;
    const glm::vec<3, T> diffuseColor = t * kWarm + (T(1) - t) * kCool;
    const T spec = nDotL > T(0) ? std::pow(nDotL, shininess) : T(0);
    return ambient * color + diffuse * diffuseColor + glm::vec<3, T>(specular * spec);
}

// Silhouetteness: |g|^p * smoothstep(s1, s2, 1 - |V.N|), |g| the normalized gradient magnitude.
template <typename T> T silhouetteness(T gradientMagnitude, T viewDotNormal, T s1, T s2, T p)
{
    const T x = T(1) - std::abs(viewDotNormal);
    T t = s2 > s1 ? std::clamp((x - s1) / (s2 - s1), T(0), T(1)) : (x >= s1 ? T(1) : T(0));
    t = t * t * (T(3) - T(2) * t);
    return std::pow(std::max(gradientMagnitude, T(0)), p) * t;
}

} // namespace ves
