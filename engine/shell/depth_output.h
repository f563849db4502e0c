#pragma once
// rpict's -z file: one native-endian float per pixel, the scanlines in the
// picture's order (top row first), no header. Written with write(2) row band
// by row band, before the picture's rows, so that after an interruption the
// z file holds at least the scanlines the picture holds.
#include <string>

namespace engine {

class DepthWriter {
 public:
  // Opens `path` for writing, creating it if missing. The first `kept_rows`
  // rows of `xres` floats already there are kept (a recovered render goes
  // on after them) and anything after them is dropped. Throws rad::IoError
  // when the file cannot be opened or written, and rad::FormatError when it
  // holds fewer than `kept_rows` rows.
  DepthWriter(const std::string& path, int xres, int kept_rows);
  ~DepthWriter();
  DepthWriter(const DepthWriter&) = delete;
  DepthWriter& operator=(const DepthWriter&) = delete;

  // Appends `count` rows of xres values. Throws rad::IoError.
  void writeRows(const float* rows, int count);
  // Closes the file, reporting a failure (the destructor closes silently).
  void close();

 private:
  std::string path_;
  int xres_;
  int fd_ = -1;
};

}  // namespace engine
