#include "hostile_generate.hpp"

#include <sys/stat.h>

#include <fstream>
#include <iterator>
#include <stdexcept>
#include <utility>

namespace sinew::test {
namespace {

namespace fs = std::filesystem;

std::string repeat(const std::string& text, std::size_t times) {
  std::string out;
  out.reserve(text.size() * times);
  for (std::size_t i = 0; i < times; ++i) out += text;
  return out;
}

void write(const fs::path& file, const std::string& bytes) {
  std::ofstream out(file, std::ios::binary);
  out << bytes;
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  return {std::istreambuf_iterator<char>(in), {}};
}

const std::string kTriangle =
    R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],)"
    R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}],)"
    R"("bufferViews":[{"buffer":0,"byteLength":36}],)"
    R"("buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}])";

// glTF whose node 0 carries `extras` nested `depth` arrays deep.
std::string gltf_deep_extras(std::size_t depth) {
  return R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0,"extras":)" +
         repeat("[", depth) + repeat("]", depth) + "}]," + kTriangle + "}";
}

// glTF with a chain of `count` nodes, each the child of the one before.
std::string gltf_node_chain(std::size_t count) {
  std::string nodes;
  for (std::size_t i = 0; i < count; ++i) {
    if (i != 0) nodes += ",";
    nodes += i + 1 < count ? R"({"children":[)" + std::to_string(i + 1) + "]}" : R"({"mesh":0})";
  }
  return R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[)" + nodes + "]," + kTriangle + "}";
}

std::string bvh_nested_joints(std::size_t depth) {
  std::string text = "HIERARCHY\nROOT j0\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n";
  for (std::size_t i = 1; i < depth; ++i) {
    text += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 1 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n";
  }
  text += "End Site\n{\nOFFSET 0 1 0\n}\n" + repeat("}\n", depth);
  text += "MOTION\nFrames: 1\nFrame Time: 0.1\n" + repeat("0 0 0 ", depth) + "\n";
  return text;
}

std::string collada_nested_nodes(std::size_t depth) {
  std::string nodes;
  for (std::size_t i = 0; i < depth; ++i) nodes += R"(<node id="n)" + std::to_string(i) + R"(" sid="n)" + std::to_string(i) + R"(" type="JOINT">)";
  nodes += repeat("</node>", depth);
  return R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
<asset><up_axis>Y_UP</up_axis></asset>
<library_visual_scenes><visual_scene id="scene">)" + nodes + R"(</visual_scene></library_visual_scenes>
<scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";
}

std::string robot_path() { return std::string(SINEW_ASSETS_DIR) + "/RobotExpressive/RobotExpressive.glb"; }

// A graph on the robot with `count` float parameters, one of which drives a transition.
std::string graph_many_parameters(std::size_t count) {
  std::string params;
  for (std::size_t i = 0; i < count; ++i) {
    if (i != 0) params += ",";
    params += R"({"name":"p)" + std::to_string(i) + R"(","type":"float","default":0})";
  }
  return R"({"format":"sinew-graph","version":1,"asset":")" + robot_path() + R"(","parameters":[)" + params +
         R"(],"root":{"machine":"m"},"machines":[{"name":"m","initial":"idle","states":[{"name":"idle","clip":"Idle"},{"name":"walk","clip":"Walking"}],)"
         R"("transitions":[{"from":"idle","to":"walk","when":"p)" + std::to_string(count - 1) + R"( > 1 || state_time > 0.2","duration":0.1}]}]})";
}

}  // namespace

