#pragma once
// Opens a frame source from its URI: a registry of grabber factories keyed by scheme. A key
// is either "scheme" or "scheme:target" (e.g. "synthetic:spots"); the more specific key wins,
// so another module can add "v4l2" or "synthetic:NAME" next to the built-in ones:
//   auto reg = vg::io::SourceRegistry::with_builtins();
//   reg.add("v4l2", [](const vg::io::SourceSpec& s) { return vg::io::OpenedSource{...}; });
//   vg::io::OpenedSource src = reg.open("dir/%05d.png");
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "vg/core/frame.hpp"
#include "vg/graph/grabber.hpp"
#include "vg/io/source_uri.hpp"

namespace vg::io {

using FrameGrabber = graph::Grabber<Frame>;

struct OpenedSource {
  std::unique_ptr<FrameGrabber> grabber;
  // Live sources drop to the newest frame (feed them into a QuickBuffer); file-like sources
  // deliver every frame and end (feed them into a blocking QueueBuffer).
  bool live{false};
  std::string description;  // for logs, e.g. "image sequence dir/%05d.png (120 frames)"
  // The files the source reads (a video file, every image of a sequence, a V4L2 device), so
  // that a tool can refuse outputs that would replace them; empty for generated sources.
  std::vector<std::string> files;
  // Whether the frames' stamps are the monotonic clock read as they are captured (a live
  // source), so that now - stamp is a latency; a file-like source's stamps are recorded ones or
  // its frame index over a rate (frame_stamps.hpp), and measure no latency.
  bool stamps_are_now{false};
};

using SourceFactory = std::function<OpenedSource(const SourceSpec&)>;

class SourceRegistry {
 public:
  // Built-ins: "file" (VideoFileGrabber), "images" (ImageSequenceGrabber) and
  // "synthetic:spots" (SpotsGrabber). `file_fps`: the rate videos and plain image sequences are
  // stamped at (0: a video's own rate, 30 for an image sequence; frame_stamps.hpp).
  static SourceRegistry with_builtins(double file_fps = 0.0);

  // Adds or replaces the factory for key ("scheme" or "scheme:target").
  void add(std::string key, SourceFactory factory);
  bool has(std::string_view key) const;
  std::vector<std::string> keys() const;
  std::vector<std::string> schemes() const;  // the part of each key before ':'

  // Throws SourceError: unknown scheme (listing the known ones), or whatever the factory throws.
  OpenedSource open(std::string_view uri) const;
  OpenedSource open(const SourceSpec& spec) const;

 private:
  std::map<std::string, SourceFactory, std::less<>> factories_;
};

}  // namespace vg::io
