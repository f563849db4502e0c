#pragma once
// One input of pcomb: its header read as pcomb reads it (format, exposure,
// colour correction, pixel aspect, view, float matrix size and components),
// and the window of scanlines around the current one that ri(n, dx, dy)
// reads (pcomb's 127 lines: 64 below the current one, 62 above).
#include <cstdio>
#include <functional>
#include <memory>
#include <string_view>
#include <optional>
#include <string>
#include <vector>

#include "rad/byte_io.h"
#include "rad/color.h"
#include "rad/resolution.h"
#include "rad/view.h"

namespace pcomb {

inline constexpr int kWindow = 127;
inline constexpr int kMiddle = (kWindow - 1) / 2 + 1;  // the current line's place

// What the inputs' headers share: the picture format found so far (pcomb
// keeps the first one that matches "32-bit_rle_???e").
struct FormatState {
  std::string format;  // "" until an input names one
  bool mismatch = false;
};

class InputPicture {
 public:
  // Opens the input ("-": `standard_input`; "!command": a pipe from it) and
  // reads its header. Lines to echo (pcomb's header) are appended to
  // `echo`, each with a tab, after "name:\n", when echo_header.
  InputPicture(const std::string& name, bool original, const float coef[3], std::FILE* standard_input,
               FormatState& format, bool echo_header, std::string& echo,
               const std::function<void(std::string_view)>& warn);
  ~InputPicture();
  InputPicture(const InputPicture&) = delete;
  InputPicture& operator=(const InputPicture&) = delete;

  const std::string& name() const { return name_; }
  int scanLength() const { return resolution_.scanLength(); }
  int numScans() const { return resolution_.numScans(); }
  const rad::Resolution& resolution() const { return resolution_; }
  // The view when the header gives a valid one.
  const std::optional<rad::ViewFrame>& view() const { return frame_; }
  const std::optional<rad::View>& viewOptions() const { return view_; }
  const rad::Color& exposure() const { return exposure_; }
  double pixelAspect() const { return pixel_aspect_; }

  // Makes the window for scanlines of `length` pixels.
  void allocateWindow(int length);
  // Moves the window one line down: the oldest line becomes the newest, read
  // from the input when `read` (else left as it was, below the picture).
  void advance(bool read);
  // Window line j (0: the newest, lowest; kMiddle: the current one).
  const rad::Color* line(int j) const { return window_[(head_ + j) % kWindow].data(); }

 private:
  void readLine(rad::Color* pixels);

  std::string name_;
  std::FILE* stream_ = nullptr;
  bool is_pipe_ = false;
  std::unique_ptr<rad::ByteInput> in_;
  int components_ = 0;  // 0: a Radiance picture; 1 or 3: a float matrix
  rad::Resolution resolution_;
  std::optional<rad::View> view_;
  std::optional<rad::ViewFrame> frame_;
  rad::Color coef_;
  rad::Color exposure_{1, 1, 1};
  double pixel_aspect_ = 1.0;
  std::vector<std::vector<rad::Color>> window_;
  int head_ = 0;
  int scan_ = 0;  // scanlines read
  std::vector<rad::Rgbe> rgbe_;
  std::vector<float> floats_;
};

}  // namespace pcomb
