#pragma once
// The base of every graph node (thesis A.1): active nodes own a thread, passive nodes
// (buffers, synchronizers) run on the caller's thread.
#include <string>

#include "vg/graph/node_stats.hpp"
#include "vg/graph/node_timer.hpp"

namespace vg::graph {

enum class NodeKind { Grabber, Processor, Writer, Buffer, Synchronizer };

const char* to_string(NodeKind kind) noexcept;

class Node {
 public:
  explicit Node(std::string name);
  virtual ~Node() = default;
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  const std::string& name() const noexcept { return name_; }
  virtual NodeKind kind() const noexcept = 0;
  virtual bool is_active() const noexcept { return false; }
  // Thread-safe snapshot of the node's counters and timing.
  virtual NodeStats stats() const;

 protected:
  NodeTimer& timer() noexcept { return timer_; }
  const NodeTimer& timer() const noexcept { return timer_; }

 private:
  std::string name_;
  NodeTimer timer_;
};

}  // namespace vg::graph
