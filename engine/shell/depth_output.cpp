#include "engine/shell/depth_output.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <sys/stat.h>

#include "rad/error.h"

namespace engine {

DepthWriter::DepthWriter(const std::string& path, int xres, int kept_rows) : path_(path), xres_(xres) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT, 0666);
  if (fd_ < 0) throw rad::IoError(rad::FileLoc{path}, std::string("cannot open z-file: ") + std::strerror(errno));
  const off_t keep = static_cast<off_t>(kept_rows) * xres * static_cast<off_t>(sizeof(float));
  struct stat st {};
  if (::fstat(fd_, &st) != 0) {
    const int e = errno;
    ::close(fd_);
    throw rad::IoError(rad::FileLoc{path}, std::string("cannot read z-file: ") + std::strerror(e));
  }
  if (st.st_size < keep) {
    ::close(fd_);
    throw rad::FormatError(rad::FileLoc{path}, "z-file holds fewer scanlines than the recovered picture (" +
                                                   std::to_string(st.st_size / (static_cast<off_t>(sizeof(float)) * xres)) +
                                                   " of " + std::to_string(kept_rows) + ")");
  }
  // rpict opens the z file without truncating it; a fresh render here drops
  // what an older, larger file held after the new picture's values.
  if (::ftruncate(fd_, keep) != 0 || ::lseek(fd_, keep, SEEK_SET) != keep) {
    const int e = errno;
    ::close(fd_);
    throw rad::IoError(rad::FileLoc{path}, std::string("z-file seek error: ") + std::strerror(e));
  }
}

DepthWriter::~DepthWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void DepthWriter::writeRows(const float* rows, int count) {
  const char* p = reinterpret_cast<const char*>(rows);
  std::size_t left = static_cast<std::size_t>(count) * xres_ * sizeof(float);
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw rad::IoError(rad::FileLoc{path_}, std::string("write error in z-file: ") + std::strerror(errno));
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

void DepthWriter::close() {
  const int fd = fd_;
  fd_ = -1;
  if (fd >= 0 && ::close(fd) != 0)
    throw rad::IoError(rad::FileLoc{path_}, std::string("cannot close z-file: ") + std::strerror(errno));
}

}  // namespace engine
