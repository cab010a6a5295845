#include "render/vehicle_model.h"

#include <assimp/IOStream.hpp>
#include <assimp/IOSystem.hpp>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "render/render_files.h"

namespace lksim {
namespace {

const char* const kWheelNames[4] = {"wheel_fl", "wheel_fr", "wheel_rl", "wheel_rr"};

// A read-only stream over a file's bytes.
class BytesStream : public Assimp::IOStream {
 public:
  explicit BytesStream(std::string bytes) : bytes_(std::move(bytes)) {}
  size_t Read(void* buffer, size_t size, size_t count) override {
    if (size == 0) return 0;
    const size_t n = std::min(count, (bytes_.size() - pos_) / size);
    std::memcpy(buffer, bytes_.data() + pos_, n * size);
    pos_ += n * size;
    return n;
  }
  size_t Write(const void*, size_t, size_t) override { return 0; }
  aiReturn Seek(size_t offset, aiOrigin origin) override {
    const size_t base = origin == aiOrigin_SET ? 0 : origin == aiOrigin_CUR ? pos_ : bytes_.size();
    if (base + offset > bytes_.size()) return aiReturn_FAILURE;
    pos_ = base + offset;
    return aiReturn_SUCCESS;
  }
  size_t Tell() const override { return pos_; }
  size_t FileSize() const override { return bytes_.size(); }
  void Flush() override {}

 private:
  std::string bytes_;
  size_t pos_ = 0;
};

// Lets assimp read through ReadModelFile: files on disk, or the model and
// the .mtl it names built into the render module.
class SourceIOSystem : public Assimp::IOSystem {
 public:
  bool Exists(const char* path) const override { return ReadModelFile(path).has_value(); }
  char getOsSeparator() const override { return '/'; }
  Assimp::IOStream* Open(const char* path, const char* mode) override {
    if (std::strchr(mode, 'w')) return nullptr;
    std::optional<std::string> bytes = ReadModelFile(path);
    return bytes ? new BytesStream(std::move(*bytes)) : nullptr;
  }
  void Close(Assimp::IOStream* stream) override { delete stream; }
};

void Collect(const aiScene* s, const aiNode* node, int wheel, const std::array<Vec3f, 4>& hubs,
             VehicleModel& out, std::array<bool, 4>& seen) {
  const std::string name = node->mName.C_Str();
  for (int i = 0; i < 4; ++i)
    if (name == kWheelNames[i]) wheel = i, seen[i] = true;
  for (unsigned m = 0; m < node->mNumMeshes; ++m) {
    const aiMesh* mesh = s->mMeshes[node->mMeshes[m]];
    MeshPart part;
    part.wheel = wheel;
    const aiMaterial* mat = s->mMaterials[mesh->mMaterialIndex];
    aiColor4D kd(0.7f, 0.7f, 0.7f, 1), ks(0, 0, 0, 1), ke(0, 0, 0, 1);
    mat->Get(AI_MATKEY_COLOR_DIFFUSE, kd);
    part.color = Vec3f(kd.r, kd.g, kd.b);
    // Without Ks and Ns the old defaults: paint-like body, dull wheels.
    if (mat->Get(AI_MATKEY_COLOR_SPECULAR, ks) == aiReturn_SUCCESS && ks.r + ks.g + ks.b > 0)
      part.specular = std::max({ks.r, ks.g, ks.b});
    float ns = 0;
    part.shininess = mat->Get(AI_MATKEY_SHININESS, ns) == aiReturn_SUCCESS && ns > 0 ? std::min(ns, 256.0f)
                     : wheel >= 0                                                  ? 8.0f
                                                                                   : 40.0f;
    part.emissive = mat->Get(AI_MATKEY_COLOR_EMISSIVE, ke) == aiReturn_SUCCESS && ke.r + ke.g + ke.b > 0;
    aiString mat_name;
    mat->Get(AI_MATKEY_NAME, mat_name);
    part.paint = std::strcmp(mat_name.C_Str(), "paint") == 0 || std::strcmp(mat_name.C_Str(), "lid") == 0;
    const Vec3f offset = wheel >= 0 ? hubs[wheel] : Vec3f::Zero();
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (unsigned k = 0; k < 3; ++k) {
        const aiVector3D& p = mesh->mVertices[face.mIndices[k]];
        const aiVector3D n = mesh->HasNormals() ? mesh->mNormals[face.mIndices[k]] : aiVector3D(0, 0, 1);
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
          throw std::runtime_error("non-finite vertex in the model");
        part.positions.insert(part.positions.end(), {p.x - offset.x(), p.y - offset.y(), p.z - offset.z()});
        part.normals.insert(part.normals.end(), {n.x, n.y, n.z});
      }
    }
    if (!part.positions.empty()) out.parts.push_back(std::move(part));
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) Collect(s, node->mChildren[c], wheel, hubs, out, seen);
}

// Loads every part; `wheels` false reads the wheel nodes as body parts.
VehicleModel Load(const std::string& path, const std::array<Vec3f, 4>& hubs, bool wheels) {
  Assimp::Importer importer;
  importer.SetIOHandler(new SourceIOSystem);  // the importer owns it
  const aiScene* s = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_GenNormals |
                                                 aiProcess_JoinIdenticalVertices);
  if (!s || !s->mRootNode) throw std::runtime_error(path + ": cannot load model: " + importer.GetErrorString());
  VehicleModel model;
  model.hubs = hubs;
  std::array<bool, 4> seen{};
  Collect(s, s->mRootNode, -1, hubs, model, seen);
  if (wheels) {
    for (int i = 0; i < 4; ++i)
      if (!seen[i]) throw std::runtime_error(path + ": model has no node '" + kWheelNames[i] + "'");
  } else {
    for (MeshPart& part : model.parts) part.wheel = -1;
  }
  if (model.parts.empty()) throw std::runtime_error(path + ": model has no triangles");
  model.lo = Vec3f::Constant(1e30f), model.hi = Vec3f::Constant(-1e30f);
  for (const MeshPart& part : model.parts)
    for (size_t i = 0; i < part.positions.size(); i += 3) {
      const Vec3f at = Vec3f(part.positions[i], part.positions[i + 1], part.positions[i + 2]) +
                       (part.wheel >= 0 ? hubs[part.wheel] : Vec3f::Zero());
      model.lo = model.lo.cwiseMin(at), model.hi = model.hi.cwiseMax(at);
    }
  return model;
}

}  // namespace

VehicleModel LoadVehicleModel(const std::string& path, const std::array<Vec3f, 4>& hubs) {
  return Load(path, hubs, true);
}

VehicleModel LoadRigidModel(const std::string& path) {
  const std::array<Vec3f, 4> no_hubs{Vec3f::Zero(), Vec3f::Zero(), Vec3f::Zero(), Vec3f::Zero()};
  return Load(path, no_hubs, false);
}

}  // namespace lksim
