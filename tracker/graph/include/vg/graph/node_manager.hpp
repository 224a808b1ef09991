#pragma once
// NodeManager (thesis A.2): owns and registers the nodes of a graph, starts the active nodes
// consumers first (so no producer fills a buffer nobody reads yet), stops them in the reverse
// order (producers first), and reports how the graph ended.
//
// Order: from the connections, node A comes before node B when A writes a buffer B reads
// (registration order breaks ties and cycles). wait() returns when every active node has ended
// (end of stream propagated through the graph), when stop was requested (request_stop(), or
// SIGINT/SIGTERM after stop_on_signals()), or when a node fails: the rest are then stopped and
// joined, and the failure is in the result, not thrown on the node's thread.
//
// A failing processing node (one with inputs) stops the graph at once. A failing source (no
// inputs: a camera that vanished, a corrupt file) first lets the graph drain: its outputs are
// closed like at end of stream, every other source is asked to stop, and what is already queued
// flows on to the sinks; the graph stops when every node has ended, at a second failure, at a
// stop request, or after the drain timeout (a node that does not end by end of stream, e.g. in
// a cycle), whichever comes first.
#include <chrono>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "vg/graph/active_node.hpp"
#include "vg/graph/node.hpp"
#include "vg/graph/stop_signals.hpp"

namespace vg::graph {

enum class GraphOutcome { Finished, Stopped, Failed };
const char* to_string(GraphOutcome outcome) noexcept;

struct GraphResult {
  GraphOutcome outcome{GraphOutcome::Finished};
  int signal{0};             // SIGINT/SIGTERM that stopped it, 0 otherwise
  std::string failed_node;   // first node that failed
  std::string message;       // its exception's what()
  std::exception_ptr error;  // its exception
  bool ok() const noexcept { return outcome != GraphOutcome::Failed; }
  void rethrow_if_failed() const {
    if (error) std::rethrow_exception(error);
  }
};

class NodeManager {
 public:
  NodeManager() = default;
  // Stops and joins every active node, then destroys the nodes in reverse registration order.
  ~NodeManager();
  NodeManager(const NodeManager&) = delete;
  NodeManager& operator=(const NodeManager&) = delete;

  template <class N, class... Args>
  N& make(Args&&... args) {
    return adopt(std::make_unique<N>(std::forward<Args>(args)...));
  }
  template <class N>
  N& adopt(std::unique_ptr<N> node) {
    N& ref = *node;
    add(std::unique_ptr<Node>(std::move(node)));
    return ref;
  }

  // Starts every active node, consumers first. Throws std::logic_error if already started or
  // if a node has an unconnected input (then no node is started).
  void start();
  // Any thread (also from a signal watcher); wait() then stops the graph.
  void request_stop() noexcept;
  // Blocks until the graph ends (see above); stops and joins everything before returning.
  GraphResult wait();
  // As wait(), but gives up after timeout (nullopt: the graph still runs).
  std::optional<GraphResult> wait_for(std::chrono::milliseconds timeout);
  GraphResult run() {
    start();
    return wait();
  }
  // Stops the active nodes in reverse start order and joins each. Idempotent.
  void stop();

  // How long a failing source lets the graph drain (see above). Default 2 s.
  void set_drain_timeout(std::chrono::milliseconds timeout);

  // SIGINT/SIGTERM request a stop (the handler only writes to a self-pipe).
  void stop_on_signals();

  std::vector<NodeStats> stats() const;
  const std::vector<ActiveNode*>& start_order() const noexcept { return start_order_; }
  const std::vector<std::unique_ptr<Node>>& nodes() const noexcept { return nodes_; }

 private:
  void add(std::unique_ptr<Node> node);
  void on_node_exit(ActiveNode& node);
  bool ended_locked() const;
  // Waits with m_ held until the graph has ended (true) or `deadline` passed (false); stops
  // the other sources when a source has failed.
  bool wait_locked(std::unique_lock<std::mutex>& l,
                   std::optional<std::chrono::steady_clock::time_point> deadline);
  GraphResult result_locked() const;

  std::vector<std::unique_ptr<Node>> nodes_;
  std::vector<ActiveNode*> start_order_;
  std::unique_ptr<StopSignals> signals_;
  mutable std::mutex m_;
  std::condition_variable cv_;
  std::size_t exited_{0};
  std::size_t active_count_{0};
  bool started_{false};
  bool stop_requested_{false};
  int signal_{0};
  ActiveNode* first_failed_{nullptr};
  // Draining after a source failed: the nodes without inputs, whether they were asked to stop,
  // failures so far, and when the drain gives up.
  std::vector<ActiveNode*> sources_;
  bool draining_{false};
  bool sources_stopped_{false};
  int failures_{0};
  std::chrono::milliseconds drain_timeout_{2000};
  std::chrono::steady_clock::time_point drain_deadline_{};
};

}  // namespace vg::graph
