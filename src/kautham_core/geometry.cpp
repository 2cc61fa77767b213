#include "geometry.h"

#include <Eigen/Eigenvalues>
#include <fcl/geometry/geometric_shape_to_BVH_model.h>
#include <fcl/narrowphase/detail/primitive_shape_algorithm/triangle_distance.h>
#include <fcl/narrowphase/detail/traversal/collision_node.h>
#include <fcl/narrowphase/detail/traversal/distance/mesh_distance_traversal_node.h>


#include <Inventor/SbLinear.h>
#include <Inventor/SoDB.h>
#include <Inventor/SoInput.h>
#include <Inventor/SoPrimitiveVertex.h>
#include <Inventor/actions/SoCallbackAction.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoShape.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <tinyxml2.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <functional>
#include <mutex>
#include <set>

#include "error.h"
#include "on_every_core.h"
#include "xml_input.h"

namespace kautham {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

namespace {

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
  // ValidateDataStructure: a malformed file (an OFF header promising more faces than it has) is
  // refused instead of failing one of assimp's assertions, which aborts.
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_ValidateDataStructure | aiProcess_Triangulate | aiProcess_SortByPType);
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

// What assimp and Coin are known to mishandle is refused before they read a file: they trust it.
void check_nothing(const std::string&) {}

// A non-number among COLLADA's index or value lists makes assimp allocate gigabytes.
void check_collada_arrays(const std::string& path) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS)
    throw Error(path, "line " + std::to_string(doc.ErrorLineNum()), std::string("malformed COLLADA: ") + doc.ErrorName());
  std::function<void(const tinyxml2::XMLElement*)> visit = [&](const tinyxml2::XMLElement* e) {
    const std::string tag = e->Name();
    if (tag == "p" || tag == "float_array" || tag == "int_array" || tag == "vcount" || tag == "v" || tag == "h") parse_numbers(text_of(e), path, where(e));
    for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) visit(c);
  };
  if (doc.RootElement()) visit(doc.RootElement());
}

// assimp 5.2 reads a PLY header without end_header for ever.
void check_ply_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(64 * 1024, '\0');
  in.read(&head[0], static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  if (head.find("end_header") == std::string::npos) throw Error(path, "", "a PLY file needs an end_header line in its first 64 KiB");
}

// Open Inventor and VRML nodes can name other files (File, Inline, textures): Coin would read
// them, devices included. Such meshes are refused. Comments (# to the end of the line, outside
// quoted strings) are not read: exporters write "# File exported by ...". One pass over the words
// (std::regex took a fifth of a scene's loading).
void check_inventor_references(const std::string& path) {
  static const std::set<std::string> names_a_file = {"File", "Inline", "SoFile", "filename", "url"};
  const std::string text = read_text_file(path);
  auto word_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  bool quoted = false;
  for (size_t i = 0; i < text.size();) {
    const char c = text[i];
    if (c == '#' && !quoted) {
      i = text.find('\n', i);
      if (i == std::string::npos) break;
    } else if (c == '"') {
      quoted = !quoted;
      ++i;
    } else if (word_char(c)) {
      const size_t start = i;
      while (i < text.size() && word_char(text[i])) ++i;
      if (names_a_file.count(text.substr(start, i - start)))
        throw Error(path, "", "the mesh names other files (File, Inline, filename or url): such meshes are not read");
    } else {
      ++i;
    }
  }
}

struct MeshFormat {
  TriangleMesh (*load)(const std::string&);
  void (*check)(const std::string&);
};
const std::map<std::string, MeshFormat> kFormatsByExtension = {
    {".iv", {load_with_coin, check_inventor_references}}, {".wrl", {load_with_coin, check_inventor_references}},
    {".vrml", {load_with_coin, check_inventor_references}}, {".dae", {load_with_assimp, check_collada_arrays}},
    {".stl", {load_with_assimp, check_nothing}}, {".obj", {load_with_assimp, check_nothing}},
    {".ply", {load_with_assimp, check_ply_header}}, {".off", {load_with_assimp, check_nothing}},
    {".3ds", {load_with_assimp, check_nothing}}, {".gltf", {load_with_assimp, check_nothing}},
    {".glb", {load_with_assimp, check_nothing}}, {".fbx", {load_with_assimp, check_nothing}}};

}  // namespace

