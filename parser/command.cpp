#include "parser/command.h"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <pthread.h>

#include "parser/error.h"
#include "parser/gendaylit.h"
#include "parser/genbox.h"
#include "parser/genprism.h"
#include "parser/genrev.h"
#include "parser/gensurf.h"
#include "parser/genworm.h"
#include "parser/gensky.h"
#include "parser/xform.h"

extern char** environ;

namespace parser {
namespace {

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\n'; }

// Characters that mean "this needs a shell" when they appear unquoted.
bool isShellSpecial(char c) {
  return std::strchr(";&<>()$`*?[]{}~#=", c) != nullptr;
}

// The generators that read standard input or files (parser/gen_input.h).
using InputGenerator = GeneratorOutput (*)(const std::vector<std::string>&, const GeneratorInput&);
InputGenerator inputGenerator(const std::string& name) {
  if (name == "genprism") return genprism;
  if (name == "genrev") return genrev;
  if (name == "genworm") return genworm;
  if (name == "gensurf") return gensurf;
  return nullptr;
}

bool isInProcess(const std::vector<std::string>& stage) {
  return !stage.empty() && (stage[0] == "xform" || stage[0] == "genbox" || stage[0] == "gensky" ||
                            stage[0] == "gendaylit" || inputGenerator(stage[0]) != nullptr);
}

// What the no_shell policy's refusals say runs instead.
constexpr const char* kInProcessNames =
    "only xform, genbox, genprism, genrev, genworm, gensurf, gensky and gendaylit run, in-process";

// Closes a file descriptor when it goes out of scope.
struct Fd {
  int fd = -1;
  ~Fd() { reset(); }
  void reset() {
    if (fd >= 0) ::close(fd);
    fd = -1;
  }
};

std::string describeStatus(int status) {
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("killed by signal ") + std::to_string(WTERMSIG(status));
  return "failed (status " + std::to_string(status) + ")";
}

// Blocks SIGPIPE in this thread while we feed a command's standard input, so
// that a command which stops reading early cannot kill us; a pending SIGPIPE
// is discarded before the old mask comes back.
class SigpipeBlock {
 public:
  SigpipeBlock() {
    sigemptyset(&pipe_);
    sigaddset(&pipe_, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &pipe_, &old_);
  }
  ~SigpipeBlock() {
    sigset_t pending;
    sigpending(&pending);
    if (sigismember(&pending, SIGPIPE) && !sigismember(&old_, SIGPIPE)) {
      timespec zero{0, 0};
      sigtimedwait(&pipe_, nullptr, &zero);
    }
    pthread_sigmask(SIG_SETMASK, &old_, nullptr);
  }
  SigpipeBlock(const SigpipeBlock&) = delete;
  SigpipeBlock& operator=(const SigpipeBlock&) = delete;