std::vector<GeneratedEntry> generate_hostile_entries(const fs::path& dir) {
  std::vector<GeneratedEntry> entries;
  auto add = [&](const std::string& kind, const std::string& name, const std::string& bytes, const std::string& expected) {
    write(dir / name, bytes);
    entries.push_back({kind, dir / name, expected});
  };
  add("gltf", "extras_nested_100000.gltf", gltf_deep_extras(100'000), "nests deeper than");
  add("gltf", "node_chain_150000.gltf", gltf_node_chain(150'000), "1024");
  add("gltf", "node_chain_1000.gltf", gltf_node_chain(1'000), "OK");
  add("bvh", "joints_nested_100000.bvh", bvh_nested_joints(100'000), "1024");
  add("bvh", "joints_nested_200.bvh", bvh_nested_joints(200), "OK");
  add("collada", "nodes_nested_50000.dae", collada_nested_nodes(50'000), "1024");
  add("graph", "nested_arrays_100000.json",
      R"({"format":"sinew-graph","version":1,"parameters":)" + repeat("[", 100'000) + repeat("]", 100'000) + "}",
      "nests deeper than");
  add("graph", "parameters_50000.json", graph_many_parameters(50'000), "OK");
  add("script", "nested_objects_100000.json", R"({"events":[{"t":1,"set":)" + repeat(R"({"a":)", 100'000) + "1" +
      repeat("}", 100'000) + "}]}", "nests deeper than");

  // FBX derived from an asset: cut short, and a joint name made invalid UTF-8 (same length).
  const std::string fbx = read(std::string(SINEW_ASSETS_DIR) + "/AssimpAnimationWithSkeleton/animation_with_skeleton.fbx");
  add("fbx", "truncated_65536.fbx", fbx.substr(0, 65'536), "truncated_65536.fbx");
  std::string patched = fbx;
  for (const char* name : {"Bone", "bone", "Armature", "Joint", "joint", "Hips"}) {
    for (std::size_t at = patched.find(name); at != std::string::npos; at = patched.find(name, at + 1)) {
      patched[at + 1] = '\xff';
    }
  }
  add("fbx", "joint_names_not_utf8.fbx", patched, "OK");
  // fuzz_fbx: 11 bytes changed (offset, new value) make Assimp's post-processing free the
  // scene twice (AddressSanitizer: double-free in aiScene::~aiScene from ApplyPostProcessing).
  std::string double_free = fbx;
  const std::pair<std::size_t, char> bytes[] = {{68119, 0115}, {70263, 027},  {73357, 060},  {73358, 065},
                                                {74692, 061},  {91601, 062},  {102588, 040}, {131650, 060},
                                                {131651, 062}, {146919, 040}, {148648, 061}};
  for (const auto& [offset, value] : bytes) double_free.at(offset) = value;
  add("fbx", "fuzz_double_free_62508fa5.fbx", double_free, "fuzz_double_free_62508fa5.fbx");

  // Issue 25, class 3: paths that are not regular files, where open() would block (a FIFO) or
  // read forever (a device), named for what they are before anything opens them.
  auto special = [&](const std::string& kind, const std::string& name, const std::string& expected, auto make) {
    std::error_code ec;
    fs::remove(dir / name, ec);
    make(dir / name);
    entries.push_back({kind, dir / name, expected});
  };
  const auto fifo = [](const fs::path& p) {
    if (::mkfifo(p.c_str(), 0600) != 0) throw std::runtime_error("mkfifo " + p.string());
  };
  const auto to_dev_zero = [](const fs::path& p) { fs::create_symlink("/dev/zero", p); };
  for (const char* name : {"fifo.sinew", "fifo.glb", "fifo.gltf", "fifo.fbx", "fifo.bvh"}) {
    special("special", name, "is a FIFO (named pipe), not a regular file", fifo);
  }
  for (const char* name : {"dev_zero.sinew", "dev_zero.glb", "dev_zero.dae"}) {
    special("special", name, "is a symbolic link to '/dev/zero', a device (character special file), not a regular file",
            to_dev_zero);
  }
  special("graph", "fifo_graph.json", "is a FIFO (named pipe), not a regular file", fifo);
  special("graph", "dev_zero_graph.json", "a device (character special file), not a regular file", to_dev_zero);
  special("script", "fifo_script.json", "is a FIFO (named pipe), not a regular file", fifo);
  // A graph whose asset, or one of whose clips_from files, is a FIFO.
  fifo(dir / "fifo_asset.sinew");
  const std::string robot = std::string(SINEW_ASSETS_DIR) + "/RobotExpressive/RobotExpressive.glb";
  add("graph", "asset_is_fifo.json", R"({"format":"sinew-graph","version":1,"asset":"fifo_asset.sinew","root":{"clip":"#0"}})",
      "/asset: " + (dir / "fifo_asset.sinew").string() + ": is a FIFO");
  add("graph", "clips_from_fifo.json",
      R"({"format":"sinew-graph","version":2,"asset":")" + robot + R"(","clips_from":["fifo_asset.sinew"],"root":{"clip":"#0"}})",
      "/clips_from/0: " + (dir / "fifo_asset.sinew").string() + ": is a FIFO");

  // Class 8: clips_from is capped at 64 entries, and a file listed again is loaded once (the CMU
  // BVH 64 times: one import, not 64; 100 copies took 18-20 s).
  const std::string bvh = std::string(SINEW_ASSETS_DIR) + "/CMU_01_01/01_01.bvh";
  std::string many = "[";
  for (int i = 0; i < 65; ++i) many += std::string(i ? "," : "") + "\"" + bvh + "\"";
  add("graph", "clips_from_65.json",
      R"({"format":"sinew-graph","version":2,"asset":")" + bvh + R"(","clips_from":)" + many + R"(],"root":{"clip":"#0"}})",
      "/clips_from: more than 64 files");
  std::string same = "[";
  for (int i = 0; i < 64; ++i) same += std::string(i ? "," : "") + "\"" + (i % 2 ? "./" : "") + "01_01_copy.bvh\"";
  fs::copy_file(bvh, dir / "01_01_copy.bvh", fs::copy_options::overwrite_existing);
  add("graph", "clips_from_64_same.json",
      R"({"format":"sinew-graph","version":2,"asset":")" + bvh + R"(","clips_from":)" + same + R"(],"root":{"clip":"#0"}})",
      "OK");

  // Classes 6 and 8 through the command line (cli/NAME.args: one argument per line): --time is
  // capped at 10000 times and the output at 20000000 numbers, checked before anything is
  // printed; --clips-from at 64 files.
  const std::string fox = std::string(SINEW_ASSETS_DIR) + "/Fox/Fox.glb";
  std::string times_10001 = "0";
  for (int i = 1; i < 10001; ++i) times_10001 += ",0";
  add("cli", "pose_time_10001.args", "pose\n" + fox + "\n--clip\nRun\n--json\n--time\n" + times_10001 + "\n",
      "--time: more than 10000 times (the limit)");
  std::string times_4000 = "0";
  for (int i = 1; i < 4000; ++i) times_4000 += "," + std::to_string(i % 10) + ".5";
  add("cli", "pose_vertices_4000_times.args",
      "pose\n" + fox + "\n--clip\nRun\n--json\n--vertices\n--time\n" + times_4000 + "\n",
      "numbers, over the limit of 20000000 per run (ask for fewer times)");
  std::string clips_65;
  for (int i = 0; i < 65; ++i) clips_65 += "--clips-from\n" + bvh + "\n";
  add("cli", "clips_from_65.args", "inspect\n" + bvh + "\n" + clips_65, "--clips-from: 65 files, more than the limit of 64");
  return entries;
}

}  // namespace sinew::test
