// Paths: points relative to their chunk's origin; the model-view carries origin - eye.
layout(location = 0) in vec3 aPosition;

uniform mat4 uModelView;
uniform mat4 uProjection;
uniform float uFirstIndex; // the path's index of the chunk's vertex 0

out float vIndex;

void main() {
    gl_Position = uProjection * (uModelView * vec4(aPosition, 1.0));
    vIndex = uFirstIndex + float(gl_VertexID);
}
