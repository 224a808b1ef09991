#pragma once
// QuickBuffer (thesis A.4.2): always hands out the newest item, never blocks its producer.
//
// The thesis keeps a double buffer, an output vector of referenced buffers and a free queue,
// with reference counts. Here the newest item is a shared_ptr: a consumer's reference keeps its
// item alive however many newer items arrive, and an item nobody references is freed; push()
// only swaps a pointer under a mutex that readers also hold only to copy a pointer, so the
// producer never waits for a consumer. Each item is stamped (monotonic ns) and numbered.
//
// Each consumer sees strictly newer items on every next(): it waits for an item newer than the
// one it had, and skips whatever was overwritten meanwhile (counted in skipped()).
// End of stream: after the buffer is closed a consumer still gets the newest item if it has
// not had it, then nullptr.
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "vg/core/clock.hpp"
#include "vg/graph/buffer.hpp"
#include "vg/graph/detail/buffer_state.hpp"
#include "vg/graph/detail/stop_wake.hpp"

namespace vg::graph {

template <class T>
struct Stamped {
  Item<T> item;          // nullptr when nothing was pushed yet
  std::uint64_t seq{0};  // 1 for the first item pushed, 0 for none
  Nanos stamp_ns{0};     // when it was pushed
};

template <class T>
class QuickBuffer final : public Buffer<T> {
 public:
  explicit QuickBuffer(std::string name) : Buffer<T>(std::move(name)) {}
  using Buffer<T>::push;

  void add_producer() override {
    std::lock_guard l(s_->m);
    ++s_->producers;
  }

  // Never waits for a consumer. false when the buffer is closed or every consumer that was
  // connected has gone (orphaned).
  bool push(Item<T> item, std::stop_token /*unused: never blocks*/ = {}) override {
    const Nanos stamp = monotonic_now_ns();
    Item<T> previous;  // released outside the lock
    {
      std::lock_guard l(s_->m);
      if (s_->closed || (s_->had_readers && s_->readers == 0)) {
        ++s_->dropped;
        return false;
      }
      if (s_->newest.item && !s_->newest_taken) ++s_->dropped;
      previous = std::move(s_->newest.item);
      s_->newest.item = std::move(item);
      ++s_->newest.seq;
      s_->newest.stamp_ns = stamp;
      s_->newest_taken = false;
      ++s_->pushed;
      s_->poke_wakeups();
    }
    s_->readable.notify_all();
    return true;
  }

  void close_producer() override {
    {
      std::lock_guard l(s_->m);
      s_->producer_done();
    }
    s_->readable.notify_all();
  }

  void close() override {
    {
      std::lock_guard l(s_->m);
      s_->close_now();
    }
    s_->readable.notify_all();
  }

  bool closed() const override {
    std::lock_guard l(s_->m);
    return s_->closed;
  }

  // The newest item with its stamp, without waiting (item is nullptr before the first push).
  Stamped<T> latest() const {
    std::lock_guard l(s_->m);
    return s_->newest;
  }

  // Waits for an item with seq > after_seq; item is nullptr at end of stream or on stop.
  Stamped<T> wait_newer(std::uint64_t after_seq, std::stop_token st = {}) const {
    std::optional<std::stop_callback<detail::WakeOnStop>> wake;
    if (st.stop_possible()) wake.emplace(st, detail::WakeOnStop{&s_->m, &s_->readable});
    std::unique_lock l(s_->m);
    const bool ok = detail::wait_or_stop(s_->readable, l, st,
                                         [&] { return s_->newest.seq > after_seq || s_->closed; });
    if (!ok || s_->newest.seq <= after_seq) return {};
    s_->newest_taken = true;
    ++s_->taken;
    return s_->newest;
  }

  std::unique_ptr<Reader<T>> connect_reader() override {
    {
      std::lock_guard l(s_->m);
      ++s_->readers;
      s_->had_readers = true;
    }
    return std::make_unique<QuickReader>(s_);
  }

  std::size_t size() const override {
    std::lock_guard l(s_->m);
    return s_->newest.item ? 1 : 0;
  }

  NodeStats stats() const override {
    NodeStats st = Node::stats();
    std::lock_guard l(s_->m);
    s_->fill(st, s_->newest.item ? 1 : 0);
    return st;
  }

 private:
  // dropped: items overwritten before any consumer took them.
  struct Shared : detail::BufferState {
    Stamped<T> newest;
    bool newest_taken{false};
    int readers{0};
  };

  class QuickReader final : public Reader<T> {
   public:
    explicit QuickReader(std::shared_ptr<Shared> s) : s_(std::move(s)) {}
    ~QuickReader() override {
      std::lock_guard l(s_->m);
      --s_->readers;
      s_->replace_wakeup(wakeup_, nullptr);
    }

    Item<T> next(std::stop_token st = {}) override {
      stop_watch_.watch(st, s_->m, s_->readable);
      std::unique_lock l(s_->m);
      if (!detail::wait_or_stop(s_->readable, l, st,
                                [&] { return s_->newest.seq > seen_ || s_->closed; }))
        return nullptr;
      return take();
    }

    Item<T> try_next() override {
      std::lock_guard l(s_->m);
      return take();
    }

    std::uint64_t skipped() const override {
      std::lock_guard l(s_->m);
      return skipped_;
    }

    bool ready() const override {
      std::lock_guard l(s_->m);
      return s_->newest.seq > seen_;
    }

    bool ended() const override {
      std::lock_guard l(s_->m);
      return s_->closed && s_->newest.seq <= seen_;
    }

    void set_wakeup(detail::Wakeup* w) override {
      std::lock_guard l(s_->m);
      s_->replace_wakeup(wakeup_, w);
    }

   private:
    Item<T> take() {  // with the lock held
      if (s_->newest.seq <= seen_) return nullptr;
      skipped_ += s_->newest.seq - seen_ - 1;
      seen_ = s_->newest.seq;
      s_->newest_taken = true;
      ++s_->taken;
      return s_->newest.item;
    }

    std::shared_ptr<Shared> s_;  // declared first: outlives stop_watch_'s callback
    std::uint64_t seen_{0};
    std::uint64_t skipped_{0};
    detail::Wakeup* wakeup_{nullptr};
    detail::StopWatch stop_watch_;
  };

  std::shared_ptr<Shared> s_{std::make_shared<Shared>()};
};

}  // namespace vg::graph
