#pragma once
// Buffered byte input and output over stdio streams, with the input's name kept
// for error messages. Pictures are read and written through these.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace rad {

class ByteInput {
 public:
  // Opens a file; "-" means standard input. Throws IoError if it cannot be opened.
  static ByteInput open(const std::string& path);
  // Reads from an already open stream, which stays open afterwards.
  ByteInput(std::FILE* stream, std::string name);
  // Reads from memory (tests, fuzzing).
  ByteInput(std::vector<uint8_t> bytes, std::string name);
  ByteInput(ByteInput&&) noexcept;
  ByteInput& operator=(ByteInput&&) = delete;
  ByteInput(const ByteInput&) = delete;
  ~ByteInput();

  const std::string& name() const { return name_; }

  // Next byte, or -1 at the end.
  int get() {
    if (pos_ == end_ && !refill()) return -1;
    return buffer_[pos_++];
  }
  // Reads up to n bytes; returns how many were read (fewer only at the end).
  size_t read(void* dst, size_t n);
  // Reads a line up to and including '\n' (or to the end). Returns false at the
  // end with nothing read. Throws FormatError if the line exceeds max_length.
  bool readLine(std::string& line, size_t max_length);
  // Bytes still to come when the input is a regular file or memory, else -1.
  int64_t remainingHint() const;
  // Everything up to the end of the input.
  std::vector<uint8_t> readRest();

 private:
  bool refill();

  std::FILE* stream_ = nullptr;
  bool owns_ = false;
  std::string name_;
  std::vector<uint8_t> buffer_;
  size_t pos_ = 0, end_ = 0;
  bool memory_ = false;
  int64_t file_size_ = -1;  // size of a regular file, for remainingHint()
  int64_t consumed_ = 0;    // bytes taken from the stream into buffer_
};

class ByteOutput {
 public:
  ByteOutput(std::FILE* stream, std::string name);
  ~ByteOutput();
  ByteOutput(const ByteOutput&) = delete;
  ByteOutput& operator=(const ByteOutput&) = delete;

  void put(uint8_t b) {
    if (buffer_.size() >= kFlushAt) flush();
    buffer_.push_back(b);
  }
  void write(const void* src, size_t n);
  void write(const std::string& s) { write(s.data(), s.size()); }
  // Writes out the buffer and the stream; throws IoError on failure.
  void flush();

 private:
  static constexpr size_t kFlushAt = 1 << 16;
  std::FILE* stream_;
  std::string name_;
  std::vector<uint8_t> buffer_;
};

// Collects output in memory (tests), or writes it to a file only when complete,
// so that a failed program leaves no partial file behind.
class MemoryOutput {
 public:
  std::vector<uint8_t> bytes;
  void write(const void* src, size_t n) {
    const auto* p = static_cast<const uint8_t*>(src);
    bytes.insert(bytes.end(), p, p + n);
  }
};

// Writes bytes to path atomically (temporary file then rename); "-" is stdout.
void writeFileAtomically(const std::string& path, const std::vector<uint8_t>& bytes);

}  // namespace rad
