in float vViewDepth;
uniform vec4 uColour;
out vec4 fragColour;

void main() {
    fragColour = uColour;
    gl_FragDepth = logDepth(vViewDepth);
}
