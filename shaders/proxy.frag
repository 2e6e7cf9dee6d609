#version 450 core
// Writes the texture-space position of the front or back face; alpha 1 marks covered pixels.
in vec3 v_textureCoord;
layout(location = 0) out vec4 o_position;

void main()
{
    o_position = vec4(v_textureCoord, 1.0);
}
