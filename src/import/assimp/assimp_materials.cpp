// Materials and images of an Assimp scene: base colour factor and texture, double-sidedness;
// embedded textures (compressed or raw BGRA) and files found next to the model.
#include <assimp/material.h>
#include <assimp/scene.h>

#include <algorithm>
#include <fstream>
#include <optional>
#include <unordered_map>
#include <string>
#include <vector>

#include "assimp_importer.hpp"
#include "image_decode.hpp"

namespace sinew::assimp_detail {
namespace {

std::optional<std::vector<unsigned char>> read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  return std::vector<unsigned char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The texture file a material names: as given when absolute and present, else relative to the
// model file, else its file name next to the model (FBX often keeps the author's absolute path).
std::optional<std::filesystem::path> resolve_texture(const std::filesystem::path& model, std::string name) {
  std::replace(name.begin(), name.end(), '\\', '/');
  const std::filesystem::path p(name);
  const std::filesystem::path dir = model.parent_path();
  std::error_code ec;
  for (const std::filesystem::path& candidate : {p.is_absolute() ? p : dir / p, dir / p.filename()}) {
    if (std::filesystem::is_regular_file(candidate, ec)) return candidate;
  }
  return std::nullopt;
}

// Decodes an embedded texture: compressed bytes (mHeight == 0) or raw ARGB8888 texels.
Result<DecodedImage> decode_embedded(const aiTexture& tex) {
  if (tex.pcData == nullptr) return Error{"no data"};
  if (tex.mHeight == 0) return decode_image(reinterpret_cast<const unsigned char*>(tex.pcData), tex.mWidth);
  DecodedImage image;
  image.width = static_cast<int>(tex.mWidth);
  image.height = static_cast<int>(tex.mHeight);
  const std::size_t texels = static_cast<std::size_t>(tex.mWidth) * tex.mHeight;
  image.rgba8.reserve(4 * texels);
  for (std::size_t i = 0; i < texels; ++i) {
    const aiTexel& t = tex.pcData[i];
    image.rgba8.insert(image.rgba8.end(), {t.r, t.g, t.b, t.a});
  }
  return image;
}

}  // namespace

void import_materials(const aiScene& scene, const std::filesystem::path& file, Asset& asset) {
  const std::string path = file.string();
  std::unordered_map<std::string, int> image_of_key;  // resolved file or embedded key -> image
  for (unsigned i = 0; i < scene.mNumMaterials; ++i) {
    const aiMaterial& am = *scene.mMaterials[i];
    Material m;
    aiString name;
    if (am.Get(AI_MATKEY_NAME, name) == AI_SUCCESS) m.name = name.C_Str();
    const std::string where = path + ": material " + quoted(name);
    aiColor4D color;
    if (am.Get(AI_MATKEY_BASE_COLOR, color) == AI_SUCCESS || am.Get(AI_MATKEY_COLOR_DIFFUSE, color) == AI_SUCCESS) {
      m.base_color_factor = {color.r, color.g, color.b, color.a};
    }
    int two_sided = 0;
    if (am.Get(AI_MATKEY_TWOSIDED, two_sided) == AI_SUCCESS) m.double_sided = two_sided != 0;
    aiString tex_path;
    if (am.GetTexture(aiTextureType_BASE_COLOR, 0, &tex_path) != AI_SUCCESS &&
        am.GetTexture(aiTextureType_DIFFUSE, 0, &tex_path) != AI_SUCCESS) {
      asset.materials.push_back(std::move(m));
      continue;
    }
    const std::string tex = tex_path.C_Str();
    const aiTexture* embedded = scene.GetEmbeddedTexture(tex_path.C_Str());  // "*N" or a file name
    std::optional<std::filesystem::path> resolved;
    if (embedded == nullptr) resolved = resolve_texture(file, tex);
    const std::string key = embedded != nullptr ? "*embedded*" + tex : resolved ? resolved->string() : "*missing*" + tex;
    auto found = image_of_key.find(key);
    if (found != image_of_key.end()) {
      m.base_color_texture = found->second;
      asset.materials.push_back(std::move(m));
      continue;
    }
    Image image;
    image.name = tex;
    std::optional<Result<DecodedImage>> decoded;
    if (embedded != nullptr) {
      decoded = decode_embedded(*embedded);
    } else if (!resolved) {
      asset.warnings.push_back(where + ": texture file '" + tex + "' not found; drawn with the fallback texture");
    } else if (auto bytes = read_file(*resolved)) {
      decoded = decode_image(bytes->data(), bytes->size());
    } else {
      asset.warnings.push_back(where + ": cannot read texture file '" + resolved->string() + "'; drawn with the fallback texture");
    }
    if (decoded && decoded->ok()) {
      image.width = (*decoded)->width;
      image.height = (*decoded)->height;
      image.rgba8 = std::move((*decoded)->rgba8);
    } else if (decoded) {
      asset.warnings.push_back(where + ": cannot decode texture '" + tex + "' (" + decoded->error().message +
                               "); drawn with the fallback texture");
    }
    m.base_color_texture = static_cast<int>(asset.images.size());
    image_of_key.emplace(key, m.base_color_texture);
    asset.images.push_back(std::move(image));
    asset.materials.push_back(std::move(m));
  }
}

}  // namespace sinew::assimp_detail
