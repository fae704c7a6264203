// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/view3d/mesh_data.h"

#include <QFile>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cmath>

namespace ofs::ide::view3d {

void MeshData::addVertex(float px, float py, float pz, float nx, float ny, float nz, float r,
                         float g, float b) {
    vertices.insert(vertices.end(), {px, py, pz, nx, ny, nz, r, g, b});
}

void MeshData::bounds(float lo[3], float hi[3]) const {
    for (int k = 0; k < 3; ++k) {
        lo[k] = 1e30f;
        hi[k] = -1e30f;
    }
    for (std::size_t i = 0; i < vertices.size(); i += kFloatsPerVertex)
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], vertices[i + k]);
            hi[k] = std::max(hi[k], vertices[i + k]);
        }
}

namespace {

void appendMesh(const aiMesh& mesh, MeshData& out) {
    const auto base = static_cast<std::uint32_t>(out.vertexCount());
    for (unsigned i = 0; i < mesh.mNumVertices; ++i) {
        const aiVector3D& p = mesh.mVertices[i];
        const aiVector3D n = mesh.HasNormals() ? mesh.mNormals[i] : aiVector3D(0, 1, 0);
        const aiColor4D c = mesh.HasVertexColors(0) ? mesh.mColors[0][i] : aiColor4D(1, 1, 1, 1);
        out.addVertex(p.x, p.y, p.z, n.x, n.y, n.z, c.r, c.g, c.b);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
        const aiFace& face = mesh.mFaces[f];
        if (face.mNumIndices != 3) continue; // points and lines have no place here
        for (unsigned k = 0; k < 3; ++k)
            out.indices.push_back(base + face.mIndices[k]);
    }
}

} // namespace

MeshData loadObj(const QByteArray& objText, QString* error) {
    MeshData out;
    Assimp::Importer importer;
    const aiScene* scene =
        importer.ReadFileFromMemory(objText.constData(), static_cast<std::size_t>(objText.size()),
                                    aiProcess_Triangulate | aiProcess_JoinIdenticalVertices, "obj");
    if (!scene || !scene->mRootNode || scene->mNumMeshes == 0) {
        if (error) *error = QString::fromUtf8(importer.GetErrorString());
        if (error && error->isEmpty()) *error = QStringLiteral("no mesh in the model");
        return out;
    }
    for (unsigned m = 0; m < scene->mNumMeshes; ++m)
        appendMesh(*scene->mMeshes[m], out);
    return out;
}

MeshData loadObjFile(const QString& path, QString* error) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        if (error) *error = QStringLiteral("%1: %2").arg(path, file.errorString());
        return {};
    }
    QString why;
    MeshData mesh = loadObj(file.readAll(), &why);
    if (error && !why.isEmpty()) *error = QStringLiteral("%1: %2").arg(path, why);
    return mesh;
}

namespace {

// A ring of a surface of revolution about Y; radius and height, with the slope's normal.
void revolve(MeshData& mesh, const std::vector<std::pair<float, float>>& profile, int segments,
             float r, float g, float b) {
    const auto base = static_cast<std::uint32_t>(mesh.vertexCount());
    const int rings = static_cast<int>(profile.size());
    for (int k = 0; k < rings; ++k) {
        const auto [rad, y] = profile[static_cast<std::size_t>(k)];
        const auto [r0, y0] = profile[static_cast<std::size_t>(std::max(k - 1, 0))];
        const auto [r1, y1] = profile[static_cast<std::size_t>(std::min(k + 1, rings - 1))];
        const float dr = r1 - r0, dy = y1 - y0;
        for (int s = 0; s <= segments; ++s) {
            const float a = 2.0f * static_cast<float>(M_PI) * static_cast<float>(s) /
                            static_cast<float>(segments);
            const float c = std::cos(a), sn = std::sin(a);
            const float len = std::max(1e-6f, std::sqrt(dy * dy + dr * dr));
            mesh.addVertex(rad * c, y, rad * sn, dy * c / len, -dr / len, dy * sn / len, r, g, b);
        }
    }
    const auto stride = static_cast<std::uint32_t>(segments + 1);
    for (int k = 0; k + 1 < rings; ++k)
        for (int s = 0; s < segments; ++s) {
            const std::uint32_t a =
                base + static_cast<std::uint32_t>(k) * stride + static_cast<std::uint32_t>(s);
            mesh.indices.insert(mesh.indices.end(),
                                {a, a + stride, a + stride + 1, a, a + stride + 1, a + 1});
        }
}

} // namespace

MeshData makeArrow(float r, float g, float b) {
    MeshData mesh;
    revolve(mesh, {{0.0f, 0.0f}, {0.012f, 0.0f}, {0.012f, 0.86f}, {0.0f, 0.86f}}, 12, r, g, b);
    revolve(mesh, {{0.0f, 0.86f}, {0.04f, 0.86f}, {0.0f, 1.0f}}, 16, r, g, b);
    return mesh;
}

MeshData makeFlame() {
    MeshData mesh;
    revolve(mesh, {{0.0f, 0.0f}, {1.0f, 0.0f}, {0.7f, -0.4f}, {0.0f, -1.0f}}, 20, 1.0f, 0.62f,
            0.22f);
    return mesh;
}

MeshData makeStageBody() {
    MeshData mesh;
    constexpr float grey = 0.78f, dark = 0.22f;
    revolve(mesh, {{0.0f, -0.06f}, {0.36f, -0.06f}, {0.18f, 0.0f}}, 20, dark, dark, dark);
    revolve(mesh, {{0.0f, 0.0f}, {0.5f, 0.0f}, {0.5f, 0.93f}}, 24, grey, grey, grey);
    revolve(mesh, {{0.5f, 0.93f}, {0.5f, 1.0f}, {0.0f, 1.0f}}, 24, dark, dark, dark);
    return mesh;
}

} // namespace ofs::ide::view3d
