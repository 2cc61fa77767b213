#include "geometry.h"

#include <Inventor/SbLinear.h>
#include <Inventor/SoDB.h>
#include <Inventor/SoInput.h>
#include <Inventor/SoPrimitiveVertex.h>
#include <Inventor/actions/SoCallbackAction.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoShape.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <filesystem>
#include <mutex>

#include "error.h"
#include "xml_input.h"

namespace kautham {
namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

// Triangles of a node (whose pose in the mesh's frame is `transform`) and of its children.
void add_node(const aiScene* scene, const aiNode* node, const aiMatrix4x4& transform, TriangleMesh& mesh) {
  for (unsigned k = 0; k < node->mNumMeshes; ++k) {
    const aiMesh* a = scene->mMeshes[node->mMeshes[k]];
    const size_t base = mesh.vertices.size();
    for (unsigned v = 0; v < a->mNumVertices; ++v) {
      const aiVector3D p = transform * a->mVertices[v];
      mesh.vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < a->mNumFaces; ++f)
      if (a->mFaces[f].mNumIndices == 3)
        mesh.triangles.emplace_back(base + a->mFaces[f].mIndices[0], base + a->mFaces[f].mIndices[1], base + a->mFaces[f].mIndices[2]);
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) add_node(scene, node->mChildren[c], transform * node->mChildren[c]->mTransformation, mesh);
}

TriangleMesh load_with_assimp(const std::string& path) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (!scene || !scene->mRootNode) throw Error(path, "", std::string("cannot read mesh: ") + importer.GetErrorString());
  // assimp folds a COLLADA file's <unit> and <up_axis> into the root node's transform; Kautham
  // takes the vertices as written (only the URDF's scale applies), so that transform is left out.
  TriangleMesh mesh;
  add_node(scene, scene->mRootNode, lower_extension(path) == ".dae" ? aiMatrix4x4() : scene->mRootNode->mTransformation, mesh);
  return mesh;
}

void add_coin_triangle(void* data, SoCallbackAction* action, const SoPrimitiveVertex* v1, const SoPrimitiveVertex* v2,
                       const SoPrimitiveVertex* v3) {
  auto* mesh = static_cast<TriangleMesh*>(data);
  const SbMatrix& model = action->getModelMatrix();
  const size_t base = mesh->vertices.size();
  for (const SoPrimitiveVertex* v : {v1, v2, v3}) {
    SbVec3f p;
    model.multVecMatrix(v->getPoint(), p);
    mesh->vertices.emplace_back(p[0], p[1], p[2]);
  }
  mesh->triangles.emplace_back(base, base + 1, base + 2);
}

TriangleMesh load_with_coin(const std::string& path) {
  static std::once_flag init;
  std::call_once(init, [] { SoDB::init(); });
  SoInput input;
  if (!input.openFile(path.c_str(), TRUE)) throw Error(path, "", "cannot open Open Inventor / VRML file");
  SoSeparator* root = SoDB::readAll(&input);
  if (!root) throw Error(path, "", "malformed Open Inventor / VRML file");
  root->ref();
  TriangleMesh mesh;
  SoCallbackAction action;
  action.addTriangleCallback(SoShape::getClassTypeId(), add_coin_triangle, &mesh);
  action.apply(root);
  root->unref();
  return mesh;
}

using MeshLoader = TriangleMesh (*)(const std::string&);
const std::map<std::string, MeshLoader> kLoadersByExtension = {
    {".iv", load_with_coin}, {".wrl", load_with_coin}, {".vrml", load_with_coin}};

}  // namespace

TriangleMesh load_mesh(const std::string& path) {
  require_regular_file(path);
  auto it = kLoadersByExtension.find(lower_extension(path));
  TriangleMesh mesh = (it == kLoadersByExtension.end() ? load_with_assimp : it->second)(path);
  if (mesh.triangles.empty()) throw Error(path, "", "the mesh has no triangles");
  return mesh;
}

std::shared_ptr<fcl::CollisionGeometryd> primitive_geometry(const Shape& s, double pad) {
  std::shared_ptr<fcl::CollisionGeometryd> primitive;
  switch (s.kind) {
    case Shape::Kind::Box: primitive = std::make_shared<fcl::Boxd>(s.size[0] + 2 * pad, s.size[1] + 2 * pad, s.size[2] + 2 * pad); break;
    case Shape::Kind::Cylinder: primitive = std::make_shared<fcl::Cylinderd>(s.size[0] + pad, s.size[1] + 2 * pad); break;
    case Shape::Kind::Sphere: primitive = std::make_shared<fcl::Sphered>(s.size[0] + pad); break;
    case Shape::Kind::Mesh: return nullptr;
  }
  primitive->computeLocalAABB();
  return primitive;
}

std::shared_ptr<fcl::CollisionGeometryd> GeometryCache::geometry(const Shape& s) {
  if (auto primitive = primitive_geometry(s)) return primitive;
  const std::pair<std::string, std::array<double, 3>> key{s.mesh, {s.mesh_scale[0], s.mesh_scale[1], s.mesh_scale[2]}};
  if (auto held = meshes_[key].lock()) return held;
  TriangleMesh mesh = load_mesh(s.mesh);
  for (fcl::Vector3d& v : mesh.vertices) v = v.cwiseProduct(s.mesh_scale);
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  model->beginModel();
  model->addSubModel(mesh.vertices, mesh.triangles);
  model->endModel();
  model->computeLocalAABB();
  for (auto it = meshes_.begin(); it != meshes_.end();) it = it->second.expired() ? meshes_.erase(it) : std::next(it);
  meshes_[key] = model;
  return model;
}

size_t GeometryCache::meshes_loaded() const {
  size_t held = 0;
  for (const auto& entry : meshes_) held += !entry.second.expired();
  return held;
}

double bounding_radius(const fcl::CollisionGeometryd& g) {
  const fcl::AABBd& box = g.aabb_local;
  return box.min_.cwiseAbs().cwiseMax(box.max_.cwiseAbs()).norm();
}

}  // namespace kautham