TriangleMesh load_mesh(const std::string& path) {
  require_regular_file(path);
  auto it = kFormatsByExtension.find(lower_extension(path));
  if (it == kFormatsByExtension.end()) {
    std::string known;
    for (const auto& format : kFormatsByExtension) known += (known.empty() ? "" : " ") + format.first;
    throw Error(path, "", "mesh format not read (the formats read: " + known + ")");
  }
  it->second.check(path);
  TriangleMesh mesh = it->second.load(path);
  if (mesh.triangles.empty()) throw Error(path, "", "the mesh has no triangles");
  return mesh;
}

void write_stl(const TriangleMesh& mesh, const std::string& path) {
  static std::atomic<unsigned> written{0};  // a temporary name of its own per writer, process or thread
  const std::string temporary = path + "." + std::to_string(::getpid()) + "." + std::to_string(written++) + ".part";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(path, "", "cannot be written");
    const char header[80] = "binary STL: the triangles flextamp checks";
    out.write(header, sizeof header);
    const uint32_t count = static_cast<uint32_t>(mesh.triangles.size());
    out.write(reinterpret_cast<const char*>(&count), sizeof count);
    for (const fcl::Triangle& t : mesh.triangles) {
      const fcl::Vector3d& a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
      const fcl::Vector3d normal = (b - a).cross(c - a).normalized();
      float record[12];
      for (int k = 0; k < 3; ++k) {
        record[k] = static_cast<float>(std::isfinite(normal[k]) ? normal[k] : 0.0);
        record[3 + k] = static_cast<float>(a[k]);
        record[6 + k] = static_cast<float>(b[k]);
        record[9 + k] = static_cast<float>(c[k]);
      }
      const uint16_t attributes = 0;
      out.write(reinterpret_cast<const char*>(record), sizeof record);
      out.write(reinterpret_cast<const char*>(&attributes), sizeof attributes);
    }
    if (!out.flush()) {
      out.close();
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw Error(path, "", "cannot be written");
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::filesystem::remove(temporary, error);
    throw Error(path, "", "cannot be written");
  }
}

std::shared_ptr<fcl::CollisionGeometryd> primitive_geometry(const Shape& s) {
  std::shared_ptr<fcl::CollisionGeometryd> primitive;
  switch (s.kind) {
    case Shape::Kind::Box: primitive = std::make_shared<fcl::Boxd>(s.size[0], s.size[1], s.size[2]); break;
    case Shape::Kind::Cylinder: primitive = std::make_shared<fcl::Cylinderd>(s.size[0], s.size[1]); break;
    case Shape::Kind::Sphere: primitive = std::make_shared<fcl::Sphered>(s.size[0]); break;
    case Shape::Kind::Mesh: return nullptr;
  }
  primitive->computeLocalAABB();
  return primitive;
}

