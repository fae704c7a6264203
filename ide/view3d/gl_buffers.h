// SPDX-License-Identifier: GPL-3.0-or-later
// GPU-side buffers of the 3D view: meshes, and the paths that grow while the rocket flies.
// All take the GL functions of the current context; none owns a context.
#pragma once

#include "ide/view3d/camera.h"
#include "ide/view3d/mesh_data.h"

#include <QOpenGLFunctions_3_3_Core>

#include <glm/vec3.hpp>

#include <vector>

class QOpenGLShaderProgram;

namespace ofs::ide::view3d {

using Gl = QOpenGLFunctions_3_3_Core;

class GpuMesh {
public:
    void upload(Gl& gl, const MeshData& mesh);
    void draw(Gl& gl) const;
    void release(Gl& gl);
    [[nodiscard]] bool empty() const { return count_ == 0; }

private:
    GLuint vao_ = 0, vbo_ = 0, ebo_ = 0;
    GLsizei count_ = 0;
};

// A polyline in chunks of up to kChunkPoints, each stored as floats relative to its own
// origin (a double): precise near any of its points, and appending uploads only the new points
// (glBufferSubData) — the cost of a frame does not grow with the points already sent.
class PathBuffer {
public:
    static constexpr int kChunkPoints = 4096;

    void append(Gl& gl, const std::vector<glm::dvec3>& points);
    // Replaces the whole line (predictions, a few hundred points, recomputed as a whole).
    void assign(Gl& gl, const std::vector<glm::dvec3>& points);
    void clear(Gl& gl);
    // Keeps the first `points` points (a jump back in time), `last` being the last of them: the
    // chunks after it go, the one it is in is filled again from there. Its bounds and length
    // stay those of the longer line, which only makes its level of detail finer.
    void truncate(Gl& gl, std::size_t points, const glm::dvec3& last);
    // Draws every chunk with `mode` (GL_LINE_STRIP, GL_LINE_LOOP for one chunk, GL_LINES for
    // dashes); `program` is bound and has uModelView. A full chunk of a strip that looks small
    // from the eye is drawn with every 2nd … 256th point, so that what a frame draws depends on
    // the screen, not on how long the flight has been (`viewportHeight` in pixels).
    void draw(Gl& gl, QOpenGLShaderProgram& program, const CameraPose& pose, GLenum mode,
              int viewportHeight = 720) const;
    // How many vertices the last draw sent (tests).
    [[nodiscard]] std::size_t lastDrawnVertices() const { return lastDrawn_; }

    [[nodiscard]] std::size_t pointCount() const { return points_; }
    [[nodiscard]] std::size_t chunkCount() const { return chunks_.size(); }
    // Bytes sent to the GPU by the last append or assign (tests check it stays small).
    [[nodiscard]] std::size_t lastUploadBytes() const { return lastUpload_; }
    [[nodiscard]] const glm::dvec3& last() const { return last_; }

private:
    struct Chunk {
        glm::dvec3 origin{0.0};
        GLuint vao = 0, vbo = 0;
        int count = 0;                    // vertices, the joining one included
        std::size_t first = 0;            // the line's index of its first own point
        int joined = 0;                   // 1: vertex 0 repeats the previous chunk's last point
        double length_m = 0.0;            // along the line
        glm::dvec3 lo{1e300}, hi{-1e300}; // bounds, relative to the origin
    };
    Chunk makeChunk(Gl& gl, const glm::dvec3& origin);
    // Every `stride`-th index of a full chunk, and its last (shared by all chunks).
    GLuint strideIndices(Gl& gl, int stride, GLsizei& count) const;

    std::vector<Chunk> chunks_;
    std::size_t points_ = 0;
    std::size_t lastUpload_ = 0;
    glm::dvec3 last_{0.0};
    mutable std::size_t lastDrawn_ = 0;
    struct StrideBuffer {
        GLuint buffer = 0;
        GLsizei count = 0;
    };
    mutable StrideBuffer strides_[9]; // strides 1 (unused), 2, 4, … 256
};

// The model-view matrix of something at `position` turned by `rotation` and scaled, relative
// to the eye: the subtraction is done in double, only the small result becomes float.
glm::mat4 modelView(const CameraPose& pose, const glm::dvec3& position, const glm::dmat3& rotation,
                    double scale = 1.0);

} // namespace ofs::ide::view3d
