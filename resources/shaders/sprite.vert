// Round sprites sized in metres (smoke) or a camera-facing disc (the Sun), relative to the eye.
layout(location = 0) in vec3 aPosition; // camera axes, metres
layout(location = 1) in float aSize;    // diameter, metres
layout(location = 2) in float aAlpha;

uniform mat4 uProjection;
uniform float uPixelsPerRadian;

out float vAlpha;
out float vViewDepth;

void main() {
    gl_Position = uProjection * vec4(aPosition, 1.0);
    vViewDepth = gl_Position.w;
    vAlpha = aAlpha;
    gl_PointSize = clamp(aSize / max(gl_Position.w, 0.1) * uPixelsPerRadian, 1.0, 256.0);
}