std::shared_ptr<fcl::CollisionGeometryd> distance_proxy(const Shape& s) {
  const Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  fcl::BVHModel<fcl::OBBRSSd> made;
  // How far the primitive reaches along a unit direction (its support function).
  std::function<double(const Eigen::Vector3d&)> reach;
  switch (s.kind) {
    case Shape::Kind::Box:
      fcl::generateBVHModel(made, fcl::Boxd(s.size[0], s.size[1], s.size[2]), origin);
      reach = [&s](const Eigen::Vector3d& n) { return 0.5 * n.cwiseAbs().dot(s.size); };
      break;
    case Shape::Kind::Cylinder:
      fcl::generateBVHModel(made, fcl::Cylinderd(s.size[0], s.size[1]), origin, 16, 1);
      reach = [&s](const Eigen::Vector3d& n) { return s.size[0] * n.head<2>().norm() + 0.5 * s.size[1] * std::abs(n[2]); };
      break;
    case Shape::Kind::Sphere:
      fcl::generateBVHModel(made, fcl::Sphered(s.size[0]), origin, 8, 8);
      reach = [&s](const Eigen::Vector3d&) { return s.size[0]; };
      break;
    case Shape::Kind::Mesh: return nullptr;
  }
  // The tessellation has its vertices on the surface, so it lies inside: grown about the centre
  // until every face plane is at least as far out as the primitive reaches along its normal.
  std::vector<fcl::Vector3d> vertices(made.vertices, made.vertices + made.num_vertices);
  std::vector<fcl::Triangle> triangles(made.tri_indices, made.tri_indices + made.num_tris);
  double grow = 1;
  for (const fcl::Triangle& t : triangles) {
    const Eigen::Vector3d &a = vertices[t[0]], &b = vertices[t[1]], &c = vertices[t[2]];
    Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() < 1e-15) continue;
    n.normalize();
    const double plane = std::abs(n.dot(a));
    if (plane > 0) grow = std::max(grow, reach(n) / plane);
  }
  for (fcl::Vector3d& v : vertices) v *= grow * (1 + 1e-9);
  auto proxy = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  proxy->beginModel();
  proxy->addSubModel(vertices, triangles);
  proxy->endModel();
  proxy->computeLocalAABB();
  return proxy;
}

namespace {

GeometryCache::Key mesh_key(const Shape& s) { return {s.mesh, {s.mesh_scale[0], s.mesh_scale[1], s.mesh_scale[2]}}; }

TriangleMesh load_scaled_mesh(const Shape& s) {
  TriangleMesh mesh = load_mesh(s.mesh);
  for (fcl::Vector3d& v : mesh.vertices) v = v.cwiseProduct(s.mesh_scale);
  return mesh;
}

// FCL's OBBRSS fitter spends a third of a mesh scene's loading in a Jacobi eigen solver and a
// pass of its own for the box. This one takes the principal axes of the node's vertices in closed
// form (Eigen) and the box from one pass of projections; the rectangle-swept sphere is FCL's own
// fit on those axes, as tight as FCL's (a looser one made distance queries 2 to 4 times slower).
class AxesFitOBBRSS : public fcl::detail::BVFitterBase<fcl::OBBRSSd> {
 public:
  void set(fcl::Vector3d* vertices, fcl::Triangle* triangles, fcl::BVHModelType type) override { set(vertices, nullptr, triangles, type); }
  void set(fcl::Vector3d* vertices, fcl::Vector3d* previous, fcl::Triangle* triangles, fcl::BVHModelType type) override {
    if (type != fcl::BVH_MODEL_TRIANGLES) throw Error("AxesFitOBBRSS fits triangle models only");
    vertices_ = vertices;
    previous_ = previous;
    triangles_ = triangles;
  }
  fcl::OBBRSSd fit(unsigned int* primitives, int count) override {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Matrix3d moments = Eigen::Matrix3d::Zero();
    each_vertex(primitives, count, [&](const Eigen::Vector3d& p) {
      sum += p;
      moments.noalias() += p * p.transpose();
    });
    const double n = 3.0 * count * (previous_ ? 2 : 1);
    const Eigen::Matrix3d covariance = moments / n - (sum / n) * (sum / n).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
    solver.computeDirect(covariance);  // eigenvalues ascending
    Eigen::Matrix3d axes;
    axes.col(0) = solver.eigenvectors().col(2).normalized();
    if (!axes.col(0).allFinite()) axes.col(0) = Eigen::Vector3d::UnitX();
    Eigen::Vector3d second = solver.eigenvectors().col(1);
    second -= second.dot(axes.col(0)) * axes.col(0);
    axes.col(1) = second.norm() > 1e-6 ? second.normalized() : axes.col(0).unitOrthogonal();
    axes.col(2) = axes.col(0).cross(axes.col(1));
    Eigen::Vector3d low = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), high = -low;
    each_vertex(primitives, count, [&](const Eigen::Vector3d& p) {
      const Eigen::Vector3d local = axes.transpose() * p;
      low = low.cwiseMin(local);
      high = high.cwiseMax(local);
    });
    fcl::OBBRSSd bv;
    bv.obb.axis = axes;
    bv.obb.To = axes * (0.5 * (low + high));
    bv.obb.extent = 0.5 * (high - low);
    bv.rss.axis = axes;
    fcl::getRadiusAndOriginAndRectangleSize(vertices_, previous_, triangles_, primitives, count, axes, bv.rss.To, bv.rss.l, bv.rss.r);
    return bv;
  }
  void clear() override { vertices_ = previous_ = nullptr; triangles_ = nullptr; }

