#pragma once
// An active node (thesis A.1, A.3) owns a std::jthread that calls step() until end of stream,
// a stop request, or an exception. An exception thrown by step() ends the node in state
// Failed and is kept (error()), never reaching std::terminate; a NodeManager then stops the
// graph and reports it. At exit the node closes its output ports (downstream sees end of
// stream after draining) and disconnects its input ports.
#include <atomic>
#include <exception>
#include <functional>
#include <mutex>
#include <stop_token>
#include <string>
#include <thread>
#include <vector>

#include "vg/core/clock.hpp"
#include "vg/graph/detail/wakeup.hpp"
#include "vg/graph/node.hpp"

namespace vg::graph {

class Synchronizer;
class PortBase;

enum class NodeState {
  Idle,      // not started
  Running,   //
  Finished,  // reached end of stream
  Stopped,   // stop requested
  Failed     // step() threw; see error()
};

const char* to_string(NodeState state) noexcept;

class ActiveNode : public Node {
 public:
  using Node::Node;
  // Requests stop and joins. Owners (NodeManager) stop and join before destroying, so that no
  // step() of a derived class runs while it is being destroyed.
  ~ActiveNode() override;

  bool is_active() const noexcept override { return true; }

  // Launches the node's thread. Throws std::logic_error if already started or if an input
  // port is not connected (an unconnected output is allowed: its items go nowhere).
  void start();
  // Throws std::logic_error naming the node if an input port is not connected.
  void check_connected() const;
  // Any thread, any time, idempotent.
  void request_stop() noexcept;
  void join();
  NodeState state() const noexcept { return state_.load(std::memory_order_acquire); }
  bool done() const noexcept;  // Finished, Stopped or Failed
  std::exception_ptr error() const;
  std::string error_message() const;  // what() of the exception, "" if none

  // After every step the node waits at the synchronizer for its other participants.
  void sync_with(Synchronizer& sync);

  // Called on the node's thread as its very last action (used by NodeManager).
  void set_exit_callback(std::function<void(ActiveNode&)> callback);

  // The buffers this node reads from / writes to (for ordering by NodeManager).
  std::vector<const Node*> upstream_buffers() const;
  std::vector<const Node*> downstream_buffers() const;

 protected:
  // One iteration. false: end of stream (or an input/output gave up because of a stop).
  virtual bool step() = 0;
  // On the node's thread, before the first and after the last step (also after a failure).
  virtual void on_start() {}
  virtual void on_finish() {}
  // On the thread that requests the stop: unblock a blocking device call if there is one.
  virtual void on_stop_requested() noexcept {}

  // The running thread's stop token (valid on the node's own thread).
  const std::stop_token& stop_token() const noexcept { return token_; }
  bool stop_requested() const noexcept { return token_.stop_requested(); }

 private:
  template <class>
  friend class InputPort;
  template <class>
  friend class OutputPort;
  friend class Processor;

  void register_port(PortBase* port) { ports_.push_back(port); }
  void add_wait_ns(Nanos ns) noexcept { step_wait_ns_ += ns; }
  NodeTimer& port_timer() noexcept { return timer(); }
  void run(std::stop_token st);
  void release_ports() noexcept;

  std::vector<PortBase*> ports_;
  Synchronizer* sync_{nullptr};
  std::function<void(ActiveNode&)> on_exit_;
  std::stop_token token_;
  Nanos step_wait_ns_{0};
  detail::Wakeup wakeup_;  // poked by input buffers once watched (Processor::wait_any)
  std::atomic<NodeState> state_{NodeState::Idle};
  mutable std::mutex control_m_;  // guards thread_, error_, stop_before_start_
  std::exception_ptr error_;
  bool stop_before_start_{false};
  std::jthread thread_;
};

}  // namespace vg::graph
