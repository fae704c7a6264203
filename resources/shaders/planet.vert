// A full-screen triangle; each pixel's ray is intersected with a sphere in planet.frag.
uniform mat3 uCameraToWorld;
uniform vec2 uTanHalfFov; // x: horizontal, y: vertical

out vec3 vRay; // world axes, not normalised

void main() {
    vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;
    gl_Position = vec4(p, 0.0, 1.0);
    vRay = uCameraToWorld * vec3(p * uTanHalfFov, -1.0);
}
