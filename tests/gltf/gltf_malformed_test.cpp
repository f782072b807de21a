// loadGltf() refuses malformed models with the file and the element named on one line: one
// variant of the valid quad per validation rule (each breaks one field), as .gltf and as .glb,
// and files that are not glTF at all.
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gltf/gltf_loader.h"
#include "support/gltf_builders.h"
#include "util/error.h"

namespace phong::test {
namespace {

struct BadCase {
  const char* name;
  std::function<void(Asset&)> mutate;
  std::string fragment;
};

const std::uint64_t kHuge = std::numeric_limits<std::uint64_t>::max() - 3;

// clang-format off: a table laid out by hand (clang-format 14 and 19 break its lambdas apart
// differently, and the tree must hold under both)
const BadCase kBadCases[] = {
    {"AccessorPastView", [](Asset& a) { a.doc["accessors"][0]["count"] = 5; },
     "accessors[0]: range 0..60 exceeds bufferView 0 (length 48)"},
    {"AccessorOffsetOverflow", [](Asset& a) { a.doc["accessors"][0]["byteOffset"] = kHuge; },
     "accessors[0]: range 18446744073709551612..(beyond 2^64) exceeds bufferView 0"},
    {"AccessorCountAbsurd",
     [](Asset& a) {
       a.doc["accessors"][0].erase("bufferView");
       a.doc["accessors"][0]["count"] = 60000000;
     },
     "accessors[0]: count 60000000 exceeds the limit of 50000000"},
    {"AccessorViewOutOfRange", [](Asset& a) { a.doc["accessors"][1]["bufferView"] = 9; },
     "accessors[1]: bufferView 9 out of range (5 bufferViews)"},
    {"AccessorStrideTooSmall", [](Asset& a) { a.doc["bufferViews"][0]["byteStride"] = 8; },
     "accessors[0]: byteStride 8 of bufferView 0 does not fit elements of 12 bytes"},
    {"ViewStrideNotMultipleOf4", [](Asset& a) { a.doc["bufferViews"][0]["byteStride"] = 14; },
     "byteStride"},
    {"ViewStrideTooLarge", [](Asset& a) { a.doc["bufferViews"][0]["byteStride"] = 256; },
     "byteStride"},
    {"ViewPastBuffer", [](Asset& a) { a.doc["bufferViews"][1]["byteLength"] = 100000; },
     "bufferViews[1]: range 48..100048 exceeds buffer 0"},
    {"ViewOffsetOverflow", [](Asset& a) { a.doc["bufferViews"][1]["byteOffset"] = kHuge; },
     "bufferViews[1]: range 18446744073709551612..(beyond 2^64) exceeds buffer 0"},
    {"ViewBufferOutOfRange", [](Asset& a) { a.doc["bufferViews"][1]["buffer"] = 3; },
     "bufferViews[1]: buffer 3 out of range (1 buffers)"},
    {"PositionAccessorOutOfRange", [](Asset& a) { a.primitive()["attributes"]["POSITION"] = 42; },
     "meshes[0].primitives[0]: POSITION accessor 42 out of range (4 accessors)"},
    {"IndicesAccessorNegative", [](Asset& a) { a.primitive()["indices"] = -5; },
     "meshes[0].primitives[0].indices: must be an index (an integer >= 0), not -5"},
    {"IndicesAccessorOutOfRange", [](Asset& a) { a.primitive()["indices"] = 42; },
     "meshes[0].primitives[0]: indices accessor 42 out of range (4 accessors)"},
    {"MaterialOutOfRange", [](Asset& a) { a.primitive()["material"] = 3; },
     "meshes[0].primitives[0]: material 3 out of range (1 materials)"},
    {"NodeMeshOutOfRange", [](Asset& a) { a.doc["nodes"][0]["mesh"] = 5; },
     "nodes[0]: mesh 5 out of range (1 meshes)"},
    {"NodeChildOutOfRange", [](Asset& a) { a.doc["nodes"][0]["children"] = {7}; },
     "nodes[0]: child 7 out of range (1 nodes)"},
    {"TextureIndexOutOfRange",
     [](Asset& a) {
       a.doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["index"] = 4;
     },
     "materials[0]: baseColorTexture index 4 out of range (1 textures)"},
    {"ImageOutOfRange", [](Asset& a) { a.doc["textures"][0]["source"] = 2; },
     "textures[0]: source 2 out of range (1 images)"},
    {"SamplerOutOfRange", [](Asset& a) { a.doc["textures"][0]["sampler"] = 2; },
     "textures[0]: sampler 2 out of range (1 samplers)"},
    {"SamplerEnumInvalid", [](Asset& a) { a.doc["samplers"][0]["wrapS"] = 1234; },
     "samplers[0]: invalid wrapS 1234"},
    {"SceneOutOfRange", [](Asset& a) { a.doc["scene"] = 3; }, "scene 3 out of range (1 scenes)"},
    {"SceneNodeOutOfRange", [](Asset& a) { a.doc["scenes"][0]["nodes"] = {4}; },
     "scenes[0]: node 4 out of range (1 nodes)"},
    {"SceneNodeNotARoot",
     [](Asset& a) {
       a.doc["nodes"] = {{{"mesh", 0}, {"children", {1}}}, {{"mesh", 0}}};
       a.doc["scenes"][0]["nodes"] = {0, 1};
     },
     "scenes[0]: node 1 is not a root (child of node 0)"},
    {"ImageViewOutOfRange", [](Asset& a) { a.doc["images"][0]["bufferView"] = 9; },
     "bufferView"},  // tinygltf's own words
    {"ImageViewPastBuffer", [](Asset& a) { a.doc["bufferViews"][4]["byteOffset"] = 1u << 20; },
     "images[0]: bufferView 4 (range 1048576.."},
    {"ImageNotAnImage", [](Asset& a) { a.doc["images"][0]["bufferView"] = 0; },
     "images[0]: not a readable image"},
    {"ImageTooLarge",
     [](Asset& a) {
       // IHDR width, big-endian, at byte 16 of the PNG (stb skips the CRC): 20000 px.
       a.poke<std::uint32_t>(4, 16, 0x204E0000u);
     },
     "images[0]: image size 20000x2 is outside 1..16384"},
    {"ImageOverThePixelBudget",
     [](Asset& a) {
       // A small PNG whose header declares 16384 × 16384 (1 GiB decoded): refused from the
       // header, before a pixel is decoded.
       a.poke<std::uint32_t>(4, 16, 0x00400000u);
       a.poke<std::uint32_t>(4, 20, 0x00400000u);
     },
     "images[0]: declares 16384x16384 pixels; a texture may have at most 64 Mpx"},
    {"ImageFileMissing",
     [](Asset& a) {
       a.doc["images"][0] = {{"uri", "missing.png"}};
     },
     "images[0]: no image data (uri 'missing.png' not found)"},
    {"BufferFileMissing",
     [](Asset& a) {
       a.doc["buffers"][0] = {{"uri", "missing.bin"}, {"byteLength", 4}};
     },
     "missing.bin"},
    {"PositionWrongType", [](Asset& a) { a.doc["accessors"][0]["type"] = "VEC2"; },
     "meshes[0].primitives[0]: POSITION accessor 0 is VEC2 of float, expected VEC3 of float"},
    {"PositionWrongComponent", [](Asset& a) { a.doc["accessors"][0]["componentType"] = kU16; },
     "POSITION accessor 0 is VEC3 of unsigned short, expected VEC3 of float"},
    {"NormalNormalizedShort",
     [](Asset& a) {
       a.doc["accessors"][1]["componentType"] = 5122;
       a.doc["accessors"][1]["normalized"] = true;
     },
     "NORMAL accessor 1 is VEC3 of normalized short, expected VEC3 of float"},
    {"TexcoordIntegerNotNormalized",
     [](Asset& a) { a.doc["accessors"][2]["componentType"] = kU16; },
     "TEXCOORD_0 accessor 2 is VEC2 of unsigned short, expected VEC2 of float or normalized"},
    {"IndicesSigned", [](Asset& a) { a.doc["accessors"][3]["componentType"] = 5122; },
     "indices accessor 3 is SCALAR of short, expected SCALAR of unsigned byte, short or int"},
    {"IndicesNormalized", [](Asset& a) { a.doc["accessors"][3]["normalized"] = true; },
     "indices accessor 3 is SCALAR of normalized unsigned short"},
    {"IndicesVector",
     [](Asset& a) {
       a.doc["accessors"][3]["type"] = "VEC2";
       a.doc["accessors"][3]["count"] = 3;
     },
     "indices accessor 3 is VEC2"},
    {"NormalizedFloat", [](Asset& a) { a.doc["accessors"][0]["normalized"] = true; },
     "accessors[0]: normalized float is not allowed"},
    {"AttributeCountsDiffer", [](Asset& a) { a.doc["accessors"][1]["count"] = 3; },
     "meshes[0].primitives[0]: NORMAL count 3 differs from POSITION count 4"},
    {"IndexValueOutOfRange", [](Asset& a) { a.poke<std::uint16_t>(3, 10, 9); },
     "meshes[0].primitives[0]: index 9 (at 5) is out of range (4 vertices)"},
    {"TrianglesNotMultipleOf3", [](Asset& a) { a.doc["accessors"][3]["count"] = 5; },
     "meshes[0].primitives[0]: TRIANGLES with 5 vertices, not a multiple of 3"},
    {"InvalidMode", [](Asset& a) { a.primitive()["mode"] = 9; },
     "meshes[0].primitives[0]: invalid mode 9"},
    {"NoPosition", [](Asset& a) { a.primitive()["attributes"].erase("POSITION"); },
     "meshes[0].primitives[0]: has no POSITION attribute"},
    {"OnlyPoints", [](Asset& a) { a.primitive()["mode"] = 0; }, "no triangle primitives"},
    {"NodeCycle",
     [](Asset& a) {
       a.doc["nodes"] = {{{"mesh", 0}, {"children", {1}}}, {{"children", {0}}}};
     },
     "is part of a cycle in the node hierarchy"},
    {"NodeOwnChild", [](Asset& a) { a.doc["nodes"][0]["children"] = {0}; },
     "nodes[0]: is its own child"},
    {"NodeTwoParents",
     [](Asset& a) {
       a.doc["nodes"] = {{{"children", {2}}}, {{"children", {2}}}, {{"mesh", 0}}};
       a.doc["scenes"][0]["nodes"] = {0, 1};
     },
     "nodes[2]: has two parents (nodes 0 and 1)"},
    {"NodeMatrixShort", [](Asset& a) { a.doc["nodes"][0]["matrix"] = std::vector<int>(15, 1); },
     "nodes[0]: matrix has 15 numbers, expected 16"},
    {"NodeTransformOverflows",
     [](Asset& a) {
       a.doc["nodes"][0]["scale"] = {1e300, 1, 1};
     },
     "meshes[0].primitives[0]: node transform makes positions non-finite"},
    {"PositionNaN", [](Asset& a) { a.poke(0, 16, std::nanf("")); },
     "accessors[0]: value 4 is not finite"},
    {"PositionInfinite", [](Asset& a) { a.poke(0, 44, HUGE_VALF); },
     "accessors[0]: value 11 is not finite"},
    {"TooManyVerticesInstanced",
     [](Asset& a) {
       a.doc["accessors"][0].erase("bufferView");
       a.doc["accessors"][0]["count"] = 30000000;
       a.primitive() = {{"attributes", {{"POSITION", 0}}}};
       a.doc["nodes"] = {{{"mesh", 0}}, {{"mesh", 0}}};
       a.doc["scenes"][0]["nodes"] = {0, 1};
     },
     "the scene needs more than 50000000 vertices"},
    {"SparseIndexOutOfRange",
     [](Asset& a) {
       const std::uint8_t target = 9;
       const float value[] = {1, 1, 1};
       a.doc["accessors"][0]["sparse"] = {
           {"count", 1},
           {"indices", {{"bufferView", a.addView(&target, 1)}, {"componentType", kU8}}},
           {"values", {{"bufferView", a.addView(value, 12)}}}};
     },
     "accessors[0].sparse: index 9 (at 0) is out of range or not increasing"},
    {"SparseValuesPastView",
     [](Asset& a) {
       const std::uint8_t targets[] = {0, 1};
       const float value[] = {1, 1, 1};
       a.doc["accessors"][0]["sparse"] = {
           {"count", 2},
           {"indices", {{"bufferView", a.addView(targets, 2)}, {"componentType", kU8}}},
           {"values", {{"bufferView", a.addView(value, 12)}}}};
     },
     "accessors[0].sparse.values: range 0..24 exceeds bufferView 6 (length 12)"},
    {"SkinJointOutOfRange",
     [](Asset& a) {
       a.doc["skins"] = {{{"joints", {5}}}};
     },
     "skins[0]: joint 5 out of range (1 nodes)"},
    {"SkinInverseBindMatricesNotMat4",
     [](Asset& a) {
       a.doc["skins"] = {{{"joints", {0}}, {"inverseBindMatrices", 0}}};
     },
     "skins[0]: inverseBindMatrices accessor 0 is VEC3 of float, expected MAT4 of float"},
    {"RequiresDraco",
     [](Asset& a) { a.doc["extensionsRequired"] = {"KHR_draco_mesh_compression"}; },
     "requires unsupported extension KHR_draco_mesh_compression"},
    {"RequiresBasisu", [](Asset& a) { a.doc["extensionsRequired"] = {"KHR_texture_basisu"}; },
     "requires unsupported extension KHR_texture_basisu"},
    {"RequiresMeshopt", [](Asset& a) { a.doc["extensionsRequired"] = {"EXT_meshopt_compression"}; },
     "requires unsupported extension EXT_meshopt_compression"},
    {"BufferUriParent",
     [](Asset& a) {
       a.doc["buffers"].push_back({{"uri", "../secret.bin"}, {"byteLength", 4}});
     },
     "buffers[1]: uri '../secret.bin' leaves the model's folder"},
    {"BufferUriPercentEncodedParent",
     [](Asset& a) {
       a.doc["buffers"].push_back({{"uri", "sub/%2E%2E/%2e%2e/x.bin"}, {"byteLength", 4}});
     },
     "buffers[1]: uri 'sub/%2E%2E/%2e%2e/x.bin' leaves the model's folder"},
    {"ImageUriAbsolute",
     [](Asset& a) {
       a.doc["images"][0] = {{"uri", "/etc/passwd"}};
     },
     "images[0]: uri '/etc/passwd' is an absolute path"},
    {"ImageUriScheme",
     [](Asset& a) {
       a.doc["images"][0] = {{"uri", "file:///etc/passwd"}};
     },
     "images[0]: uri 'file:///etc/passwd' is not a relative file path"},
    {"DataUriUnknownKind",
     [](Asset& a) {
       a.doc["images"][0] = {{"uri", "data:/../../../etc/passwd"}};
     },
     "images[0]: uri 'data:/../../../etc/passwd' is a data URI of a kind tinygltf does not decode"},
    {"ImageDataUriEmpty",
     [](Asset& a) {
       a.doc["images"][0] = {{"uri", "data:image/png;base64,"}};
     },
     "Failed to decode 'uri' for image[0]"},  // tinygltf's own words
    {"VersionOne", [](Asset& a) { a.doc["asset"]["version"] = "1.0"; },
     "glTF version '1.0' is not supported (2.x only)"},
    {"TinygltfParseError", [](Asset& a) { a.doc["accessors"][0].erase("componentType"); },
     "componentType"},
    // tinygltf 2.7 converts JSON values recursively: 30 000 levels overflowed the stack.
    {"JsonNestedTooDeep", [](Asset& a) { a.doc["extras"] = a.rawJson(nestedArrays(30000)); },
     "JSON nested deeper than 64 levels"},
    // The document, "nodes", nodes[0], then 62 arrays: 65 levels.
    {"JsonNestedOneLevelTooDeep",
     [](Asset& a) { a.doc["nodes"][0]["extras"] = a.rawJson(nestedArrays(62)); },
     "JSON nested deeper than 64 levels"},
    // Accessors without a bufferView cost a few bytes each, however many vertices they claim; the
    // draw budget counts only the 4 the indices use, but each would be read in full (600 MB).
    {"AccessorsReadBeyondBudget",
     [](Asset& a) {
       for (int k = 0; k < 4; ++k) {
         a.doc["accessors"].push_back(
             {{"componentType", kFloat}, {"count", 50000000}, {"type", "VEC3"}});
         a.doc["meshes"][0]["primitives"][k] = {{"attributes", {{"POSITION", 4 + k}}},
                                                {"indices", 3}};
       }
     },
     "the accessors the scene reads decode to 2289 MiB, more than the limit of 1024 MiB"},
    {"SparseAttributesReadBeyondBudget",
     [](Asset& a) {
       const std::uint8_t target = 0;
       const int indices = a.addView(&target, 1);
       for (int k = 0; k < 3; ++k) {
         a.doc["accessors"][k].erase("bufferView");
         a.doc["accessors"][k]["count"] = 50000000;
         a.doc["accessors"][k]["sparse"] = {
             {"count", 1},
             {"indices", {{"bufferView", indices}, {"componentType", kU8}}},
             {"values", {{"bufferView", k}}}};
       }
     },
     "the accessors the scene reads decode to 1526 MiB"},
    // The document's shape, before tinygltf parses it (its own words name no element, and it reads
    // an optional member of the wrong type as absent).
    {"RequiredMemberMissing", [](Asset& a) { a.doc["accessors"][2].erase("componentType"); },
     "accessors[2]: componentType is missing (required)"},
    {"OptionalMemberOfTheWrongType", [](Asset& a) { a.doc["accessors"][0]["bufferView"] = "0"; },
     "accessors[0].bufferView: must be an index (an integer >= 0), not \"0\""},
    {"IntegerWrittenAsAFraction", [](Asset& a) { a.doc["bufferViews"][0]["byteOffset"] = 1.5; },
     "bufferViews[0].byteOffset: must be an integer >= 0, not 1.5"},
    {"IntegerBeyondAnyBuffer", [](Asset& a) { a.doc["bufferViews"][0]["byteLength"] = 1e300; },
     "bufferViews[0].byteLength: must be an integer >= 0, not 1e+300"},
    {"ElementNotAnObject", [](Asset& a) { a.doc["textures"] = {5}; },
     "textures[0]: must be an object, not 5"},
    {"ArrayNotAnArray",
     [](Asset& a) {
       a.doc["nodes"] = {{"mesh", 0}};
     },
     "nodes: must be an array of objects, not an object"},
    {"AttributeNotAnIndex", [](Asset& a) { a.primitive()["attributes"]["NORMAL"] = nullptr; },
     "meshes[0].primitives[0].attributes.NORMAL: must be an index (an integer >= 0), not null"},
    {"PrimitiveWithoutAttributes", [](Asset& a) { a.primitive().erase("attributes"); },
     "meshes[0].primitives[0]: attributes is missing (required)"},
    {"BaseColourOfTwoNumbers",
     [](Asset& a) {
       a.doc["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"] = {1, 1};
     },
     "materials[0].pbrMetallicRoughness.baseColorFactor: must be 4 numbers, not 2"},
    {"PerspectiveCameraWithoutFov",
     [](Asset& a) {
       a.doc["cameras"] = {{{"type", "perspective"}, {"perspective", {{"znear", 0.1}}}}};
     },
     "cameras[0].perspective: yfov is missing (required)"},  // tinygltf: "in OrthographicCamera"
    {"CameraWithoutItsTypesObject",
     [](Asset& a) {
       a.doc["cameras"] = {{{"type", "orthographic"}}};
     },
     "cameras[0]: orthographic is missing (required by its type)"},
    {"SkinWithoutJoints", [](Asset& a) { a.doc["skins"] = {nlohmann::json::object()}; },
     "skins[0]: joints is missing (required)"},  // tinygltf: "could not parse the file"
    {"ChannelWithoutSampler",
     [](Asset& a) {
       a.doc["animations"] = {{{"channels", {{{"target", {{"path", "rotation"}}}}}},
                               {"samplers", nlohmann::json::array()}}};
     },
     "animations[0].channels[0]: sampler is missing (required)"},
    {"IndicesNotStored", [](Asset& a) { a.doc["accessors"][3].erase("bufferView"); },
     "meshes[0].primitives[0]: indices accessors[3] has no bufferView"},
    {"InverseBindMatricesReadBeyondBudget",
     [](Asset& a) {
       a.doc["accessors"].push_back(
           {{"componentType", kFloat}, {"count", 20000000}, {"type", "MAT4"}});
       a.doc["skins"] = {{{"joints", {0}}, {"inverseBindMatrices", 4}}};
       a.doc["nodes"][0]["skin"] = 0;
     },
     "the accessors the scene reads decode to 1221 MiB"},
};
// clang-format on

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

class GltfMalformed : public ::testing::TestWithParam<BadCase> {};

TEST_P(GltfMalformed, IsRefusedWithElementAndFile) {
  TempDir dir;
  Asset asset = makeQuad();
  GetParam().mutate(asset);
  for (const bool binary : {false, true}) {
    std::string path;
    if (binary) {
      if (!asset.doc["buffers"][0].value("uri", "").empty()) continue;  // external buffer cases
      path = dir.file("model.glb");
      writeBytes(path, glbBytes(asset));
    } else {
      path = writeGltf(dir, asset);
    }
    try {
      loadGltf(path);
      ADD_FAILURE() << path << " loaded";
    } catch (const Error& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_NE(e.message().find(GetParam().fragment), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, GltfMalformed, ::testing::ValuesIn(kBadCases),
                         [](const auto& info) { return std::string(info.param.name); });

void expectRefused(const std::string& path, const std::string& fragment) {
  try {
    loadGltf(path);
    ADD_FAILURE() << path << " loaded";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(e.message().find(fragment), std::string::npos) << e.what();
  }
}

TEST(GltfLoader, MalformedFiles) {
  TempDir dir;
  const struct {
    const char* name;
    std::vector<std::uint8_t> bytes;
    const char* fragment;
  } cases[] = {
      {"empty.gltf", {}, "not valid JSON"},
      {"syntax.gltf", {'{', '"', 'a', '"', ':'}, "not valid JSON (parse error"},
      {"array.gltf", {'[', ']'}, "not a glTF document"},
      {"text.glb", {'{', '}'}, "not a binary glTF (no 'glTF' magic)"},
      {"short.glb", {'g', 'l', 'T', 'F', 2, 0, 0, 0}, "GLB: shorter than a header"},
      {"version1.glb", glbBytes(makeQuad(), 1), "GLB: version 1, expected 2"},
      // tinygltf 2.7 alone would copy 8 bytes from past the end of the file here.
      {"overrun.glb", glbBytes(makeQuad(), 2, 8), "GLB: BIN chunk of"},
  };
  for (const auto& c : cases) {
    writeBytes(dir.file(c.name), c.bytes);
    expectRefused(dir.file(c.name), c.fragment);
  }
  expectRefused(dir.file("absent.gltf"), "not found");
}

}  // namespace
}  // namespace phong::test
