// Front-to-back composition of premultiplied colour. C++ twin: ves::compositeFrontToBack.

void compositeFrontToBack(inout vec4 accumulated, vec3 color, float alpha)
{
    float w = (1.0 - accumulated.a) * alpha;
    accumulated.rgb += w * color;
    accumulated.a += w;
}
