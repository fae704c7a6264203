// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/view3d/gl_buffers.h"

#include <QOpenGLShaderProgram>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <bit>
#include <cmath>

namespace ofs::ide::view3d {

void GpuMesh::upload(Gl& gl, const MeshData& mesh) {
    release(gl);
    gl.glGenVertexArrays(1, &vao_);
    gl.glBindVertexArray(vao_);
    gl.glGenBuffers(1, &vbo_);
    gl.glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    gl.glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(float)),
                    mesh.vertices.data(), GL_STATIC_DRAW);
    gl.glGenBuffers(1, &ebo_);
    gl.glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
    gl.glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                    static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
                    mesh.indices.data(), GL_STATIC_DRAW);
    const GLsizei stride = MeshData::kFloatsPerVertex * sizeof(float);
    for (GLuint a = 0; a < 3; ++a) {
        gl.glEnableVertexAttribArray(a);
        gl.glVertexAttribPointer(a, 3, GL_FLOAT, GL_FALSE, stride,
                                 reinterpret_cast<const void*>(a * 3 * sizeof(float)));
    }
    gl.glBindVertexArray(0);
    count_ = static_cast<GLsizei>(mesh.indices.size());
}

void GpuMesh::draw(Gl& gl) const {
    if (!count_) return;
    gl.glBindVertexArray(vao_);
    gl.glDrawElements(GL_TRIANGLES, count_, GL_UNSIGNED_INT, nullptr);
}

void GpuMesh::release(Gl& gl) {
    if (vao_) gl.glDeleteVertexArrays(1, &vao_);
    if (vbo_) gl.glDeleteBuffers(1, &vbo_);
    if (ebo_) gl.glDeleteBuffers(1, &ebo_);
    vao_ = vbo_ = ebo_ = 0;
    count_ = 0;
}

PathBuffer::Chunk PathBuffer::makeChunk(Gl& gl, const glm::dvec3& origin) {
    Chunk c;
    c.origin = origin;
    gl.glGenVertexArrays(1, &c.vao);
    gl.glBindVertexArray(c.vao);
    gl.glGenBuffers(1, &c.vbo);
    gl.glBindBuffer(GL_ARRAY_BUFFER, c.vbo);
    gl.glBufferData(GL_ARRAY_BUFFER, kChunkPoints * 3 * sizeof(float), nullptr, GL_DYNAMIC_DRAW);
    gl.glEnableVertexAttribArray(0);
    gl.glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
    gl.glBindVertexArray(0);
    return c;
}

void PathBuffer::append(Gl& gl, const std::vector<glm::dvec3>& points) {
    lastUpload_ = 0;
    std::size_t i = 0;
    while (i < points.size()) {
        if (chunks_.empty() || chunks_.back().count >= kChunkPoints) {
            // A new chunk starts at the previous one's last point, so the line stays joined.
            const bool join = !chunks_.empty();
            chunks_.push_back(makeChunk(gl, join ? last_ : points[i]));
            chunks_.back().first = points_;
            chunks_.back().joined = join ? 1 : 0;
            if (join) {
                const float zero[3] = {0, 0, 0};
                gl.glBindBuffer(GL_ARRAY_BUFFER, chunks_.back().vbo);
                gl.glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof zero, zero);
                chunks_.back().count = 1;
                lastUpload_ += sizeof zero;
            }
        }
        Chunk& c = chunks_.back();
        const std::size_t n =
            std::min(points.size() - i, static_cast<std::size_t>(kChunkPoints - c.count));
        std::vector<float> data;
        data.reserve(n * 3);
        for (std::size_t k = 0; k < n; ++k) {
            const glm::dvec3 d = points[i + k] - c.origin;
            if (c.count + k > 0)
                c.length_m += glm::length(points[i + k] - (k ? points[i + k - 1] : last_));
            c.lo = glm::min(c.lo, d);
            c.hi = glm::max(c.hi, d);
            data.insert(data.end(), {static_cast<float>(d.x), static_cast<float>(d.y),
                                     static_cast<float>(d.z)});
        }
        gl.glBindBuffer(GL_ARRAY_BUFFER, c.vbo);
        gl.glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(c.count * 3 * sizeof(float)),
                           static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data());
        lastUpload_ += data.size() * sizeof(float);
        c.count += static_cast<int>(n);
        points_ += n;
        last_ = points[i + n - 1];
        i += n;
    }
}

