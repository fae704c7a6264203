// Stars at infinity: only the view's rotation applies. Size and brightness from magnitude.
layout(location = 0) in vec3 aDirection;
layout(location = 1) in vec3 aColour;
layout(location = 2) in float aMagnitude;

uniform mat4 uViewRotation;
uniform mat4 uProjection;
uniform float uPointScale; // larger windows draw larger stars

out vec3 vColour;

void main() {
    gl_Position = uProjection * (uViewRotation * vec4(aDirection * 1.0e10, 1.0));
    float brightness = clamp(pow(10.0, -0.4 * (aMagnitude - 1.0)), 0.06, 1.6);
    vColour = aColour * min(brightness, 1.0);
    gl_PointSize = clamp((3.8 - 0.45 * aMagnitude) * uPointScale, 1.0, 7.0);
}
