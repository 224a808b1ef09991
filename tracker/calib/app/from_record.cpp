#include "from_record.hpp"

#include <cstdio>
#include <iostream>
#include <memory>

#include "vg/calib/pattern_views.hpp"
#include "vg/calib/self_calibration.hpp"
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
  calib::SelfCalibrationRules rules;
  rules.min_views = o.min_views;
  rules.min_cells = o.min_cells;
  rules.max_views = o.max_views;
  rules.options = o.options;
  const calib::PatternCalibration c = calib::self_calibrate(collector, rules);
  if (c.views_dropped) {
    std::cerr << "vg-calibrate: " << c.views_dropped << " of " << c.views_used + c.views_dropped
              << " views fitted much worse than the others (3x the median) were dropped\n";
  }
  return c.result;
}

}  // namespace vg::calib_app
