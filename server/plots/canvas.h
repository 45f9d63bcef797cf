// One PNG page drawn with PLplot's cairo driver: white background, black axes, a fixed palette of
// line colours and a perceptually ordered colour map (viridis' end points and middle) for fields.
// PLplot keeps its streams in global state and is not thread-safe: a Canvas holds one process-wide
// mutex from construction to destruction, so service workers finishing together draw in turn.
#pragma once

#include <filesystem>
#include <memory>
#include <mutex>

class plstream;

namespace slopesph::plots {

struct PageSize {
  int width_px = 1200;
  int height_px = 600;
};

// Colour map 0 indices (PLplot's "col0"): the page and then lines, in the order series take them.
enum Colour : int {
  kWhite = 0,
  kBlack = 1,
  kGrey = 2,
  kFirstSeriesColour = 3,  // kSeriesColours distinct, readable line colours follow
};
inline constexpr int kSeriesColours = 10;

class Canvas {
 public:
  // Opens `png` for writing a page of `size`. Throws std::runtime_error when PLplot has no
  // pngcairo device (plplot-driver-cairo missing), checked first: PLplot would exit the process.
  Canvas(const std::filesystem::path& png, PageSize size);
  ~Canvas();  // ends the stream: the file is complete after it
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  plstream& pls() { return *stream_; }
  // Line colour i of the palette, cycling.
  void series_colour(std::size_t i);
  // Character height, relative to PLplot's default.
  void text_scale(double scale);

 private:
  std::unique_lock<std::mutex> lock_;
  std::unique_ptr<plstream> stream_;
};

}  // namespace slopesph::plots
