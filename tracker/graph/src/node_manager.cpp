#include "vg/graph/node_manager.hpp"

#include <algorithm>
#include <stdexcept>

namespace vg::graph {

const char* to_string(GraphOutcome outcome) noexcept {
  switch (outcome) {
    case GraphOutcome::Finished:
      return "finished";
    case GraphOutcome::Stopped:
      return "stopped";
    case GraphOutcome::Failed:
      return "failed";
  }
  return "?";
}

namespace {

bool shares_buffer(const std::vector<const Node*>& a, const std::vector<const Node*>& b) {
  return std::any_of(a.begin(), a.end(),
                     [&](const Node* n) { return std::find(b.begin(), b.end(), n) != b.end(); });
}

// Active nodes in data-flow order (producers first): Kahn's algorithm on "A writes a buffer
// that B reads", registration order among the ready ones; whatever is left in a cycle follows
// in registration order.
std::vector<ActiveNode*> flow_order(const std::vector<ActiveNode*>& nodes) {
  const std::size_t n = nodes.size();
  std::vector<std::vector<std::size_t>> succ(n);
  std::vector<std::size_t> indegree(n, 0);
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b)
      if (a != b && shares_buffer(nodes[a]->downstream_buffers(), nodes[b]->upstream_buffers())) {
        succ[a].push_back(b);
        ++indegree[b];
      }
  std::vector<ActiveNode*> order;
  std::vector<bool> placed(n, false);
  for (bool progress = true; progress;) {
    progress = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (placed[i] || indegree[i] != 0) continue;
      placed[i] = true;
      progress = true;
      order.push_back(nodes[i]);
      for (std::size_t s : succ[i]) --indegree[s];
      break;  // rescan from the start: registration order among ready nodes
    }
  }
  for (std::size_t i = 0; i < n; ++i)
    if (!placed[i]) order.push_back(nodes[i]);
  return order;
}

}  // namespace

NodeManager::~NodeManager() {
  signals_.reset();
  stop();
  while (!nodes_.empty()) nodes_.pop_back();
}

void NodeManager::add(std::unique_ptr<Node> node) {
  if (!node) throw std::invalid_argument("NodeManager: null node");
  std::lock_guard l(m_);
  if (started_)
    throw std::logic_error("NodeManager: cannot add '" + node->name() + "' after start");
  nodes_.push_back(std::move(node));
}

void NodeManager::start() {
  std::vector<ActiveNode*> active;
  {
    std::lock_guard l(m_);
    if (started_) throw std::logic_error("NodeManager: already started");
    started_ = true;
    for (const auto& n : nodes_)
      if (n->is_active()) active.push_back(static_cast<ActiveNode*>(n.get()));
    active_count_ = active.size();
  }
  for (const ActiveNode* node : active) node->check_connected();  // before starting any
  std::vector<ActiveNode*> order = flow_order(active);
  std::reverse(order.begin(), order.end());  // consumers first
  start_order_ = order;
  {
    std::lock_guard l(m_);
    for (ActiveNode* node : active)
      if (node->upstream_buffers().empty()) sources_.push_back(node);
  }
  for (ActiveNode* node : start_order_) {
    node->set_exit_callback([this](ActiveNode& n) { on_node_exit(n); });
    node->start();
  }
}

void NodeManager::request_stop() noexcept {
  {
    std::lock_guard l(m_);
    stop_requested_ = true;
  }
  cv_.notify_all();
}

void NodeManager::set_drain_timeout(std::chrono::milliseconds timeout) {
  std::lock_guard l(m_);
  drain_timeout_ = timeout;
}

void NodeManager::on_node_exit(ActiveNode& node) {
  {
    std::lock_guard l(m_);
    ++exited_;
    if (node.state() == NodeState::Failed) {
      ++failures_;
      if (!first_failed_) {
        first_failed_ = &node;
        // Its outputs are closed already (the node released its ports): downstream drains.
        draining_ = std::find(sources_.begin(), sources_.end(), &node) != sources_.end();
      }
    }
  }
  cv_.notify_all();
}

bool NodeManager::ended_locked() const {
  if (exited_ >= active_count_ || stop_requested_) return true;
  if (!first_failed_) return false;
  if (!draining_ || failures_ > 1) return true;
  return sources_stopped_ && std::chrono::steady_clock::now() >= drain_deadline_;
}

bool NodeManager::wait_locked(std::unique_lock<std::mutex>& l,
                              std::optional<std::chrono::steady_clock::time_point> deadline) {
  for (;;) {
    if (ended_locked()) return true;
    if (draining_ && !sources_stopped_) {
      // The other sources end like at the end of a file: what they queued drains too.
      sources_stopped_ = true;
      drain_deadline_ = std::chrono::steady_clock::now() + drain_timeout_;
      const std::vector<ActiveNode*> sources = sources_;
      l.unlock();
      for (ActiveNode* source : sources) source->request_stop();
      l.lock();
      continue;
    }
    std::optional<std::chrono::steady_clock::time_point> until = deadline;
    if (draining_) until = until ? std::min(*until, drain_deadline_) : drain_deadline_;
    if (!until) {
      cv_.wait(l);
      continue;
    }
    cv_.wait_until(l, *until);
    if (deadline && std::chrono::steady_clock::now() >= *deadline && !ended_locked()) return false;
  }
}

GraphResult NodeManager::result_locked() const {
  GraphResult r;
  r.signal = signal_;
  if (first_failed_) {
    r.outcome = GraphOutcome::Failed;
    r.failed_node = first_failed_->name();
    r.message = first_failed_->error_message();
    r.error = first_failed_->error();
  } else if (stop_requested_) {
    r.outcome = GraphOutcome::Stopped;
  }
  return r;
}

GraphResult NodeManager::wait() {
  {
    std::unique_lock l(m_);
    if (!started_) throw std::logic_error("NodeManager: wait() before start()");
    wait_locked(l, std::nullopt);
  }
  stop();
  std::lock_guard l(m_);
  return result_locked();
}

std::optional<GraphResult> NodeManager::wait_for(std::chrono::milliseconds timeout) {
  {
    std::unique_lock l(m_);
    if (!started_) throw std::logic_error("NodeManager: wait_for() before start()");
    if (!wait_locked(l, std::chrono::steady_clock::now() + timeout)) return std::nullopt;
  }
  stop();
  std::lock_guard l(m_);
  return result_locked();
}

void NodeManager::stop() {
  // Reverse start order: producers first, so consumers are stopped after their sources.
  for (auto it = start_order_.rbegin(); it != start_order_.rend(); ++it) {
    (*it)->request_stop();
    (*it)->join();
  }
}

void NodeManager::stop_on_signals() {
  if (signals_) return;
  signals_ = std::make_unique<StopSignals>([this](int signo) {
    {
      std::lock_guard l(m_);
      if (signal_ == 0) signal_ = signo;
    }
    request_stop();
  });
}

std::vector<NodeStats> NodeManager::stats() const {
  std::vector<NodeStats> out;
  out.reserve(nodes_.size());
  for (const auto& n : nodes_) out.push_back(n->stats());
  return out;
}

}  // namespace vg::graph
