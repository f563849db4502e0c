#include "octree/getbbox.h"

#include <cstdio>
#include <deque>

#include "octree/scene_shapes.h"
#include "parser/error.h"
#include "parser/lexer.h"
#include "parser/reader.h"

namespace octree {

namespace {

// One object kept for the bounds: its own copies of what it was read with.
struct Kept {
  parser::Type type;
  std::string name;
  std::vector<std::string> string_store;
  std::vector<std::string_view> strings;
  std::vector<double> reals;
  std::string where;
};

class Reader {
 public:
  Reader(const parser::CommandContext& commands, std::deque<Kept>& kept) : commands_(commands), kept_(kept) {}

  void read(parser::Input& in, const parser::StreamOrigin& origin, int depth) {
    parser::StatementReader reader(in, origin);
    for (;;) {
      switch (reader.next()) {
        case parser::StatementReader::Kind::end:
          return;
        case parser::StatementReader::Kind::comment:
          break;
        case parser::StatementReader::Kind::command: {
          const parser::Place here = reader.place(reader.commandLine());
          parser::CommandContext ctx = commands_;
          ctx.depth = depth;
          parser::Input out(parser::runCommandAt(here, reader.command(), ctx));
          read(out, parser::StreamOrigin::commandOutput(here, reader.command()), depth + 1);
          break;
        }
        case parser::StatementReader::Kind::object: {
          const parser::RawObject& raw = reader.object();
          if (raw.type == parser::Type::alias) break;
          Kept& k = kept_.emplace_back();
          k.type = raw.type;
          k.name = raw.name;
          k.string_store.assign(raw.strings.begin(), raw.strings.begin() + static_cast<std::ptrdiff_t>(raw.string_count));
          k.strings.assign(k.string_store.begin(), k.string_store.end());
          k.reals = raw.reals;
          k.where = reader.place(raw.line).toString();
          break;
        }
      }
    }
  }

 private:
  const parser::CommandContext& commands_;
  std::deque<Kept>& kept_;
};

}  // namespace

BoundsOutput sceneBounds(const std::vector<std::string>& inputs, const parser::CommandContext& commands,
                         const std::function<Cube(const std::string&)>& instance_cube,
                         const std::function<Cube(const std::string&)>& mesh_cube) {
  std::deque<Kept> kept;
  Reader reader(commands, kept);
  for (const std::string& name : inputs) {
    if (name == "-") {
      parser::Input in = parser::Input::standardInput();
      reader.read(in, parser::StreamOrigin::file("standard input"), commands.depth);
    } else if (name[0] == '!') {
      parser::Input in(parser::runCommand(name.substr(1), commands));
      reader.read(in, parser::StreamOrigin::file(name), commands.depth + 1);
    } else {
      parser::Input in = parser::Input::openFile(parser::joinPath(commands.cwd, name), name);
      reader.read(in, parser::StreamOrigin::file(name), commands.depth);
    }
  }
  std::vector<StoredObject> objects;
  objects.reserve(kept.size());
  for (const Kept& k : kept) objects.push_back({k.type, -1, k.name, k.strings, k.reals});
  BoundsOutput out;
  ShapeContext ctx;
  ctx.where = [&](std::uint32_t i) { return kept[i].where; };
  ctx.warnings = &out.warnings;
  ctx.instance_cube = instance_cube;
  ctx.mesh_cube = mesh_cube;
  const SceneShapes shapes(objects, ctx);
  for (std::uint32_t i = 0; i < objects.size(); ++i) shapes.addBounds(i, out.box);
  return out;
}

std::string formatBounds(const Box& b, bool no_header) {
  std::string s;
  if (!no_header) s = "     xmin      xmax      ymin      ymax      zmin      zmax\n";
  char buf[128];
  std::snprintf(buf, sizeof buf, "%9g %9g %9g %9g %9g %9g\n", b.min[0], b.max[0], b.min[1], b.max[1], b.min[2],
                b.max[2]);
  return s + buf;
}

}  // namespace octree
