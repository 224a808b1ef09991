#pragma once
// QueueBuffer (thesis A.4.1): a bounded FIFO between nodes.
//
// Modes with several consumers:
//   PopEachRequest     every request pops the front: each item goes to exactly one consumer
//                      (work sharing);
//   HoldUntilAllTaken  each item is held until every connected consumer has taken it: every
//                      consumer sees every item, in order (broadcast).
// Full queue (size == capacity):
//   BlockProducer  push() waits for room (or for stop): nothing is ever dropped; the policy for
//                  file sources, where no frame may be lost;
//   DropOldest     the oldest item is discarded to make room (counted as dropped); the producer
//                  never waits.
// Consumers that connect late start at the current front. When the last consumer of a buffer
// that had consumers disconnects (its node ended), the buffer is orphaned: what it holds is
// discarded and push() refuses further items (returns false) instead of blocking, so the
// producer learns that nobody listens and can end in turn.
#include <algorithm>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <vector>

#include "vg/graph/buffer.hpp"
#include "vg/graph/detail/buffer_state.hpp"
#include "vg/graph/detail/stop_wake.hpp"

namespace vg::graph {

enum class QueueMode { PopEachRequest, HoldUntilAllTaken };
enum class FullPolicy { BlockProducer, DropOldest };

struct QueueOptions {
  QueueMode mode{QueueMode::PopEachRequest};
  std::size_t capacity{64};
  FullPolicy full{FullPolicy::BlockProducer};
};

template <class T>
class QueueBuffer final : public Buffer<T> {
 public:
  explicit QueueBuffer(std::string name, QueueOptions options = {})
      : Buffer<T>(std::move(name)), s_(std::make_shared<Shared>(options)) {
    if (options.capacity == 0) throw std::invalid_argument("QueueBuffer capacity must be > 0");
  }
  using Buffer<T>::push;

  const QueueOptions& options() const noexcept { return s_->opt; }

  void add_producer() override {
    std::lock_guard l(s_->m);
    ++s_->producers;
  }

  bool push(Item<T> item, std::stop_token st = {}) override {
    Shared& s = *s_;
    // Declared before the lock: a stop callback must never be destroyed with s.m held.
    std::optional<std::stop_callback<detail::WakeOnStop>> wake;
    std::unique_lock l(s.m);
    for (;;) {
      if (s.closed) {
        ++s.dropped;
        return false;
      }
      if (s.orphaned()) {
        ++s.dropped;
        return false;
      }
      if (s.q.size() < s.opt.capacity) break;
      if (s.opt.full == FullPolicy::DropOldest) {
        s.pop_front();
        ++s.dropped;
        continue;
      }
      if (!wake && st.stop_possible()) {  // full: register the stop wake-up unlocked, re-check
        l.unlock();
        wake.emplace(st, detail::WakeOnStop{&s.m, &s.writable});
        l.lock();
        continue;
      }
      if (!detail::wait_or_stop(s.writable, l, st, [&] {
            return s.closed || s.orphaned() || s.q.size() < s.opt.capacity;
          })) {
        ++s.dropped;
        return false;  // stop requested while the queue was full
      }
    }
    s.q.push_back(std::move(item));
    ++s.pushed;
    s.poke_wakeups();
    l.unlock();
    s.readable.notify_all();
    return true;
  }

  void close_producer() override {
    {
      std::lock_guard l(s_->m);
      s_->producer_done();
    }
    s_->notify_everyone();
  }

  void close() override {
    {
      std::lock_guard l(s_->m);
      s_->close_now();
    }
    s_->notify_everyone();
  }

  bool closed() const override {
    std::lock_guard l(s_->m);
    return s_->closed;
  }

  std::unique_ptr<Reader<T>> connect_reader() override {
    std::lock_guard l(s_->m);
    const std::uint64_t id = s_->next_reader_id++;
    s_->cursors.push_back({id, s_->front_seq});
    s_->had_readers = true;
    return std::make_unique<QueueReader>(s_, id);
  }

  std::size_t size() const override {
    std::lock_guard l(s_->m);
    return s_->q.size();
  }

  NodeStats stats() const override {
    NodeStats st = Node::stats();
    std::lock_guard l(s_->m);
    s_->fill(st, s_->q.size());
    return st;
  }

