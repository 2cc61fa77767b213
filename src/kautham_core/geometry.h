// Shapes to FCL collision geometry: URDF primitives, and meshes loaded once per (file, scale).
// Mesh loaders are chosen by file extension: Coin3D for Open Inventor / VRML (.iv .wrl .vrml),
// assimp for .dae .stl .obj .ply .off .3ds .gltf .glb .fbx; other extensions are refused. A format is
// one table entry: its loader and a check of what that loader mishandles.
#pragma once
#include <fcl/fcl.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "robot_model.h"

namespace kautham {

struct TriangleMesh {
  std::vector<fcl::Vector3d> vertices;
  std::vector<fcl::Triangle> triangles;
};

// A file's extension in lower case, dot included (".dae"): what picks its mesh loader.
std::string lower_extension(const std::string& path);

// Throws kautham::Error naming the file when it cannot be read or holds no triangles.
TriangleMesh load_mesh(const std::string& path);

// Writes the mesh as binary STL, whole (a temporary file renamed into place), so that a viewer
// draws the triangles that are checked. Throws kautham::Error naming the file when it cannot.
void write_stl(const TriangleMesh& mesh, const std::string& path);

// A mesh's bounding-volume tree (FCL's OBBRSS). MeshFit::Axes fits each node by its principal axes
// in one pass (most of a mesh scene's loading was FCL's own fit); MeshFit::Fcl is FCL's fitter, the
// baseline of `kautham_bench --meshes`.
enum class MeshFit { Axes, Fcl };
std::shared_ptr<fcl::CollisionGeometryd> mesh_geometry(const TriangleMesh& mesh, MeshFit fit = MeshFit::Axes);

// A box, cylinder or sphere; nullptr for a mesh.
std::shared_ptr<fcl::CollisionGeometryd> primitive_geometry(const Shape& shape);

// For distance queries, a triangle mesh that holds the box, cylinder or sphere (nullptr for a mesh,
// which is measured itself): FCL's distances between triangles are exact, while its GJK distances
// of primitives can be far too large (a 0.1 m box 7.5 cm from a wall measured at 31 cm), which
// would certify motions through it.
std::shared_ptr<fcl::CollisionGeometryd> distance_proxy(const Shape& shape);

// Mesh geometry shared by every part that uses the same file at the same scale, for as long as one
// does: the mesh of a removed obstacle is released with its last part.
class GeometryCache {
 public:
  using Key = std::pair<std::string, std::array<double, 3>>;  // a mesh file at a scale
  std::shared_ptr<fcl::CollisionGeometryd> geometry(const Shape& shape);
  // Loads the meshes of these models that are not held yet, the files one after the other (Coin is
  // not thread-safe) and their bounding-volume trees on every core: the trees are most of a mesh
  // scene's loading. They are held until geometry() hands them out.
  void prefetch(const std::vector<const RobotModel*>& models);
  size_t meshes_loaded() const;  // meshes held by some part now

 private:
  std::map<Key, std::weak_ptr<fcl::CollisionGeometryd>> meshes_;
  std::map<Key, std::shared_ptr<fcl::CollisionGeometryd>> prefetched_;
};

// A lower bound of the distance of two BVH models (meshes, distance proxies), at most `cap`: FCL
// may stop at (1 + slack) times the least distance (it prunes what cannot be that much nearer); the
// bound is the lesser of the nearest triangles it measured and the nearest node pair it pruned (at
// least its answer divided by 1 + slack); with slack 0 it is the distance. Near surfaces (a can 2 cm
// above a table) a slack of 0.25 costs 14 microseconds where the distance costs 5 milliseconds.
// fcl::distance cannot be asked for it: FCL 0.7 copies rel_err and abs_err into its traversal
// before the request is set.
double lower_distance_bound(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b, double cap, double slack);

// Radius of a ball around the shape's origin containing it.
double bounding_radius(const fcl::CollisionGeometryd& geometry);

}  // namespace kautham