 private:
  template <class F>
  void each_vertex(const unsigned int* primitives, int count, F&& f) const {
    for (int i = 0; i < count; ++i) {
      const fcl::Triangle& t = triangles_[primitives[i]];
      for (int k = 0; k < 3; ++k) {
        f(vertices_[t[k]]);
        if (previous_) f(previous_[t[k]]);
      }
    }
  }
  fcl::Vector3d* vertices_ = nullptr;
  fcl::Vector3d* previous_ = nullptr;
  fcl::Triangle* triangles_ = nullptr;
};

}  // namespace

std::shared_ptr<fcl::CollisionGeometryd> mesh_geometry(const TriangleMesh& mesh, MeshFit fit) {
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  if (fit == MeshFit::Axes) model->bv_fitter = std::make_shared<AxesFitOBBRSS>();
  model->beginModel();
  model->addSubModel(mesh.vertices, mesh.triangles);
  model->endModel();
  model->computeLocalAABB();
  return model;
}

std::shared_ptr<fcl::CollisionGeometryd> GeometryCache::geometry(const Shape& s) {
  if (auto primitive = primitive_geometry(s)) return primitive;
  const Key key = mesh_key(s);
  if (auto held = meshes_[key].lock()) return held;
  std::shared_ptr<fcl::CollisionGeometryd> model;
  if (auto ready = prefetched_.find(key); ready != prefetched_.end()) {
    model = std::move(ready->second);
    prefetched_.erase(ready);
  } else {
    model = mesh_geometry(load_scaled_mesh(s));
  }
  for (auto it = meshes_.begin(); it != meshes_.end();) it = it->second.expired() ? meshes_.erase(it) : std::next(it);
  meshes_[key] = model;
  return model;
}

void GeometryCache::prefetch(const std::vector<const RobotModel*>& models) {
  std::vector<std::pair<Key, TriangleMesh>> todo;
  std::set<Key> seen;
  for (const RobotModel* model : models)
    for (const Link& link : model->links)
      for (const Shape& s : link.shapes) {
        const Key key = mesh_key(s);
        if (s.kind != Shape::Kind::Mesh || !seen.insert(key).second || prefetched_.count(key)) continue;
        if (auto it = meshes_.find(key); it != meshes_.end() && !it->second.expired()) continue;
        todo.emplace_back(key, load_scaled_mesh(s));
      }
  std::vector<std::shared_ptr<fcl::CollisionGeometryd>> built(todo.size());
  std::vector<std::exception_ptr> failed(todo.size());
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t k; (k = next++) < todo.size();) try {
        built[k] = mesh_geometry(todo[k].second);
      } catch (...) {
        failed[k] = std::current_exception();
      }
  };
  on_every_core(todo.size(), work);
  for (size_t k = 0; k < todo.size(); ++k) {
    if (failed[k]) std::rethrow_exception(failed[k]);
    prefetched_[todo[k].first] = std::move(built[k]);
  }
}

