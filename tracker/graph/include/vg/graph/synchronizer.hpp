#pragma once
// Synchronizer (thesis A.5.1): a street light for two or more nodes. Each participant reports
// with arrive_and_wait(); when all have, all are released together for their next iteration.
// A participant that ends leaves (drop_participant), so the others never wait for it.
// Active nodes join with ActiveNode::sync_with(), which reports after every step.
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <stop_token>

#include "vg/graph/node.hpp"

namespace vg::graph {

class Synchronizer final : public Node {
 public:
  using Node::Node;
  NodeKind kind() const noexcept override { return NodeKind::Synchronizer; }

  void add_participant();
  // Blocks until every participant has arrived. false if st was stopped first (the caller's
  // arrival is withdrawn).
  bool arrive_and_wait(std::stop_token st = {});
  void drop_participant();

  int participants() const;
  std::uint64_t generation() const;  // number of releases so far
  NodeStats stats() const override;

 private:
  void release_locked();

  mutable std::mutex m_;
  std::condition_variable_any cv_;
  int expected_{0};
  int arrived_{0};
  std::uint64_t generation_{0};
};

}  // namespace vg::graph
