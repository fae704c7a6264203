// Lit meshes (rocket, pad, arrows, flame). The model-view matrix arrives already relative to
// the eye (computed in double on the CPU, then cast to float), so positions here are small.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec3 aColour;

uniform mat4 uModelView;
uniform mat3 uNormalMatrix;
uniform mat4 uProjection;

out vec3 vNormal;
out vec3 vColour;
out vec3 vViewPosition;
out float vViewDepth;

void main() {
    vec4 p = uModelView * vec4(aPosition, 1.0);
    vViewPosition = p.xyz;
    vNormal = uNormalMatrix * aNormal;
    vColour = aColour;
    gl_Position = uProjection * p;
    vViewDepth = gl_Position.w;
}
