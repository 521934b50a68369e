#include "mesh_loader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

#include <Eigen/Geometry>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "pivotplan/common/error.hpp"

namespace pivotplan::collision_detail {
namespace {

Eigen::Matrix4d toEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d out;
  out << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3,
      m.d4;
  return out;
}

// Weld vertices that coincide (assimp keeps per-face copies when normals or texture
// coordinates differ, e.g. an OBJ cube with face normals), so closedness can be tested.
void weld(MeshPiece& piece) {
  Eigen::Vector3d lo = piece.vertices.front(), hi = lo;
  for (const auto& v : piece.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double eps = std::max(1e-12, 1e-9 * (hi - lo).norm());
  std::map<std::tuple<long long, long long, long long>, int> index;
  std::vector<Eigen::Vector3d> unique;
  std::vector<int> remap(piece.vertices.size());
  for (std::size_t i = 0; i < piece.vertices.size(); ++i) {
    const Eigen::Vector3d& v = piece.vertices[i];
    const auto k = std::make_tuple(std::llround(v.x() / eps), std::llround(v.y() / eps),
                                   std::llround(v.z() / eps));
    auto it = index.find(k);
    if (it == index.end()) {
      it = index.emplace(k, static_cast<int>(unique.size())).first;
      unique.push_back(v);
    }
    remap[i] = it->second;
  }
  std::vector<Eigen::Vector3i> tris;
  tris.reserve(piece.triangles.size());
  for (const auto& t : piece.triangles) {
    const Eigen::Vector3i r(remap[t[0]], remap[t[1]], remap[t[2]]);
    if (r[0] != r[1] && r[1] != r[2] && r[0] != r[2]) tris.push_back(r);
  }
  piece.vertices = std::move(unique);
  piece.triangles = std::move(tris);
}

void collect(const aiScene* scene, const aiNode* node, const Eigen::Matrix4d& X_parent,
             const Eigen::Vector3d& scale, std::vector<MeshPiece>& out) {
  const Eigen::Matrix4d X = X_parent * toEigen(node->mTransformation);
  for (unsigned k = 0; k < node->mNumMeshes; ++k) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[k]];
    MeshPiece piece;
    piece.vertices.reserve(mesh->mNumVertices);
    for (unsigned i = 0; i < mesh->mNumVertices; ++i) {
      const aiVector3D& v = mesh->mVertices[i];
      const Eigen::Vector4d p = X * Eigen::Vector4d(v.x, v.y, v.z, 1.0);
      piece.vertices.push_back(scale.cwiseProduct(p.head<3>()));
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines after triangulation
      piece.triangles.emplace_back(face.mIndices[0], face.mIndices[1], face.mIndices[2]);
    }
    if (!piece.triangles.empty()) out.push_back(std::move(piece));
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c)
    collect(scene, node->mChildren[c], X, scale, out);
}

}  // namespace

std::vector<MeshPiece> loadMeshPieces(const std::string& path, const Eigen::Vector3d& scale,
                                      const std::string& what, double max_coordinate) {
  const std::string where = what + ": mesh file '" + path + "'";
  if (!std::ifstream(path).good()) throw InputError(where + " does not exist or is unreadable");
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || !scene->mRootNode)
    throw InputError(where + " could not be read: " + importer.GetErrorString());
  std::vector<MeshPiece> pieces;
  collect(scene, scene->mRootNode, Eigen::Matrix4d::Identity(), scale, pieces);
  if (pieces.empty()) throw InputError(where + " has no triangles");
  for (auto& p : pieces) {
    for (const auto& v : p.vertices)
      if (!v.allFinite()) throw InputError(where + " has a non-finite vertex");
    for (const auto& v : p.vertices)
      if (!(v.cwiseAbs().maxCoeff() <= max_coordinate)) {
        std::ostringstream o;
        o << where << " (scale " << scale.x() << " " << scale.y() << " " << scale.z()
          << ") has a vertex beyond +-" << max_coordinate << " m of its frame: [" << v.transpose()
          << "]";
        throw InputError(o.str());
      }
    weld(p);
    if (p.triangles.empty()) throw InputError(where + " has only degenerate triangles");
    p.convex = isClosedConvex(p);
  }
  return pieces;
}

bool isClosed(const MeshPiece& piece) {
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : piece.triangles)
    for (int e = 0; e < 3; ++e) {
      const int i = t[e], j = t[(e + 1) % 3];
      ++edges[{std::min(i, j), std::max(i, j)}];
    }
  for (const auto& kv : edges)
    if (kv.second != 2) return false;
  return !piece.triangles.empty();
}

bool isClosedConvex(const MeshPiece& piece, double tol) {
  if (piece.triangles.size() < 4 || piece.vertices.size() < 4) return false;
  if (!isClosed(piece)) return false;
  Eigen::Vector3d lo = piece.vertices.front(), hi = lo;
  for (const auto& v : piece.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double size = (hi - lo).norm();
  if (!(size > 0.0)) return false;
  const double eps = tol * size;
  // Convex: each triangle's plane supports the whole vertex set (all vertices on one side).
  for (const auto& t : piece.triangles) {
    const Eigen::Vector3d& p0 = piece.vertices[t[0]];
    Eigen::Vector3d n = (piece.vertices[t[1]] - p0).cross(piece.vertices[t[2]] - p0);
    const double len = n.norm();
    if (len <= 1e-12 * size * size) continue;  // degenerate sliver: no plane
    n /= len;
    double lo_s = 0.0, hi_s = 0.0;
    for (const auto& v : piece.vertices) {
      const double s = n.dot(v - p0);
      lo_s = std::min(lo_s, s);
      hi_s = std::max(hi_s, s);
    }
    if (lo_s < -eps && hi_s > eps) return false;
  }
  return true;
}

}  // namespace pivotplan::collision_detail