 private:
  sigset_t pipe_{};
  sigset_t old_{};
};

// Runs `cmd` with /bin/sh -c in `cwd`, feeding it `input` (or /dev/null).
std::string runShell(const std::string& cmd, const std::string& cwd, const std::string* input) {
  int out_pipe[2];
  int in_pipe[2] = {-1, -1};
  if (::pipe2(out_pipe, O_CLOEXEC) != 0)
    throw rad::IoError(std::string("cannot create a pipe: ") + std::strerror(errno));
  Fd out_r{out_pipe[0]}, out_w{out_pipe[1]}, in_r, in_w;
  if (input != nullptr) {
    if (::pipe2(in_pipe, O_CLOEXEC) != 0)
      throw rad::IoError(std::string("cannot create a pipe: ") + std::strerror(errno));
    in_r.fd = in_pipe[0];
    in_w.fd = in_pipe[1];
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (input != nullptr)
    posix_spawn_file_actions_adddup2(&actions, in_r.fd, 0);
  else
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, out_w.fd, 1);
  if (!cwd.empty()) posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str());
  const char* argv[] = {"sh", "-c", cmd.c_str(), nullptr};
  pid_t pid = 0;
  const int rc = ::posix_spawn(&pid, "/bin/sh", &actions, nullptr, const_cast<char* const*>(argv), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw rad::IoError(std::string("cannot run /bin/sh: ") + std::strerror(rc));
  out_w.reset();
  in_r.reset();

  // Write the input and read the output together so neither side blocks.
  SigpipeBlock no_sigpipe;
  std::string output;
  std::size_t written = 0;
  if (input != nullptr && input->empty()) in_w.reset();
  char buf[65536];
  while (out_r.fd >= 0) {
    pollfd fds[2];
    int nfds = 0;
    fds[nfds++] = {out_r.fd, POLLIN, 0};
    if (in_w.fd >= 0) fds[nfds++] = {in_w.fd, POLLOUT, 0};
    if (::poll(fds, nfds, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    if (nfds == 2 && (fds[1].revents & (POLLOUT | POLLERR | POLLHUP))) {
      const ssize_t n = ::write(in_w.fd, input->data() + written, input->size() - written);
      if (n < 0 && errno != EINTR && errno != EAGAIN) {
        in_w.reset();  // the command stopped reading (EPIPE): not our error
      } else if (n > 0) {
        written += static_cast<std::size_t>(n);
        if (written == input->size()) in_w.reset();
      }
    }
    if (fds[0].revents & (POLLIN | POLLHUP | POLLERR)) {
      const ssize_t n = ::read(out_r.fd, buf, sizeof buf);
      if (n > 0)
        output.append(buf, static_cast<std::size_t>(n));
      else if (n == 0 || errno != EINTR)
        out_r.reset();
    }
  }
  in_w.reset();
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (status != 0) throw SceneError(describeStatus(status));
  return output;
}

}  // namespace

std::string joinPath(const std::string& dir, const std::string& path) {
  if (dir.empty() || path.empty() || path[0] == '/') return path;
  if (dir.back() == '/') return dir + path;
  return dir + "/" + path;
}

std::vector<std::vector<std::string>> splitPipeline(const std::string& line) {
  std::vector<std::vector<std::string>> stages(1);
  std::string word;
  bool in_word = false;
  const auto end_word = [&] {
    if (in_word) stages.back().push_back(word);
    word.clear();
    in_word = false;
  };
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '\\') {
      if (i + 1 >= line.size()) return {};
      if (line[i + 1] != '\n') {  // backslash-newline is a continuation
        word += line[i + 1];
        in_word = true;
      }
      ++i;
    } else if (c == '\'') {
      const auto close = line.find('\'', i + 1);
      if (close == std::string::npos) return {};
      word.append(line, i + 1, close - i - 1);
      in_word = true;
      i = close;
    } else if (c == '"') {
      in_word = true;
      for (++i;; ++i) {
        if (i >= line.size()) return {};
        if (line[i] == '"') break;
        if (line[i] == '$' || line[i] == '`') return {};
        if (line[i] == '\\' && i + 1 < line.size() && std::strchr("\\\"\n", line[i + 1])) {
          if (line[i + 1] != '\n') word += line[i + 1];
          ++i;
        } else {
          word += line[i];
        }
      }
    } else if (isBlank(c)) {
      end_word();
    } else if (c == '|') {
      end_word();
      if (stages.back().empty()) return {};  // "||" or a leading '|'
      stages.emplace_back();
    } else if (isShellSpecial(c) && !(c == '#' && in_word) && !(c == '=' && !stages.back().empty())) {
      // '#' inside a word and '=' in arguments are ordinary; elsewhere they
      // start a comment or an assignment.
      return {};
    } else {
      word += c;
      in_word = true;
    }
  }
  end_word();
  if (stages.back().empty()) return {};
  return stages;
}

std::string runCommand(const std::string& line, const CommandContext& ctx) {
  if (ctx.depth >= ctx.max_depth)
    throw SceneError("inline commands nested deeper than " + std::to_string(ctx.max_depth) + " levels");
  CommandContext inner = ctx;
  inner.depth = ctx.depth + 1;

  const auto stages = splitPipeline(line);
  bool any_in_process = false;
  for (const auto& s : stages) any_in_process |= isInProcess(s);
  if (!any_in_process) {
    if (ctx.policy == CommandPolicy::no_shell)
      throw SceneError(std::string("shell commands are refused (") + kInProcessNames + ")");
    return runShell(line, ctx.cwd, nullptr);
  }
  std::string data;
  bool have_input = false;
  for (const auto& stage : stages) {
    if (stage[0] == "genbox") {
      data = genbox(stage);
    } else if (stage[0] == "gensky") {
      // Their warnings (stderr for the real programs) are not kept.
      data = gensky(stage).text;
    } else if (stage[0] == "gendaylit") {
      data = gendaylit(stage).text;
    } else if (const InputGenerator generate = inputGenerator(stage[0])) {
      GeneratorInput in;
      in.ctx = inner;
      if (have_input) in.read_stdin = [&data]() -> const std::string& { return data; };
      data = generate(stage, in).text;
    } else if (stage[0] == "xform") {
      data = xform(stage, have_input ? &data : nullptr, inner);
    } else {
      if (ctx.policy == CommandPolicy::no_shell)
        throw SceneError("shell command '" + stage[0] + "' refused (" + kInProcessNames + ")");
      // Re-quote the words for the shell, each in single quotes.
      std::string cmd;
      for (const auto& w : stage) {
        if (!cmd.empty()) cmd += ' ';
        cmd += '\'';
        for (char c : w) {
          if (c == '\'')
            cmd += "'\\''";
          else
            cmd += c;
        }
        cmd += '\'';
      }
      data = runShell(cmd, ctx.cwd, have_input ? &data : nullptr);
    }
    have_input = true;
  }
  return data;
}

std::string runCommandAt(const Place& where, const std::string& line, const CommandContext& ctx) {
  try {
    return runCommand(line, ctx);
  } catch (const SceneError& e) {
    throw SceneError(where, "!" + line + ": " + e.what());
  } catch (const rad::IoError& e) {
    throw rad::IoError(where.loc, where.explain("!" + line + ": " + e.what()));
  }
}

std::string runArgumentCommand(const std::string& argument, const CommandContext& ctx) {
  const std::string line = argument.substr(argument.starts_with('!') ? 1 : 0);
  try {
    return runCommand(line, ctx);
  } catch (const SceneError& e) {
    throw SceneError("!" + line + ": " + e.what());
  } catch (const rad::IoError& e) {
    throw rad::IoError("!" + line + ": " + e.what());
  }
}

}  // namespace parser
