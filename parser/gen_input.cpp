#include "parser/gen_input.h"

#include <unistd.h>

#include <fstream>
#include <sstream>

#include "parser/lexer.h"
#include "rad/raypath.h"

namespace parser {

const std::string& standardInput(const GeneratorInput& in) {
  static const std::string none;
  return in.read_stdin ? in.read_stdin() : none;
}

bool isReadableFile(const GeneratorInput& in, const std::string& name) {
  if (!in.ctx.allow_file_reads || name.empty()) return false;
  return ::access(joinPath(in.ctx.cwd, name).c_str(), R_OK) == 0;
}

std::optional<std::string> readFileText(const GeneratorInput& in, const std::string& name) {
  if (!in.ctx.allow_file_reads) throw SceneError("cannot read \"" + name + "\": reading files is refused");
  std::ifstream file(joinPath(in.ctx.cwd, name), std::ios::binary);
  if (!file) return std::nullopt;
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad()) return std::nullopt;
  return std::move(text).str();
}

std::optional<FoundFile> findFunctionFile(const GeneratorInput& in, const std::string& name) {
  if (!in.ctx.allow_file_reads) throw SceneError("cannot read \"" + name + "\": reading files is refused");
  const std::optional<std::string> path =
      rad::findOnRaypath(name, rad::withToolchainLibrary(in.ctx.raypath, in.ctx.library), in.ctx.cwd);
  if (!path) return std::nullopt;
  std::optional<std::string> text = readFileText(in, *path);
  if (!text) return std::nullopt;
  return FoundFile{*path, std::move(*text)};
}

void checkWork(const GeneratorInput& in, double points) {
  if (points > static_cast<double>(in.ctx.max_output / 8))
    throw SceneError("more points to compute than the output limit of " + std::to_string(in.ctx.max_output) +
                     " bytes allows");
}

void checkOutput(const GeneratorInput& in, const std::string& text) {
  if (text.size() > in.ctx.max_output)
    throw SceneError("output exceeds " + std::to_string(in.ctx.max_output) + " bytes");
}

std::string commandHeader(const std::vector<std::string>& argv) {
  std::string out = "# ";
  if (!argv.empty()) {
    const std::string& prog = argv[0];
    const auto slash = prog.rfind('/');
    appendWord(out, slash == std::string::npos || slash + 1 == prog.size() ? prog : prog.substr(slash + 1));
  }
  for (std::size_t i = 1; i < argv.size(); ++i) {
    out += ' ';
    appendWord(out, argv[i]);
  }
  out += '\n';
  return out;
}

}  // namespace parser
