// The Earth and the Moon, ray-traced at a reduced resolution (planet.frag is the frame's
// costliest pass on a software rasteriser), brought up to the full frame: colour filtered,
// depth taken from the nearest pixel so that the pad and the rocket still meet the ground.
in vec2 vUv;

uniform sampler2D uColour; // premultiplied, alpha = how much it hides the stars behind
uniform sampler2D uDepth;  // logarithmic depth, 1 where nothing was hit

out vec4 fragColour;

void main() {
    vec4 c = texture(uColour, vUv);
    float depth = texelFetch(uDepth, ivec2(vUv * vec2(textureSize(uDepth, 0))), 0).r;
    if (c.a <= 0.0 && depth >= 1.0) discard;
    fragColour = c;
    gl_FragDepth = depth;
}
