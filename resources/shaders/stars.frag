in vec3 vColour;
out vec4 fragColour;

void main() {
    vec2 p = gl_PointCoord * 2.0 - 1.0;
    float fall = clamp(1.0 - dot(p, p), 0.0, 1.0);
    fragColour = vec4(vColour * fall, 1.0);
}
