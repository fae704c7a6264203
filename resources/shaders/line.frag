in float vViewDepth;
in float gIndex;
uniform vec4 uColour;
// Paths fade out between these view depths (metres), and the flown path also with its age
// (in points before uPathEnd) between uTrail's two: seen from next to the rocket, far orbits
// and the earlier revolutions passing near it would otherwise run as straight lines into the
// vanishing point of the flight's direction.
uniform vec2 uFade;
uniform vec2 uTrail;
uniform float uPathEnd;
out vec4 fragColour;

void main() {
    float keep = (1.0 - smoothstep(uFade.x, uFade.y, vViewDepth)) *
                 (1.0 - smoothstep(uTrail.x, uTrail.y, uPathEnd - gIndex));
    fragColour = vec4(uColour.rgb, uColour.a * keep);
    gl_FragDepth = logDepth(vViewDepth);
}
