in float vAlpha;
in float vViewDepth;
uniform vec3 uColour;
uniform int uKind; // 0 smoke (soft puff, blended), 1 the Sun (disc and glow, added)
out vec4 fragColour;

void main() {
    vec2 p = gl_PointCoord * 2.0 - 1.0;
    float r = length(p);
    if (r > 1.0) discard;
    if (uKind == 1) {
        float disc = smoothstep(0.14, 0.11, r);
        float glow = exp(-r * 7.0) * 0.9;
        fragColour = vec4(uColour * (disc + glow), 1.0);
    } else {
        float a = vAlpha * (1.0 - smoothstep(0.2, 1.0, r));
        fragColour = vec4(uColour * a, a);
    }
    gl_FragDepth = logDepth(vViewDepth);
}
