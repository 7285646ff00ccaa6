#version 450 core
// Wireframe tint over the selected node.
uniform vec4 uColor;
layout(location = 0) out vec4 outColor;
void main()
{
    outColor = uColor;
}
