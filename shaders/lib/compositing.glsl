// Composition of premultiplied colour along a ray. C++ twin: src/core/Composition.hpp (same
// branches, same order of operations); tests/gpu/StabilityGpuTest.cpp evaluates both on hard inputs.

void compositeFrontToBack(inout vec4 accumulated, vec3 color, float alpha)
{
    float w = (1.0 - accumulated.a) * alpha;
    accumulated.rgb += w * color;
    accumulated.a += w;
}

// Importance-aware composition (Pinto & Freitas 2010) in the stable form derived in
// Composition.hpp: no division by zero, no overflow, a transparent sample changes nothing.
void compositeImportanceAware(inout vec4 accumulated, inout float importance, vec3 color, float alpha,
                              float sampleImportance)
{
    if (!(alpha > 0.0))
        return;
    alpha = min(alpha, 1.0);
    float d = importance - sampleImportance;
    float m = 1.0;
    float expD = 1.0;
    if (d < 0.0) {
        expD = exp(d);
        if (1.0 - accumulated.a < 1.0 - expD)
            m = expD / accumulated.a;
    }
    float mA = m * accumulated.a;
    vec3 ch = m * accumulated.rgb + (1.0 - mA) * alpha * color;
    float ah = mA + (1.0 - mA) * alpha;
    float newAlpha = accumulated.a + (1.0 - accumulated.a) * alpha;
    accumulated.rgb = ch * (newAlpha / ah);
    accumulated.a = newAlpha;
    if (d < 0.0)
        importance = max(importance, sampleImportance + log(alpha + (1.0 - alpha) * expD));
}

// Silhouetteness |g|^p * smoothstep(s1, s2, 1 - |V.N|). Twin: ves::silhouetteness.
float silhouetteness(float gradientMagnitude, float viewDotNormal, float s1, float s2, float p)
{
    float x = 1.0 - abs(viewDotNormal);
    float t = s2 > s1 ? clamp((x - s1) / (s2 - s1), 0.0, 1.0) : (x >= s1 ? 1.0 : 0.0);
    t = t * t * (3.0 - 2.0 * t);
    // GLSL leaves pow(0, p) undefined for p <= 0 (llvmpipe gives NaN for pow(0, 0)); C++ gives 1
    // for p = 0 and 0 for p > 0 at |g| = 0, and so does this. p < 0 is outside its range.
    float g = max(gradientMagnitude, 0.0);
    float gp = g > 0.0 ? pow(g, p) : (p > 0.0 ? 0.0 : 1.0);
    return gp * t;
}
