// Local illumination with a headlight. N, V in world space, unit length; colour not premultiplied.
// The C++ twin is ves::shadeBlinnPhong in src/core/Composition.hpp.

struct Lighting {
    float ambient;
    float diffuse;
    float specular;
    float shininess;
};

vec3 shadeBlinnPhong(vec3 color, vec3 N, vec3 V, Lighting l)
{
    // Headlight: light direction = view direction; two-sided normals.
    if (dot(N, V) < 0.0)
        N = -N;
    float nDotL = max(dot(N, V), 0.0);
    float nDotH = nDotL; // H = normalize(L + V) = V for a headlight
    float spec = nDotL > 0.0 ? pow(nDotH, l.shininess) : 0.0;
    return color * (l.ambient + l.diffuse * nDotL) + vec3(l.specular * spec);
}

struct ToneParameters {
    vec3 warm;
    vec3 cool;
    float warmFactor; // beta: share of the TF colour in the warm tone
    float coolFactor; // alpha: share of the TF colour in the cool tone
};

// Gooch tone shading: the diffuse term blends a cool and a warm tone by t = (1 + N.L) / 2, so the
// side facing away from the light keeps its shape; ambient and specular as in Blinn-Phong.
vec3 shadeTone(vec3 color, vec3 N, vec3 V, Lighting l, ToneParameters tone)
{
    if (dot(N, V) < 0.0)
        N = -N;
    float nDotL = dot(N, V);
    float t = (1.0 + nDotL) * 0.5;
    vec3 kCool = tone.cool + tone.coolFactor * color;
    vec3 kWarm = tone.warm + tone.warmFactor * color;
    vec3 diffuse = t * kWarm + (1.0 - t) * kCool;
    float spec = nDotL > 0.0 ? pow(nDotL, l.shininess) : 0.0;
    return l.ambient * color + l.diffuse * diffuse + vec3(l.specular * spec);
}