void PathBuffer::assign(Gl& gl, const std::vector<glm::dvec3>& points) {
    clear(gl);
    append(gl, points);
}

void PathBuffer::truncate(Gl& gl, std::size_t points, const glm::dvec3& last) {
    if (points >= points_) return;
    if (points == 0) {
        clear(gl);
        return;
    }
    while (chunks_.back().first >= points) {
        gl.glDeleteVertexArrays(1, &chunks_.back().vao);
        gl.glDeleteBuffers(1, &chunks_.back().vbo);
        chunks_.pop_back();
    }
    Chunk& c = chunks_.back();
    c.count = static_cast<int>(points - c.first) + c.joined;
    points_ = points;
    last_ = last;
    lastUpload_ = 0;
}

void PathBuffer::clear(Gl& gl) {
    for (Chunk& c : chunks_) {
        gl.glDeleteVertexArrays(1, &c.vao);
        gl.glDeleteBuffers(1, &c.vbo);
    }
    chunks_.clear();
    points_ = 0;
    for (StrideBuffer& s : strides_)
        if (s.buffer) {
            gl.glDeleteBuffers(1, &s.buffer);
            s = {};
        }
}

GLuint PathBuffer::strideIndices(Gl& gl, int stride, GLsizei& count) const {
    const int slot = std::countr_zero(static_cast<unsigned>(stride));
    StrideBuffer& s = strides_[slot];
    if (!s.buffer) {
        std::vector<std::uint32_t> indices;
        for (int i = 0; i < kChunkPoints; i += stride)
            indices.push_back(static_cast<std::uint32_t>(i));
        if (indices.back() != kChunkPoints - 1) indices.push_back(kChunkPoints - 1);
        gl.glGenBuffers(1, &s.buffer);
        gl.glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, s.buffer);
        gl.glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                        static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)),
                        indices.data(), GL_STATIC_DRAW);
        s.count = static_cast<GLsizei>(indices.size());
    }
    count = s.count;
    return s.buffer;
}

void PathBuffer::draw(Gl& gl, QOpenGLShaderProgram& program, const CameraPose& pose, GLenum mode,
                      int viewportHeight) const {
    lastDrawn_ = 0;
    const double pixelsPerRadian = viewportHeight / (2.0 * std::tan(pose.fovY_rad / 2.0));
    for (const Chunk& c : chunks_) {
        if (c.count < 2) continue;
        const glm::mat4 mv = modelView(pose, c.origin, glm::dmat3(1.0));
        gl.glUniformMatrix4fv(program.uniformLocation("uModelView"), 1, GL_FALSE,
                              glm::value_ptr(mv));
        // The path's index of vertex 0 (the joining vertex repeats the point before).
        program.setUniformValue("uFirstIndex", static_cast<float>(c.first) - c.joined);
        gl.glBindVertexArray(c.vao);
        int stride = 1;
        if (mode == GL_LINE_STRIP && c.count == kChunkPoints) {
            // About a vertex every 3 pixels of the chunk's length on the screen.
            const glm::dvec3 centre = c.origin + 0.5 * (c.lo + c.hi);
            const double radius = 0.5 * glm::length(c.hi - c.lo);
            const double distance = std::max(1.0, glm::length(centre - pose.eye) - radius);
            const double pixels = std::min(c.length_m / distance, M_PI) * pixelsPerRadian;
            const double wanted = std::max(8.0, pixels / 3.0);
            while (stride < 256 && c.count / (stride * 2) >= wanted)
                stride *= 2;
        }
        if (stride == 1) {
            gl.glDrawArrays(mode, 0, c.count);
            lastDrawn_ += static_cast<std::size_t>(c.count);
            continue;
        }
        GLsizei count = 0;
        gl.glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, strideIndices(gl, stride, count));
        gl.glDrawElements(mode, count, GL_UNSIGNED_INT, nullptr);
        lastDrawn_ += static_cast<std::size_t>(count);
    }
}

glm::mat4 modelView(const CameraPose& pose, const glm::dvec3& position, const glm::dmat3& rotation,
                    double scale) {
    const glm::dmat4 view = viewRotation(pose);
    glm::dmat4 model(rotation * scale);
    model[3] = glm::dvec4(position - pose.eye, 1.0);
    return glm::mat4(view * model);
}

} // namespace ofs::ide::view3d
