#include "rad/byte_io.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <algorithm>
#include <cstring>

#include "rad/error.h"

namespace rad {

namespace {
constexpr size_t kInputBuffer = 1 << 16;

// The system's refusal of `what` on file `name`, with errno's reason.
IoError systemError(const std::string& name, const char* what) {
  return IoError(FileLoc{name}, std::string(what) + ": " + std::strerror(errno));
}
}  // namespace

ByteInput ByteInput::open(const std::string& path) {
  if (path == "-") return ByteInput(stdin, "<stdin>");
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw systemError(path, "cannot open");
  ByteInput in(f, path);
  in.owns_ = true;
  return in;
}

ByteInput::ByteInput(std::FILE* stream, std::string name)
    : stream_(stream), name_(std::move(name)), buffer_(kInputBuffer) {
  struct stat st;
  if (fstat(fileno(stream_), &st) == 0 && S_ISREG(st.st_mode)) {
    const long at = std::ftell(stream_);
    file_size_ = static_cast<int64_t>(st.st_size) - (at > 0 ? at : 0);
  }
}

ByteInput::ByteInput(std::vector<uint8_t> bytes, std::string name)
    : name_(std::move(name)), buffer_(std::move(bytes)), end_(buffer_.size()), memory_(true) {}

ByteInput::ByteInput(ByteInput&& o) noexcept
    : stream_(o.stream_),
      owns_(o.owns_),
      name_(std::move(o.name_)),
      buffer_(std::move(o.buffer_)),
      pos_(o.pos_),
      end_(o.end_),
      memory_(o.memory_),
      file_size_(o.file_size_),
      consumed_(o.consumed_) {
  o.stream_ = nullptr;
  o.owns_ = false;
}

ByteInput::~ByteInput() {
  if (owns_ && stream_) std::fclose(stream_);
}

bool ByteInput::refill() {
  if (memory_ || !stream_) return false;
  buffer_.resize(kInputBuffer);
  const size_t n = std::fread(buffer_.data(), 1, buffer_.size(), stream_);
  if (n == 0 && std::ferror(stream_)) throw systemError(name_, "read error");
  pos_ = 0;
  end_ = n;
  consumed_ += static_cast<int64_t>(n);
  return n > 0;
}

size_t ByteInput::read(void* dst, size_t n) {
  auto* out = static_cast<uint8_t*>(dst);
  size_t done = 0;
  while (done < n) {
    if (pos_ == end_ && !refill()) break;
    const size_t take = std::min(n - done, end_ - pos_);
    std::memcpy(out + done, buffer_.data() + pos_, take);
    pos_ += take;
    done += take;
  }
  return done;
}

bool ByteInput::readLine(std::string& line, size_t max_length) {
  line.clear();
  for (;;) {
    const int c = get();
    if (c < 0) return !line.empty();
    line.push_back(static_cast<char>(c));
    if (c == '\n') return true;
    if (line.size() > max_length)
      throw FormatError(FileLoc{name_}, "header line longer than " + std::to_string(max_length) +
                                            " bytes (not a Radiance picture?)");
  }
}

int64_t ByteInput::remainingHint() const {
  const int64_t buffered = static_cast<int64_t>(end_ - pos_);
  if (memory_) return buffered;
  if (file_size_ < 0) return -1;
  return file_size_ - consumed_ + buffered;
}

std::vector<uint8_t> ByteInput::readRest() {
  std::vector<uint8_t> out;
  out.insert(out.end(), buffer_.begin() + pos_, buffer_.begin() + end_);
  pos_ = end_;
  // A regular file's size is known: read it into place in one piece rather
  // than growing the vector (an 80 MB octree would be copied twice over).
  if (const int64_t hint = remainingHint() + static_cast<int64_t>(out.size()); !memory_ && stream_ && hint > 0) {
    size_t at = out.size();
    out.resize(std::max(at, static_cast<size_t>(hint)));
    while (at < out.size()) {
      const size_t n = std::fread(out.data() + at, 1, out.size() - at, stream_);
      if (n == 0) {
        if (std::ferror(stream_)) throw systemError(name_, "read error");
        break;
      }
      at += n;
      consumed_ += static_cast<int64_t>(n);
    }
    out.resize(at);
  }
  while (refill()) {  // whatever else there is (a file that grew, a pipe)
    out.insert(out.end(), buffer_.begin() + pos_, buffer_.begin() + end_);
    pos_ = end_;
  }
  return out;
}

ByteOutput::ByteOutput(std::FILE* stream, std::string name)
    : stream_(stream), name_(std::move(name)) {
  buffer_.reserve(kFlushAt + 16);
}

ByteOutput::~ByteOutput() {
  // Destructors must not throw; callers flush() explicitly to see errors.
  if (!buffer_.empty()) std::fwrite(buffer_.data(), 1, buffer_.size(), stream_);
  std::fflush(stream_);
}

void ByteOutput::write(const void* src, size_t n) {
  const auto* p = static_cast<const uint8_t*>(src);
  if (buffer_.size() + n > kFlushAt) flush();
  if (n > kFlushAt) {
    if (std::fwrite(p, 1, n, stream_) != n) throw systemError(name_, "write error");
    return;
  }
  buffer_.insert(buffer_.end(), p, p + n);
}

void ByteOutput::flush() {
  if (!buffer_.empty() &&
      std::fwrite(buffer_.data(), 1, buffer_.size(), stream_) != buffer_.size())
    throw systemError(name_, "write error");
  buffer_.clear();
  if (std::fflush(stream_) != 0) throw systemError(name_, "write error");
}

void writeFileAtomically(const std::string& path, const std::vector<uint8_t>& bytes) {
  if (path == "-") {
    ByteOutput out(stdout, "<stdout>");
    out.write(bytes.data(), bytes.size());
    out.flush();
    return;
  }
  const std::string tmp = path + ".tmp" + std::to_string(getpid());
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw systemError(path, "cannot create");
  const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed) {
    std::remove(tmp.c_str());
    throw systemError(path, "write error");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw systemError(path, "cannot rename into place");
  }
}

}  // namespace rad
