// Widens each segment into a quad a few pixels across (core profiles draw 1-pixel lines
// only), after clipping it at the eye so that a path passing behind the camera stays sane.
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;

uniform vec2 uViewport;     // pixels
uniform float uWidthPixels;

in float vIndex[];
out float vViewDepth;
out float gIndex;

void main() {
    vec4 a = gl_in[0].gl_Position;
    vec4 b = gl_in[1].gl_Position;
    float ia = vIndex[0], ib = vIndex[1];
    const float kEye = 0.05;
    if (a.w < kEye && b.w < kEye) return;
    if (a.w < kEye) {
        float t = (kEye - a.w) / (b.w - a.w);
        a = mix(a, b, t);
        ia = mix(ia, ib, t);
    }
    if (b.w < kEye) {
        float t = (kEye - b.w) / (a.w - b.w);
        b = mix(b, a, t);
        ib = mix(ib, ia, t);
    }
    vec2 sa = a.xy / a.w * uViewport, sb = b.xy / b.w * uViewport;
    vec2 dir = sb - sa;
    dir = length(dir) > 1e-6 ? normalize(dir) : vec2(1.0, 0.0);
    vec2 offset = vec2(-dir.y, dir.x) * uWidthPixels / uViewport;
    gl_Position = vec4(a.xy + offset * a.w, a.zw);
    vViewDepth = a.w;
    gIndex = ia;
    EmitVertex();
    gl_Position = vec4(a.xy - offset * a.w, a.zw);
    vViewDepth = a.w;
    gIndex = ia;
    EmitVertex();
    gl_Position = vec4(b.xy + offset * b.w, b.zw);
    vViewDepth = b.w;
    gIndex = ib;
    EmitVertex();
    gl_Position = vec4(b.xy - offset * b.w, b.zw);
    vViewDepth = b.w;
    gIndex = ib;
    EmitVertex();
    EndPrimitive();
}
