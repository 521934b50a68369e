// Mesh files -> triangle pieces (private to the collision area).
#pragma once
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace pivotplan::collision_detail {

/// One sub-mesh of a file, vertices welded by position, in the shape frame S (node transforms
/// and the scale applied).
struct MeshPiece {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;
  bool convex = false;  ///< Closed (every edge shared by two triangles) and convex.
};

/// Read an STL, OBJ or DAE file with assimp. Throws InputError naming `what` and the file if it
/// is missing, unreadable, has no triangles or non-finite vertices, or a vertex (scaled) with a
/// component beyond +-max_coordinate [m] (the collision world passes kMaxCoordinate; the mesh
/// cache reads files unscaled, unbounded).
std::vector<MeshPiece> loadMeshPieces(
    const std::string& path, const Eigen::Vector3d& scale, const std::string& what,
    double max_coordinate = std::numeric_limits<double>::infinity());

/// True if the piece has triangles and every undirected edge is shared by exactly two of them.
bool isClosed(const MeshPiece& piece);

/// Closed and convex test: every edge in exactly two triangles, and every vertex on one side of
/// every (non-degenerate) triangle's plane within tol * (bounding box diagonal).
/// 1e-6: float32 files (STL) and 6-digit text files round coplanar facets by ~1e-7 relative.
bool isClosedConvex(const MeshPiece& piece, double tol = 1e-6);

}  // namespace pivotplan::collision_detail
