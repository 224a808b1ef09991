#include "vg/io/source_registry.hpp"

#include <charconv>
#include <set>
#include <sstream>

#include "vg/io/image_sequence_grabber.hpp"
#include "vg/io/source_error.hpp"
#include "vg/io/spots_grabber.hpp"
#include "vg/io/video_file_grabber.hpp"

namespace vg::io {

namespace {

template <class Number>
Number parse_number(const SourceSpec& spec, const std::string& key, const std::string& text) {
  Number value{};
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc{} || ptr != end || text.empty())
    throw SourceError("source '" + spec.uri + "': parameter " + key + "='" + text +
                      "' is not a valid number");
  return value;
}

OpenedSource open_spots(const SourceSpec& spec) {
  SpotsOptions o;
  for (const auto& [key, value] : spec.params) {
    if (key == "w")
      o.width = parse_number<int>(spec, key, value);
    else if (key == "h")
      o.height = parse_number<int>(spec, key, value);
    else if (key == "n")
      o.spots = parse_number<int>(spec, key, value);
    else if (key == "r")
      o.radius_px = parse_number<double>(spec, key, value);
    else if (key == "frames")
      o.frames = parse_number<std::int64_t>(spec, key, value);
    else if (key == "fps")
      o.fps = parse_number<double>(spec, key, value);
    else if (key == "seed")
      o.seed = parse_number<std::uint32_t>(spec, key, value);
    else if (key == "noise")
      o.noise_sigma = parse_number<double>(spec, key, value);
    else
      throw SourceError("source '" + spec.uri + "': unknown parameter '" + key +
                        "' (known: w, h, n, r, frames, fps, seed, noise)");
  }
  std::unique_ptr<SpotsGrabber> g;
  try {
    g = std::make_unique<SpotsGrabber>(o);
  } catch (const std::invalid_argument& e) {
    throw SourceError("source '" + spec.uri + "': " + e.what());
  }
  OpenedSource out;
  out.live = o.fps > 0.0;
  out.stamps_are_now = out.live;
  out.description = "synthetic spots " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                    ", " + std::to_string(o.spots) + " spots, seed " + std::to_string(o.seed) +
                    (o.frames ? ", " + std::to_string(o.frames) + " frames" : ", endless") +
                    (out.live ? ", " + std::to_string(o.fps) + " fps" : ", unpaced");
  out.grabber = std::move(g);
  return out;
}

std::string rate_text(double fps) {
  std::ostringstream os;
  os << fps;
  return os.str();
}

OpenedSource open_file(const SourceSpec& spec, double fps) {
  auto g = std::make_unique<VideoFileGrabber>(spec.target, "video-file", fps);
  OpenedSource out;
  out.description = "video file " + spec.target + ", stamped at " + rate_text(g->fps()) + " fps";
  out.files = {spec.target};
  out.grabber = std::move(g);
  return out;
}

OpenedSource open_images(const SourceSpec& spec, double fps) {
  auto g = std::make_unique<ImageSequenceGrabber>(spec.target, CorruptFrame::Stop, "image-sequence",
                                                  fps);
  OpenedSource out;
  out.description = "image sequence " + spec.target + " (" + std::to_string(g->length()) +
                    " frames from number " + std::to_string(g->first_number()) + ", " +
                    (g->recorded() ? "a recording: its recorded stamps"
                                   : "stamped at " + rate_text(g->fps()) + " fps") +
                    ")";
  for (std::int64_t i = 0; i < g->length(); ++i)
    out.files.push_back(g->file_for(g->first_number() + static_cast<int>(i)));
  out.grabber = std::move(g);
  return out;
}

}  // namespace

SourceRegistry SourceRegistry::with_builtins(double file_fps) {
  SourceRegistry r;
  r.add("file", [file_fps](const SourceSpec& spec) { return open_file(spec, file_fps); });
  r.add("images", [file_fps](const SourceSpec& spec) { return open_images(spec, file_fps); });
  r.add("synthetic:spots", open_spots);
  return r;
}

void SourceRegistry::add(std::string key, SourceFactory factory) {
  if (key.empty() || !factory)
    throw std::invalid_argument("SourceRegistry::add: empty key or factory");
  factories_[std::move(key)] = std::move(factory);
}

bool SourceRegistry::has(std::string_view key) const {
  return factories_.find(key) != factories_.end();
}

std::vector<std::string> SourceRegistry::keys() const {
  std::vector<std::string> out;
  for (const auto& [k, f] : factories_) out.push_back(k);
  return out;
}

std::vector<std::string> SourceRegistry::schemes() const {
  std::set<std::string> s;
  for (const auto& [k, f] : factories_) s.insert(k.substr(0, k.find(':')));
  return {s.begin(), s.end()};
}

OpenedSource SourceRegistry::open(std::string_view uri) const {
  return open(parse_source_uri(uri, schemes()));
}

OpenedSource SourceRegistry::open(const SourceSpec& spec) const {
  auto it = factories_.find(spec.scheme + ":" + spec.target);
  if (it == factories_.end()) it = factories_.find(spec.scheme);
  if (it == factories_.end()) {
    std::string known;
    for (const auto& [k, f] : factories_)
      if (k.rfind(spec.scheme + ":", 0) == 0) known += (known.empty() ? "" : ", ") + k;
    if (!known.empty())
      throw SourceError("unknown " + spec.scheme + " source '" + spec.target + "' in '" + spec.uri +
                        "' (known: " + known + ")");
    std::string all;
    for (const std::string& s : schemes()) all += (all.empty() ? "" : ", ") + s;
    throw SourceError("unknown source scheme '" + spec.scheme + "' in '" + spec.uri +
                      "' (known: " + all + ")");
  }
  OpenedSource out = it->second(spec);
  if (!out.grabber) throw SourceError("source '" + spec.uri + "': factory returned no grabber");
  return out;
}

}  // namespace vg::io
