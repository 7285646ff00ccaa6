#version 450 core
// Overlay lines (gizmo, bounds): world-space positions with a colour each.
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec4 inColor;
uniform mat4 uViewProj;
out vec4 vColor;
void main()
{
    vColor = inColor;
    gl_Position = uViewProj * vec4(inPosition, 1.0);
}
