// SPDX-License-Identifier: GPL-3.0-or-later
// Meshes on the CPU side: the OBJ models read through assimp, and the few shapes the view
// makes itself (arrows, the flame's cone). Interleaved position, normal, colour; triangles.
#pragma once

#include <QByteArray>
#include <QString>

#include <cstdint>
#include <vector>

namespace ofs::ide::view3d {

struct MeshData {
    static constexpr int kFloatsPerVertex = 9; // position, normal, colour
    std::vector<float> vertices;
    std::vector<std::uint32_t> indices;

    [[nodiscard]] std::size_t vertexCount() const { return vertices.size() / kFloatsPerVertex; }
    void addVertex(float px, float py, float pz, float nx, float ny, float nz, float r, float g,
                   float b);
    // Bounds of the positions, for tests and sanity checks.
    void bounds(float lo[3], float hi[3]) const;
};

// Reads a Wavefront OBJ (with "v x y z r g b" vertex colours where it has them) through
// assimp. On failure the mesh is empty and `error` says why.
MeshData loadObj(const QByteArray& objText, QString* error = nullptr);
// The same from a file or a Qt resource path (":/ofs/models/rocket.obj").
MeshData loadObjFile(const QString& path, QString* error = nullptr);

// An arrow one unit long along +Y from the origin: a shaft and a cone for its head.
MeshData makeArrow(float r, float g, float b);
// A cone with its base (radius 1) at y = 0 and its tip at y = -1: the engine's flame.
MeshData makeFlame();
// A spent stage, one unit long along +Y from its base and one unit across: a grey tank with a
// dark engine bell below and the interstage's dark band at its top.
MeshData makeStageBody();

} // namespace ofs::ide::view3d
