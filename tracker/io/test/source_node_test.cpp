#include "vg/io/source_node.hpp"

#include <gtest/gtest.h>

#include "vg/graph/graph.hpp"
#include "vg/io/source_error.hpp"

namespace vg::io {
namespace {

struct IndexSink final : graph::Writer<Frame> {
  using Writer::Writer;
  std::vector<std::int64_t> indices;
  void write(const Frame& f) override { indices.push_back(f.index); }
};

TEST(AddSource, FileLikeSourcesGetABlockingQueueAndLoseNoFrame) {
  graph::NodeManager m;
  SourceNodes s = add_source(
      m, SourceRegistry::with_builtins().open("synthetic:spots?frames=50&fps=0&w=64&h=48&r=2"));
  EXPECT_FALSE(s.live);
  EXPECT_NE(dynamic_cast<graph::QueueBuffer<Frame>*>(&s.frames), nullptr);
  auto& w = m.make<IndexSink>("sink");
  graph::connect(s.frames, w.input);
  EXPECT_EQ(m.run().outcome, graph::GraphOutcome::Finished);
  ASSERT_EQ(w.indices.size(), 50u);
  EXPECT_EQ(w.indices.back(), 49);
  EXPECT_EQ(s.frames.stats().dropped, 0u);
}

TEST(AddSource, LiveSourcesGetAQuickBuffer) {
  graph::NodeManager m;
  SourceNodes s = add_source(m, SourceRegistry::with_builtins().open("synthetic:spots?fps=200"));
  EXPECT_TRUE(s.live);
  EXPECT_NE(dynamic_cast<graph::QuickBuffer<Frame>*>(&s.frames), nullptr);
  EXPECT_THROW(add_source(m, OpenedSource{}), SourceError);
}

}  // namespace
}  // namespace vg::io
