#pragma once
// Inline commands ("!cmd" lines). The xform, genbox, gensky, gendaylit,
// genprism, genrev, genworm and gensurf stages of a pipeline run in-process through our own
// implementations (each stage's output is the next one's standard input; the
// generators' warnings are not kept; files they read are relative to cwd); anything else runs through /bin/sh -c in the context's
// directory, as Radiance's popen() does.
#include <string>
#include <vector>

#include "parser/error.h"
#include "rad/raypath.h"

namespace parser {

enum class CommandPolicy {
  all,              // in-process xform and generators, everything else through /bin/sh
  no_shell,         // only those in-process; any shell command is an error
};

struct CommandContext {
  std::string cwd;                     // directory commands run in; "" = ours
  // Where in-process xform finds the files it is given (Radiance's RAYPATH):
  // programs set it from the environment, library code never reads that.
  std::string raypath{rad::kDefaultRaypath};
  // The toolchain's own library (rad::toolchainLibrary), searched after
  // raypath for the function files the generators' -f names; programs set it
  // from their own location.
  std::string library = rad::toolchainLibrary({});
  CommandPolicy policy = CommandPolicy::all;
  bool allow_file_reads = true;        // may in-process xform open files?
  int depth = 0;                       // current command nesting
  int max_depth = 16;                  // more nesting than this is an error
  std::size_t max_output = std::size_t{1} << 31;  // bytes an in-process command may write
};

// Splits a command line into pipeline stages of words, shell-style (quotes,
// backslashes), when it uses nothing but words, quotes and '|'. Returns an
// empty vector when it needs a real shell (redirections, variables, ';', ...).
std::vector<std::vector<std::string>> splitPipeline(const std::string& line);

// Runs `line` (the text after '!') and returns its standard output. Throws
// SceneError for a refused or failing command, rad::IoError when the system
// refuses a pipe, a process or a file; their messages name no location of
// the '!' line (the caller adds it).
std::string runCommand(const std::string& line, const CommandContext& ctx);

// run_command for the '!' line at `where`: an error of either kind is located
// there, as "file:line: !line: reason".
std::string runCommandAt(const Place& where, const std::string& line, const CommandContext& ctx);

// runCommand for a program argument that starts with '!' (oconv's and the
// renderers' scene arguments; `argument` with its '!'): errors read
// "!line: reason", as the argument was written.
std::string runArgumentCommand(const std::string& argument, const CommandContext& ctx);

// Joins a directory and a relative path ("" directory = as is).
std::string joinPath(const std::string& dir, const std::string& path);

}  // namespace parser
