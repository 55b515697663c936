// Every other format goes through assimp. Node transforms are baked in (PreTransformVertices)
// and polygons are kept as polygons: triangulation and welding happen in our own repair step,
// so that its record of repairs covers these formats too.
#include "io/read_assimp.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <filesystem>
#include <string>

#include "core/errors.h"
#include "io/image.h"
#include "io/read_error.h"

namespace qc::io_detail {
namespace {

/// A texture the scene holds itself: compressed file bytes (PNG, JPEG) or raw BGRA texels.
Image embedded_image(const std::string& name, const aiTexture& t) {
  if (t.mHeight == 0)
    return decode_image(name, std::string_view(reinterpret_cast<const char*>(t.pcData), t.mWidth));
  Image img;
  img.width = static_cast<int>(t.mWidth);
  img.height = static_cast<int>(t.mHeight);
  img.rgba.resize(4ull * img.width * img.height);
  for (std::size_t i = 0; i < static_cast<std::size_t>(img.width) * img.height; ++i) {
    const aiTexel& x = t.pcData[i];
    img.rgba[4 * i] = x.r, img.rgba[4 * i + 1] = x.g, img.rgba[4 * i + 2] = x.b,
                 img.rgba[4 * i + 3] = x.a;
  }
  return img;
}

/// The scene's materials: name, base (glTF) or diffuse colour, and the base colour or diffuse
/// texture, embedded or read from beside the file; what cannot be read is a warning. Empty when
/// the file has only assimp's default material without a texture (no colour of its own).
void read_materials(const std::string& path, const aiScene& scene, PolygonSoup& soup) {
  bool any_own = false;
  for (unsigned i = 0; i < scene.mNumMaterials; ++i) {
    const aiMaterial& am = *scene.mMaterials[i];
    SurfaceMaterial m;
    aiString name;
    m.name = am.Get(AI_MATKEY_NAME, name) == AI_SUCCESS ? std::string(name.C_Str())
                                                        : "material" + std::to_string(i);
    aiColor4D c;
    if (am.Get(AI_MATKEY_BASE_COLOR, c) == AI_SUCCESS ||
        am.Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS)
      m.diffuse = {std::clamp<double>(c.r, 0, 1), std::clamp<double>(c.g, 0, 1),
                   std::clamp<double>(c.b, 0, 1)};
    aiString tex;
    if (am.GetTexture(aiTextureType_BASE_COLOR, 0, &tex) == AI_SUCCESS ||
        am.GetTexture(aiTextureType_DIFFUSE, 0, &tex) == AI_SUCCESS) {
      m.texture_name = tex.C_Str();
      try {
        if (const aiTexture* t = scene.GetEmbeddedTexture(tex.C_Str())) {
          m.texture_name = "embedded texture " + m.texture_name;
          m.texture = embedded_image(path + ": " + m.texture_name, *t);
        } else {
          m.texture = read_image(
              (std::filesystem::path(path).parent_path() / std::filesystem::path(m.texture_name))
                  .string());
        }
      } catch (const InputError& e) {
        soup.warnings.push_back("texture of material '" + m.name + "' cannot be read: " + e.what() +
                                "; the kit is made without it");
      }
    }
    any_own |= m.name != AI_DEFAULT_MATERIAL_NAME || !m.texture_name.empty();
    soup.materials.push_back(std::move(m));
  }
  if (!any_own) soup.materials.clear();
}

}  // namespace

bool assimp_supports_extension(const std::string& ext) {
  Assimp::Importer importer;
  return importer.IsExtensionSupported(ext);
}

PolygonSoup read_with_assimp(const std::string& path) {
  Assimp::Importer importer;
  // Points and lines are of no use to a surface; drop them at import.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_PreTransformVertices | aiProcess_SortByPType |
                                  aiProcess_ValidateDataStructure);
  if (!scene) {
    std::string msg = importer.GetErrorString();
    if (msg.empty()) msg = "assimp could not read the file";
    fail(path, msg);
  }
  PolygonSoup soup;
  read_materials(path, *scene, soup);
  std::vector<int> poly;
  bool any_uv = false, any_colour = false;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    if (!(mesh->mPrimitiveTypes & (aiPrimitiveType_TRIANGLE | aiPrimitiveType_POLYGON))) continue;
    const int base = static_cast<int>(soup.points.size());
    // Colour: texture coordinates of channel 0 and vertex colours of set 0, where it has them.
    const bool uv = mesh->HasTextureCoords(0), colour = mesh->HasVertexColors(0);
    const int uv_base = static_cast<int>(soup.uvs.size());
    for (unsigned i = 0; i < mesh->mNumVertices; ++i) {
      if (uv) soup.uvs.push_back({mesh->mTextureCoords[0][i].x, mesh->mTextureCoords[0][i].y});
      const aiColor4D c = colour ? mesh->mColors[0][i] : aiColor4D(1, 1, 1, 1);
      soup.point_colour.push_back(
          {std::clamp(c.r, 0.0f, 1.0f), std::clamp(c.g, 0.0f, 1.0f), std::clamp(c.b, 0.0f, 1.0f)});
    }
    any_uv |= uv, any_colour |= colour;
    const int material =
        mesh->mMaterialIndex < soup.materials.size() ? static_cast<int>(mesh->mMaterialIndex) : -1;
    for (unsigned i = 0; i < mesh->mNumVertices; ++i) {
      const aiVector3D& v = mesh->mVertices[i];
      Vec3 p{v.x, v.y, v.z};
      if (!is_finite(p))
        fail(path,
             "mesh " + std::to_string(m) + " vertex " + std::to_string(i) + " is NaN or infinite");
      soup.points.push_back(p);
    }
    std::string gname =
        mesh->mName.length > 0 ? std::string(mesh->mName.C_Str()) : "mesh" + std::to_string(m);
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
        soup.corner_uv.push_back(uv ? uv_base + static_cast<int>(face.mIndices[k]) : -1);
      }
      soup.add_polygon(poly.data(), poly.size());
      soup.polygon_group.push_back(group);
      soup.polygon_material.push_back(material);
    }
  }
  if (!any_colour) soup.point_colour.clear();
  if (!any_uv) soup.uvs.clear(), soup.corner_uv.clear();
  if (soup.materials.empty()) soup.polygon_material.clear();
  return soup;
}

}  // namespace qc::io_detail