 private:
  struct Cursor {
    std::uint64_t id;
    std::uint64_t next_seq;  // sequence number of the next item this consumer takes
  };

  struct Shared : detail::BufferState {
    explicit Shared(QueueOptions o) : opt(o) {}
    QueueOptions opt;
    std::condition_variable writable;
    std::deque<Item<T>> q;
    std::uint64_t front_seq{0};  // sequence number of q.front()
    std::vector<Cursor> cursors;
    std::uint64_t next_reader_id{0};

    bool orphaned() const { return had_readers && cursors.empty(); }
    std::uint64_t end_seq() const { return front_seq + q.size(); }
    void pop_front() {
      q.pop_front();
      ++front_seq;
    }
    // Hold mode: pop every front item that every consumer has taken. Returns true if any.
    bool trim() {
      std::uint64_t min_next = end_seq();
      for (const Cursor& c : cursors) min_next = std::min(min_next, c.next_seq);
      bool popped = false;
      while (!q.empty() && front_seq < min_next) {
        pop_front();
        popped = true;
      }
      return popped;
    }
    Cursor& cursor(std::uint64_t id) {
      for (Cursor& c : cursors)
        if (c.id == id) return c;
      throw std::logic_error("QueueBuffer: reader is not connected");
    }
    void notify_everyone() {
      readable.notify_all();
      writable.notify_all();
    }
  };

  class QueueReader final : public Reader<T> {
   public:
    QueueReader(std::shared_ptr<Shared> s, std::uint64_t id) : s_(std::move(s)), id_(id) {}
    ~QueueReader() override {
      {
        std::lock_guard l(s_->m);
        s_->replace_wakeup(wakeup_, nullptr);
        std::erase_if(s_->cursors, [&](const Cursor& c) { return c.id == id_; });
        if (s_->opt.mode == QueueMode::HoldUntilAllTaken) s_->trim();
        if (s_->orphaned()) {
          s_->dropped += s_->q.size();
          while (!s_->q.empty()) s_->pop_front();
        }
      }
      s_->writable.notify_all();
    }

    Item<T> next(std::stop_token st = {}) override {
      Shared& s = *s_;
      stop_watch_.watch(st, s.m, s.readable);
      std::unique_lock l(s.m);
      if (!detail::wait_or_stop(s.readable, l, st, [&] { return available() || s.closed; }))
        return nullptr;
      return take(l);
    }

    Item<T> try_next() override {
      std::unique_lock l(s_->m);
      return take(l);
    }

    std::uint64_t skipped() const override {
      std::lock_guard l(s_->m);
      return skipped_;
    }

    bool ready() const override {
      std::lock_guard l(s_->m);
      return available();
    }

    bool ended() const override {
      std::lock_guard l(s_->m);
      return s_->closed && !available();
    }

    void set_wakeup(detail::Wakeup* w) override {
      std::lock_guard l(s_->m);
      s_->replace_wakeup(wakeup_, w);
    }

   private:
    bool available() const {
      if (s_->opt.mode == QueueMode::PopEachRequest) return !s_->q.empty();
      return s_->cursor(id_).next_seq < s_->end_seq();
    }

    Item<T> take(std::unique_lock<std::mutex>& l) {
      Shared& s = *s_;
      Item<T> item;
      bool room = false;
      if (s.opt.mode == QueueMode::PopEachRequest) {
        if (s.q.empty()) return nullptr;
        item = std::move(s.q.front());
        s.pop_front();
        room = true;
      } else {
        Cursor& c = s.cursor(id_);
        if (c.next_seq < s.front_seq) {  // items dropped before this consumer got them
          skipped_ += s.front_seq - c.next_seq;
          c.next_seq = s.front_seq;
        }
        if (c.next_seq >= s.end_seq()) return nullptr;
        item = s.q[static_cast<std::size_t>(c.next_seq - s.front_seq)];
        ++c.next_seq;
        room = s.trim();
      }
      ++s.taken;
      l.unlock();
      if (room) s.writable.notify_all();
      return item;
    }

    std::shared_ptr<Shared> s_;  // declared first: outlives stop_watch_'s callback
    std::uint64_t id_;
    std::uint64_t skipped_{0};
    detail::Wakeup* wakeup_{nullptr};
    detail::StopWatch stop_watch_;
  };

  std::shared_ptr<Shared> s_;
};

}  // namespace vg::graph