size_t GeometryCache::meshes_loaded() const {
  size_t held = 0;
  for (const auto& entry : meshes_) held += !entry.second.expired();
  return held;
}

namespace {

// FCL's mesh distance traversal that keeps the least bound of the node pairs it prunes. Every pair
// of triangles is either measured or under a pruned node pair, so the distance is at least the
// lesser of the nearest measured pair and that bound: never less than the nearest pair found
// divided by 1 + rel_err, seldom much more (the pruned pair nearest is mostly just past FCL's
// threshold), at no extra cost.
struct PrunedBoundTraversal : fcl::detail::MeshDistanceTraversalNodeOBBRSS<double> {
  mutable double least_pruned = std::numeric_limits<double>::infinity();
  bool canStop(double c) const override {
    const bool stop = MeshDistanceTraversalNodeOBBRSS::canStop(c);
    if (stop) least_pruned = std::min(least_pruned, c);
    return stop;
  }
};

// Per thread, by mesh and the object it is measured against: any two triangles of theirs are as
// good a start as another (their distance is at least the least), so a stale entry is only slower.
struct Witness {
  const void* mesh_b = nullptr;
  int triangle_a = -1, triangle_b = -1;
};

Witness& witness_of(const fcl::CollisionGeometryd& mesh_a, const fcl::CollisionObjectd& b) {
  thread_local std::map<std::pair<const void*, const void*>, Witness> witnesses;
  if (witnesses.size() > 4096) witnesses.clear();  // meshes and objects of problems closed since
  return witnesses[{&mesh_a, &b}];
}

}  // namespace

double lower_distance_bound(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b, double cap, double slack) {
  using Model = fcl::BVHModel<fcl::OBBRSSd>;
  const auto* model_a = dynamic_cast<const Model*>(a.collisionGeometry().get());
  const auto* model_b = dynamic_cast<const Model*>(b.collisionGeometry().get());
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result(cap * (1 + slack));
  if (!model_a || !model_b) {
    fcl::distance(&a, &b, request, result);
    return result.min_distance;
  }
  PrunedBoundTraversal node;
  fcl::detail::initialize(node, *model_a, a.getTransform(), *model_b, b.getTransform(), request, result);
  node.rel_err = slack;
  node.abs_err = std::numeric_limits<double>::infinity();  // FCL prunes on both bounds: only the relative one counts
  // The two triangles nearest when these meshes were last measured are near again (the next state
  // of a motion): their distance, known before the traversal starts, lets it prune from the roots.
  Witness& witness = witness_of(*model_a, b);
  if (witness.mesh_b == model_b && witness.triangle_a < model_a->num_tris && witness.triangle_b < model_b->num_tris) {
    const fcl::Triangle& s = model_a->tri_indices[witness.triangle_a];
    const fcl::Triangle& t = model_b->tri_indices[witness.triangle_b];
    fcl::Vector3d p, q;
    const double d = fcl::detail::TriangleDistance<double>::triDistance(model_a->vertices[s[0]], model_a->vertices[s[1]], model_a->vertices[s[2]],
                                                                        model_b->vertices[t[0]], model_b->vertices[t[1]], model_b->vertices[t[2]], node.tf, p, q);
    if (d < result.min_distance) result.update(d, model_a, model_b, witness.triangle_a, witness.triangle_b);
  }
  fcl::detail::distance(&node);
  if (result.min_distance < cap * (1 + slack)) witness = {model_b, static_cast<int>(result.b1), static_cast<int>(result.b2)};
  return std::min({cap, result.min_distance, node.least_pruned});
}

double bounding_radius(const fcl::CollisionGeometryd& g) {
  const fcl::AABBd& box = g.aabb_local;
  return box.min_.cwiseAbs().cwiseMax(box.max_.cwiseAbs()).norm();
}

}  // namespace kautham
