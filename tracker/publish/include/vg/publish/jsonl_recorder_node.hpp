#pragma once
// The Vision Graph's JSONL record output (docs/design.md 6): one line per sample, each line on
// disk when write() returns, so a crash leaves a valid record up to the last sample.
// An invalid sample is not recorded: it is counted (rejected()) and the node goes on; an I/O
// error (disk full, ...) ends the node in state Failed with the file's name in the message.
// At a stop it still records what is already queued at its input (e.g. the tracker's final
// status report). append() adds a sample from any thread, also after the graph has stopped.
#include <filesystem>
#include <mutex>
#include <string>

#include "vg/graph/writer.hpp"
#include "vg/publish/publish_counters.hpp"
#include "vg/publish/sample_batch.hpp"
#include "vg/record/jsonl_writer.hpp"

namespace vg::publish {

template <class Item>
class BasicJsonlRecorderNode final : public graph::Writer<Item> {
 public:
  // Opens (truncates) the file now: throws std::system_error naming it if that fails.
  BasicJsonlRecorderNode(std::string name, const std::filesystem::path& path);

  // Thread-safe: one line, between two of the graph's lines. An invalid sample is counted
  // as rejected; an I/O error throws std::system_error naming the file.
  void append(const record::Sample& sample);

  const PublishCounters& counters() const noexcept { return counters_; }
  const std::filesystem::path& path() const noexcept { return writer_.path(); }

 protected:
  void write(const Item& item) override;
  void flush() override;

 private:
  std::mutex mutex_;  // append() runs on the node's thread and on others
  record::JsonlWriter writer_;
  PublishCounters counters_;
};

using JsonlRecorderNode = BasicJsonlRecorderNode<record::Sample>;
using JsonlBatchRecorderNode = BasicJsonlRecorderNode<SampleBatch>;

extern template class BasicJsonlRecorderNode<record::Sample>;
extern template class BasicJsonlRecorderNode<SampleBatch>;

}  // namespace vg::publish
