in vec3 vNormal;
in vec3 vColour;
in vec3 vViewPosition;
in float vViewDepth;

uniform vec3 uSunDirection; // camera axes, unit
uniform vec3 uTint;
uniform float uAmbient;
uniform float uEmissive; // 1: unlit (arrows, flame)
uniform float uAlpha;

out vec4 fragColour;

void main() {
    vec3 n = normalize(vNormal);
    if (!gl_FrontFacing) n = -n;
    float diffuse = max(dot(n, uSunDirection), 0.0);
    vec3 toEye = normalize(-vViewPosition);
    vec3 halfway = normalize(uSunDirection + toEye);
    float specular = diffuse > 0.0 ? pow(max(dot(n, halfway), 0.0), 40.0) * 0.3 : 0.0;
    vec3 base = vColour * uTint;
    vec3 lit = base * (uAmbient + diffuse) + vec3(specular);
    fragColour = vec4(mix(lit, base, uEmissive), uAlpha);
    gl_FragDepth = logDepth(vViewDepth);
}
