#include "vg/graph/active_node.hpp"

#include <stdexcept>

#include "vg/graph/ports.hpp"
#include "vg/graph/synchronizer.hpp"

namespace vg::graph {

const char* to_string(NodeState state) noexcept {
  switch (state) {
    case NodeState::Idle:
      return "idle";
    case NodeState::Running:
      return "running";
    case NodeState::Finished:
      return "finished";
    case NodeState::Stopped:
      return "stopped";
    case NodeState::Failed:
      return "failed";
  }
  return "?";
}

ActiveNode::~ActiveNode() {
  request_stop();
  join();
}

void ActiveNode::start() {
  std::lock_guard l(control_m_);
  if (state_.load() != NodeState::Idle || thread_.joinable())
    throw std::logic_error(name() + ": node already started");
  check_connected();
  state_.store(NodeState::Running, std::memory_order_release);
  thread_ = std::jthread([this](std::stop_token st) { run(std::move(st)); });
  if (stop_before_start_) thread_.request_stop();
}

void ActiveNode::check_connected() const {
  for (const PortBase* p : ports_)
    if (p->is_input() && !p->connected())
      throw std::logic_error(name() + ": an input port is not connected");
}

void ActiveNode::request_stop() noexcept {
  {
    std::lock_guard l(control_m_);
    if (thread_.joinable())
      thread_.request_stop();
    else
      stop_before_start_ = true;
  }
  on_stop_requested();
}

void ActiveNode::join() {
  std::jthread t;
  {
    std::lock_guard l(control_m_);
    t = std::move(thread_);
  }
  if (t.joinable()) t.join();
}

bool ActiveNode::done() const noexcept {
  const NodeState s = state();
  return s == NodeState::Finished || s == NodeState::Stopped || s == NodeState::Failed;
}

std::exception_ptr ActiveNode::error() const {
  std::lock_guard l(control_m_);
  return error_;
}

std::string ActiveNode::error_message() const {
  std::exception_ptr e = error();
  if (!e) return {};
  try {
    std::rethrow_exception(e);
  } catch (const std::exception& ex) {
    return ex.what();
  } catch (...) {
    return "unknown exception";
  }
}

void ActiveNode::sync_with(Synchronizer& sync) {
  if (sync_) throw std::logic_error(name() + ": already synchronised");
  sync_ = &sync;
  sync.add_participant();
}

void ActiveNode::set_exit_callback(std::function<void(ActiveNode&)> callback) {
  on_exit_ = std::move(callback);
}

std::vector<const Node*> ActiveNode::upstream_buffers() const {
  std::vector<const Node*> out;
  for (const PortBase* p : ports_)
    if (p->is_input())
      for (const Node* b : p->buffers()) out.push_back(b);
  return out;
}

std::vector<const Node*> ActiveNode::downstream_buffers() const {
  std::vector<const Node*> out;
  for (const PortBase* p : ports_)
    if (!p->is_input())
      for (const Node* b : p->buffers()) out.push_back(b);
  return out;
}

void ActiveNode::release_ports() noexcept {
  for (PortBase* p : ports_) p->release();
  if (sync_) sync_->drop_participant();
  sync_ = nullptr;
}

void ActiveNode::run(std::stop_token st) {
  token_ = std::move(st);
  std::exception_ptr failure;
  try {
    on_start();
    while (!token_.stop_requested()) {
      step_wait_ns_ = 0;
      const Nanos t0 = monotonic_now_ns();
      const bool more = step();
      const Nanos t1 = monotonic_now_ns();
      if (!more) break;
      timer().record_iteration(t1 - t0 - step_wait_ns_, t1);
      if (sync_ && !sync_->arrive_and_wait(token_)) break;
    }
  } catch (...) {
    failure = std::current_exception();
  }
  try {
    on_finish();
  } catch (...) {
    if (!failure) failure = std::current_exception();  // the first failure is the one reported
  }
  release_ports();
  NodeState end = token_.stop_requested() ? NodeState::Stopped : NodeState::Finished;
  if (failure) {
    std::lock_guard l(control_m_);
    error_ = failure;
    end = NodeState::Failed;
  }
  state_.store(end, std::memory_order_release);
  if (on_exit_) on_exit_(*this);
}

}  // namespace vg::graph
