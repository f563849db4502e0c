#pragma once
// What the generators genprism, genrev, genworm and gensurf read besides
// their arguments: standard input (a "-" file), their data files and the
// function files of -f, relative to an inline command's directory and along
// its search path (CommandContext), so that they run in-process as they run
// as programs.
#include <functional>
#include <optional>
#include <string>

#include "parser/command.h"

namespace parser {

struct GeneratorInput {
  // Standard input's text; empty: there is none (it reads as empty, as
  // /dev/null does for an inline command without input).
  std::function<const std::string&()> read_stdin;
  CommandContext ctx;
};

// Standard input's text ("" when there is none).
const std::string& standardInput(const GeneratorInput& in);
// Whether a file (relative names from ctx.cwd) exists and is readable, as
// access(name, R_OK) tells; false when reading files is refused.
bool isReadableFile(const GeneratorInput& in, const std::string& name);
// A file's text, or nullopt when it cannot be opened or read. Throws
// SceneError when the context refuses file reads.
std::optional<std::string> readFileText(const GeneratorInput& in, const std::string& name);
// A function file named by -f, found along ctx.raypath and then in the
// toolchain's library (getpath over RAYPATH, as the real programs do): its
// path and text, or nullopt when there is none.
struct FoundFile {
  std::string path, text;
};
std::optional<FoundFile> findFunctionFile(const GeneratorInput& in, const std::string& name);

// Refuses (SceneError) a run that would evaluate more than ctx.max_output / 8
// points (segments, grid points) of a generator's functions: the bound on an
// inline command's output bounds its work too, since points may give no
// output (holes, segments of no length). The programs have no bound.
void checkWork(const GeneratorInput& in, double points);
// Throws SceneError when `text` has grown beyond ctx.max_output.
void checkOutput(const GeneratorInput& in, const std::string& text);

// The "# program args..." line the generators begin with (Radiance's
// printargs: the program's name without its directory, words quoted as
// fputword quotes them).
std::string commandHeader(const std::vector<std::string>& argv);

}  // namespace parser
