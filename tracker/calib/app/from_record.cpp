#include "from_record.hpp"

#include <cstdio>
#include <iostream>
#include <memory>

#include "vg/calib/pattern_views.hpp"
#include "vg/graph/graph.hpp"
#include "vg/identify/pattern.hpp"
#include "vg/io/io.hpp"

namespace vg::calib_app {
namespace {

// Hands every frame to the collector, on the graph's writer thread; progress on stderr.
class ViewSink final : public graph::Writer<Frame> {
 public:
  ViewSink(calib::PatternViewCollector& collector) : Writer("views"), collector_(collector) {}

 protected:
  void write(const Frame& f) override {
    collector_.add(f);
    if (collector_.frames_seen() % 100 == 0) {
      std::cerr << "vg-calibrate: " << collector_.frames_seen() << " frames, "
                << collector_.views().size() << " views of the pattern\n";
    }
  }

 private:
  calib::PatternViewCollector& collector_;
};

void collect(const std::string& source, calib::PatternViewCollector& collector) {
  io::OpenedSource opened = io::SourceRegistry::with_builtins().open(source);
  std::cerr << "vg-calibrate: reading " << opened.description << '\n';
  graph::NodeManager m;
  auto& g = m.adopt(std::move(opened.grabber));
  auto& q = m.make<graph::QueueBuffer<Frame>>("frames", graph::QueueOptions{.capacity = 4});
  auto& sink = m.make<ViewSink>(collector);
  graph::connect(g.output, q);
  graph::connect(q, sink.input);
  m.run().rethrow_if_failed();
}

}  // namespace

calib::CalibrationResult calibrate_from_record(const FromRecordOptions& o) {
  identify::Pattern pattern =
      o.device_file.empty() ? identify::default_pattern() : identify::load_pattern(o.device_file);
  calib::PatternViewCollector collector(std::move(pattern), o.fov_deg);
  collect(o.source, collector);
  const auto& cov = collector.coverage();
  std::cerr << "vg-calibrate: " << collector.frames_seen() << " frames, "
            << collector.views().size() << " views of the pattern; image coverage ("
            << cov.cells_covered() << " of " << calib::kCoverageCols * calib::kCoverageRows
            << " cells):\n"
            << cov.picture();
  if (static_cast<int>(collector.views().size()) < o.min_views) {
    throw calib::CalibrationError("only " + std::to_string(collector.views().size()) +
                                  " frames show the whole pattern (" + std::to_string(o.min_views) +
                                  " needed): move the 6-DOF mouse through the field of view, "
                                  "turned in several directions");
  }
  if (cov.cells_covered() < o.min_cells) {
    throw calib::CalibrationError(
        "the pattern covered " + std::to_string(cov.cells_covered()) + " of the image's " +
        std::to_string(calib::kCoverageCols * calib::kCoverageRows) + " cells (" +
        std::to_string(o.min_cells) +
        " needed): the lens cannot be estimated where the pattern never went; move it closer to "
        "the image's sides and corners");
  }
  const calib::PatternCalibration c = calib::calibrate_from_views(
      collector.select(static_cast<std::size_t>(o.max_views)), collector.image_size(), o.options,
      static_cast<std::size_t>(o.min_views));
  if (c.views_dropped) {
    std::cerr << "vg-calibrate: " << c.views_dropped << " of " << c.views_used + c.views_dropped
              << " views fitted much worse than the others (3x the median) were dropped\n";
  }
  return c.result;
}

}  // namespace vg::calib_app
