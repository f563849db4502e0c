#include "pcomb/input.h"

#include <cstdlib>
#include <cstring>
#include <stdio.h>

#include "rad/error.h"
#include "rad/header.h"
#include "rad/scanline.h"

namespace pcomb {

namespace {

constexpr const char* kPictureFormats = "32-bit_rle_???e";

// Shell-style matching of '?' and '*' (Radiance's globmatch, enough for
// format names).
bool globMatch(const char* pattern, const char* text) {
  for (; *pattern != '\0'; ++pattern, ++text) {
    if (*pattern == '*') {
      for (const char* t = text;; ++t) {
        if (globMatch(pattern + 1, t)) return true;
        if (*t == '\0') return false;
      }
    }
    if (*text == '\0' || (*pattern != '?' && *pattern != *text)) return false;
  }
  return *text == '\0';
}

// The value after `prefix` when the line starts with it.
const char* valueAfter(const std::string& line, const char* prefix) {
  const size_t n = std::strlen(prefix);
  if (line.compare(0, n, prefix) != 0) return nullptr;
  return line.c_str() + n;
}

std::string trimmed(const char* s) {
  while (*s == ' ' || *s == '\t') ++s;
  std::string v(s);
  while (!v.empty() && (v.back() == ' ' || v.back() == '\t' || v.back() == '\r' || v.back() == '\n')) v.pop_back();
  return v;
}

}  // namespace

InputPicture::InputPicture(const std::string& name, bool original, const float coef[3], std::FILE* standard_input,
                           FormatState& format, bool echo_header, std::string& echo,
                           const std::function<void(std::string_view)>& warn)
    : coef_(coef[0], coef[1], coef[2]) {
  if (name == "-") {
    name_ = "<stdin>";
    stream_ = standard_input;
  } else if (!name.empty() && name[0] == '!') {
    name_ = "<Command>";
    stream_ = ::popen(name.c_str() + 1, "r");
    is_pipe_ = true;
    if (stream_ == nullptr) throw rad::IoError(rad::FileLoc{name}, "cannot run");
  } else {
    name_ = name;
    stream_ = std::fopen(name.c_str(), "rb");
    if (stream_ == nullptr) throw rad::IoError(rad::FileLoc{name}, std::strerror(errno));
  }
  in_ = std::make_unique<rad::ByteInput>(stream_, name_);
  if (echo_header) echo += name_ + ":\n";
  const rad::Header header = rad::readHeader(*in_);
  int float_state = -1;  // pcomb's infloat: -1, times NCOMP, negated by FORMAT=float
  int rows = 0;
  int columns = 0;
  int wrong_format = 0;
  rad::View view;
  bool got_view = false;
  for (const std::string& line : header.lines) {
    if (line.compare(0, 2, "#?") == 0) continue;
    if (const char* v = valueAfter(line, "FORMAT=")) {
      const std::string f = trimmed(v);
      const std::string pattern = format.format.empty() ? kPictureFormats : format.format;
      if (globMatch(pattern.c_str(), f.c_str())) {
        wrong_format = 0;
        format.format = f;
      } else if (f == "float") {
        float_state = -float_state;
      } else {
        wrong_format = globMatch(kPictureFormats, f.c_str()) ? 1 : -1;
      }
      continue;
    }
    if (const char* v = valueAfter(line, "BigEndian=")) {
      if (std::atoi(v) != 0) throw rad::FormatError(rad::FileLoc{name_}, "unsupported input byte ordering");
      continue;
    }
    if (const char* v = valueAfter(line, "NROWS=")) {
      rows = std::atoi(v);
      continue;
    }
    if (const char* v = valueAfter(line, "NCOLS=")) {
      columns = std::atoi(v);
      continue;
    }
    if (const char* v = valueAfter(line, "NCOMP=")) float_state *= std::atoi(v);
    const char* exposure = valueAfter(line, "EXPOSURE=");
    const char* correction = valueAfter(line, "COLORCORR=");
    if (original) {
      // Undo the exposure: the coefficient divides by it.
      if (exposure != nullptr) {
        const double d = 1. / std::atof(exposure);
        for (int i = 0; i < 3; ++i) coef_[i] = static_cast<float>(coef_[i] * d);
        continue;
      }
      if (correction != nullptr) {
        float c[3] = {1, 1, 1};
        std::sscanf(correction, "%f %f %f", &c[0], &c[1], &c[2]);
        for (int i = 0; i < 3; ++i) coef_[i] /= c[i];
        continue;
      }
    } else if (exposure != nullptr) {
      const double d = std::atof(exposure);
      for (int i = 0; i < 3; ++i) exposure_[i] = static_cast<float>(exposure_[i] * d);
    } else if (correction != nullptr) {
      float c[3] = {1, 1, 1};
      std::sscanf(correction, "%f %f %f", &c[0], &c[1], &c[2]);
      for (int i = 0; i < 3; ++i) exposure_[i] *= c[i];
    }
    if (const char* v = valueAfter(line, "PIXASPECT=")) {
      pixel_aspect_ = static_cast<float>(pixel_aspect_ * std::atof(v));
    } else if (rad::isViewLine(line) && rad::scanViewOptions(view, line) > 0) {
      got_view = true;
    }
    if (echo_header) echo += "\t" + line + "\n";
  }
  components_ = float_state <= 0 ? 0 : float_state;
  if (components_ != 0 && components_ != 1 && components_ != 3) {
    throw rad::FormatError(rad::FileLoc{name_}, "unsupported number of components");
  }
  if (wrong_format < 0) throw rad::FormatError(rad::FileLoc{name_}, "not a Radiance picture or float matrix");
  if (wrong_format > 0 && warn) warn(name_ + ": warning -- incompatible picture format");
  if (got_view) {
    try {
      frame_ = rad::setupView(view);
      view_ = view;
    } catch (const rad::FormatError&) {
    }
  }
  if (components_ != 0 && rows > 0 && columns > 0) {
    resolution_.xres = columns;
    resolution_.yres = rows;
  } else {
    std::string line;
    if (!in_->readLine(line, 256)) throw rad::FormatError(rad::FileLoc{name_}, "bad picture size");
    try {
      resolution_ = rad::parseResolution(line, name_);
    } catch (const rad::FormatError&) {
      throw rad::FormatError(rad::FileLoc{name_}, "bad picture size");
    }
  }
  if (resolution_.xres <= 0 || resolution_.yres <= 0 ||
      static_cast<long>(resolution_.xres) * resolution_.yres > (1L << 28)) {
    throw rad::FormatError(rad::FileLoc{name_}, "bad picture size");
  }
}

InputPicture::~InputPicture() {
  if (stream_ == nullptr) return;
  in_.reset();
  if (is_pipe_) {
    ::pclose(stream_);
  } else if (name_ != "<stdin>") {
    std::fclose(stream_);
  }
}

void InputPicture::allocateWindow(int length) {
  window_.assign(kWindow, std::vector<rad::Color>(static_cast<size_t>(length)));
}

void InputPicture::advance(bool read) {
  head_ = (head_ + kWindow - 1) % kWindow;
  if (read) readLine(window_[head_].data());
}

void InputPicture::readLine(rad::Color* pixels) {
  const int n = scanLength();
  if (components_ == 0) {
    rgbe_.resize(static_cast<size_t>(n));
    try {
      rad::readScanline(*in_, rgbe_.data(), n, scan_);
    } catch (const rad::FormatError&) {
      throw rad::FormatError(rad::FileLoc{name_}, "read error");
    }
    for (int i = 0; i < n; ++i) pixels[i] = rad::decodeRgbe(rgbe_[i]);
  } else {
    floats_.resize(static_cast<size_t>(n) * components_);
    const size_t bytes = floats_.size() * sizeof(float);
    if (in_->read(floats_.data(), bytes) != bytes) throw rad::FormatError(rad::FileLoc{name_}, "read error");
    for (int i = 0; i < n; ++i) {
      if (components_ == 1) {
        pixels[i] = rad::Color(floats_[i], floats_[i], floats_[i]);
      } else {
        pixels[i] = rad::Color(floats_[3 * i], floats_[3 * i + 1], floats_[3 * i + 2]);
      }
    }
  }
  for (int i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) pixels[i][c] *= coef_[c];
  }
  ++scan_;
}

}  // namespace pcomb
