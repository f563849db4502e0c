#include "octree/oconv.h"

#include <algorithm>
#include <numeric>

#include "octree/builder.h"
#include "octree/file_cubes.h"
#include "octree/octree_writer.h"
#include "octree/scene_shapes.h"
#include "parser/error.h"
#include "parser/octree_file.h"
#include "parser/scene.h"
#include "rad/header.h"

namespace octree {

namespace {

// oconv's margin around the scene's bounding box (OMARGIN).
constexpr double kMargin = 10 * kTiny;
// oconv records at most this many scene files (MAXOBJFIL).
constexpr std::size_t kMaxFiles = 255;

// The cube oconv puts around a bounding box.
Cube cubeAround(Box box) {
  Cube c;
  if (box.empty()) return c;
  for (int i = 0; i < 3; ++i) {
    box.min[i] -= kMargin;
    box.max[i] += kMargin;
  }
  for (int i = 0; i < 3; ++i)
    if (box.max[i] - box.min[i] > c.size) c.size = box.max[i] - box.min[i];
  for (int i = 0; i < 3; ++i) c.origin[i] = (box.max[i] + box.min[i] - c.size) * .5;
  return c;
}

// The tree of an octree file as the builder's nodes.
Node fromFile(const parser::OctreeTree& tree, parser::OctreeTree::Node n) {
  Node node;
  if (parser::OctreeTree::isTree(n)) {
    node.kids = std::make_unique<std::array<Node, 8>>();
    for (int k = 0; k < 8; ++k) (*node.kids)[k] = fromFile(tree, tree.child(n, k));
  } else if (parser::OctreeTree::isSet(n)) {
    for (std::int32_t o : tree.set(n)) node.set.push_back(static_cast<std::uint32_t>(o));
  }
  return node;
}

// Reads a scene input into `scene`: a file, or "!cmd" a command's output.
void readInput(parser::Scene& scene, const std::string& in, const parser::ParseOptions& parse) {
  if (in[0] == '!')
    scene.readText(parser::runCommand(in.substr(1), parse.commands), in, parse);
  else
    scene.readFile(in, parse);
}

}  // namespace

OconvOutput runOconv(const OconvOptions& opt, const parser::CommandContext& commands) {
  OconvOutput out;
  Cube cube;
  if (opt.bounds) {
    const auto& b = *opt.bounds;
    for (int i = 0; i < 3; ++i) cube.origin[i] = b[i] - kMargin;
    cube.size = b[3] + 2 * kMargin;
  }

  // Read the scene: the octree's (-i) first, then the files in order, "-"
  // standard input, "!cmd" a command's output.
  parser::Scene scene;
  parser::ParseOptions parse;
  parse.commands = commands;
  std::vector<std::string> files;
  bool frozen = opt.frozen;
  std::string header = "#?RADIANCE\n";
  Node root;
  if (!opt.input_octree.empty()) {
    if (opt.bounds) throw rad::FormatError("only one of '-b' or '-i'");
    parser::OctreeFile old = parser::readOctreeFile(opt.input_octree);
    header.clear();
    for (const std::string& line : old.header.withoutFormat().lines) header += line + "\n";
    cube = {old.cube.origin, old.cube.size};
    root = fromFile(old.tree, old.tree.root());
    if (old.frozen()) {
      scene = std::move(*old.scene);
      if (!frozen && std::find(opt.inputs.begin(), opt.inputs.end(), "-") == opt.inputs.end())
        out.warnings.push_back("frozen octree");
      frozen = true;
    } else {
      for (const std::string& f : old.scene_files) {
        files.push_back(f);
        readInput(scene, f, parse);
      }
      if (static_cast<std::int64_t>(scene.objects().size()) != old.object_count)
        throw rad::FormatError(rad::FileLoc{opt.input_octree}, "bad object count; octree stale?");
    }
  }
  const auto first_new = static_cast<std::uint32_t>(scene.objects().size());
  for (const std::string& in : opt.inputs) {
    const std::size_t before = scene.objects().size();
    if (in == "-") {
      scene.readFile("-", parse);
      frozen = true;  // standard input cannot be read again
    } else {
      if (files.size() >= kMaxFiles) throw rad::FormatError("too many scene files");
      files.push_back(in);
      readInput(scene, in, parse);
    }
    if (scene.objects().size() == before)
      out.warnings.push_back("(" + (in == "-" ? std::string("standard input") : in) + "): empty file");
  }

  const auto& objs = scene.objects();
  std::vector<StoredObject> stored(objs.size());
  for (std::size_t i = 0; i < objs.size(); ++i)
    stored[i] = {objs[i].type, objs[i].modifier, objs[i].name, objs[i].strings, objs[i].reals};
  ShapeContext ctx;
  ctx.where = [&](std::uint32_t i) { return scene.location(objs[i]); };
  ctx.warnings = &out.warnings;
  const CubeLookup cubes = fileCubes(commands);
  ctx.instance_cube = cubes.instance;
  ctx.mesh_cube = cubes.mesh;
  const auto object_count = static_cast<std::uint32_t>(stored.size());
  SceneShapes shapes(std::move(stored), ctx);

  // Only the new objects' bounds count (with -i the cube is the octree's).
  Box box;
  for (std::uint32_t i = first_new; i < object_count; ++i) shapes.addBounds(i, box);
  if (cube.size == 0.0) {
    cube = cubeAround(box);
  } else {
    for (int i = 0; i < 3; ++i)
      if (box.min[i] < cube.origin[i] || box.max[i] > cube.origin[i] + cube.size)
        throw rad::FormatError("boundary does not encompass scene");
  }
  const double min_size = minCubeSize(cube.size, opt.resolution);
  shapes.setMinCube(min_size);

  std::vector<std::uint32_t> ids(object_count - first_new);
  std::iota(ids.begin(), ids.end(), first_new);
  std::vector<std::uint32_t> dropped;
  addObjects(root, cube, ids, shapes, {static_cast<std::size_t>(std::max(opt.set_limit, 0)), min_size}, dropped);
  // Real oconv adds the objects one by one and warns as each is dropped:
  // object by object, each in the tree's order (ours come octant by octant).
  std::stable_sort(dropped.begin(), dropped.end());
  for (std::uint32_t o : dropped)
    out.warnings.push_back(scene.location(objs[o]) + ": set overflow in add2full (" + std::string(objs[o].name) + ")");
  combine(root);

  std::string& bytes = out.octree;
  bytes = header + rad::formatCommandLine(opt.argv) + "\n" + rad::formatLine("Radiance_octree") + "\n\n";
  OctreeContents contents;
  contents.cube = cube;
  contents.files = files;
  contents.object_count = object_count;
  contents.root = &root;
  contents.objects = shapes.objects();
  contents.frozen = frozen;
  putOctree(bytes, contents);
  return out;
}

}  // namespace octree
