// Every other format goes through assimp. Node transforms are baked in (PreTransformVertices)
// and polygons are kept as polygons: triangulation and welding happen in our own repair step,
// so that its record of repairs covers these formats too.
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <string>

#include "io/readers.h"

namespace qc::io_detail {

bool assimp_supports_extension(const std::string& ext) {
  Assimp::Importer importer;
  return importer.IsExtensionSupported(ext);
}

PolygonSoup read_with_assimp(const std::string& path) {
  Assimp::Importer importer;
  // Points and lines are of no use to a surface; drop them at import.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_PreTransformVertices | aiProcess_SortByPType | aiProcess_ValidateDataStructure);
  if (!scene) {
    std::string msg = importer.GetErrorString();
    if (msg.empty()) msg = "assimp could not read the file";
    fail(path, msg);
  }
  PolygonSoup soup;
  std::vector<int> poly;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    if (!(mesh->mPrimitiveTypes & (aiPrimitiveType_TRIANGLE | aiPrimitiveType_POLYGON))) continue;
    const int base = static_cast<int>(soup.points.size());
    for (unsigned i = 0; i < mesh->mNumVertices; ++i) {
      const aiVector3D& v = mesh->mVertices[i];
      Vec3 p{v.x, v.y, v.z};
      if (!is_finite(p))
        fail(path, "mesh " + std::to_string(m) + " vertex " + std::to_string(i) +
                       " is NaN or infinite");
      soup.points.push_back(p);
    }
    std::string gname = mesh->mName.length > 0 ? std::string(mesh->mName.C_Str())
                                               : "mesh" + std::to_string(m);
    const int group = static_cast<int>(soup.group_names.size());
    soup.group_names.push_back(gname);
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices < 3) continue;
      poly.clear();
      for (unsigned k = 0; k < face.mNumIndices; ++k) {
        if (face.mIndices[k] >= mesh->mNumVertices)
          fail(path, "mesh " + std::to_string(m) + " face " + std::to_string(f) +
                         ": vertex index out of range");
        poly.push_back(base + static_cast<int>(face.mIndices[k]));
      }
      soup.add_polygon(poly.data(), poly.size());
      soup.polygon_group.push_back(group);
    }
  }
  return soup;
}

}  // namespace qc::io_detail
