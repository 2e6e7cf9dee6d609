#version 450 core
// Proxy geometry: the volume's bounding box in texture coordinates [0,1]^3.
layout(location = 0) in vec3 a_textureCoord;
uniform mat4 u_textureToClip;
out vec3 v_textureCoord;

void main()
{
    v_textureCoord = a_textureCoord;
    gl_Position = u_textureToClip * vec4(a_textureCoord, 1.0);
}
