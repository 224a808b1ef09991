#include "vg/dds/untyped_reader.hpp"

#include <mutex>
#include <stdexcept>

#include "loan_guard.hpp"
#include "vg/dds/error.hpp"

namespace vg::dds {
namespace {

// Cyclone orders listener set-up, callbacks and dds_delete with its own locks, which
// ThreadSanitizer cannot see (libddsc is not instrumented). Passing through this mutex at
// each of those points makes the same order visible to it; it is never held while a callback
// runs, so a callback may do anything a callback may do.
std::mutex& handover_mutex() {
  static std::mutex m;  // constant-initialised: no race on its construction
  return m;
}
void handover() { std::lock_guard l(handover_mutex()); }

template <class Callbacks, class F>
void invoke(void* arg, F&& f) {
  struct After {
    ~After() { handover(); }
  };
  handover();
  const After after;
  f(*static_cast<const Callbacks*>(arg));
}

void on_liveliness(dds_entity_t, const dds_liveliness_changed_status_t st, void* arg) {
  invoke<ReaderEvents>(arg, [&](const ReaderEvents& events) {
    events.on_liveliness_changed(
        {st.alive_count, st.not_alive_count, st.alive_count_change, st.not_alive_count_change});
  });
}

void on_incompatible(dds_entity_t, const dds_requested_incompatible_qos_status_t st, void* arg) {
  invoke<ReaderEvents>(arg, [&](const ReaderEvents& events) {
    events.on_requested_incompatible_qos(
        {st.total_count, st.total_count_change,
         std::string(qos_policy_name(static_cast<dds_qos_policy_id_t>(st.last_policy_id)))});
  });
}

// Listener callbacks must not throw into Cyclone's threads.
template <auto Fn, class Status>
void guarded(dds_entity_t reader, const Status st, void* arg) noexcept {
  try {
    Fn(reader, st, arg);
  } catch (...) {
  }
}

void on_data(dds_entity_t, void* arg) noexcept {
  try {
    invoke<std::function<void()>>(arg, [](const std::function<void()>& fn) { fn(); });
  } catch (...) {
  }
}

dds_entity_t create_reader(dds_entity_t participant, dds_entity_t topic,
                           const std::string& topic_name, const QosProfile& qos,
                           ReaderEvents* events) {
  handover();  // events is complete before any callback can read it
  dds_listener_t* listener = nullptr;
  if (events->on_liveliness_changed || events->on_requested_incompatible_qos) {
    listener = dds_create_listener(events);
    if (events->on_liveliness_changed) {
      dds_lset_liveliness_changed(listener,
                                  guarded<on_liveliness, dds_liveliness_changed_status_t>);
    }
    if (events->on_requested_incompatible_qos) {
      dds_lset_requested_incompatible_qos(
          listener, guarded<on_incompatible, dds_requested_incompatible_qos_status_t>);
    }
  }
  const dds_entity_t r = dds_create_reader(participant, topic, Qos(qos).get(), listener);
  if (listener) dds_delete_listener(listener);  // the reader keeps its own copy
  return check(r, "dds_create_reader(" + topic_name + ")");
}

}  // namespace

UntypedReader::UntypedReader(dds_entity_t participant, dds_entity_t topic, std::string topic_name,
                             const QosProfile& qos, ReaderEvents events)
    : topic_name_(std::move(topic_name)),
      events_(std::make_unique<ReaderEvents>(std::move(events))),
      reader_(create_reader(participant, topic, topic_name_, qos, events_.get())),
      waitset_(check(dds_create_waitset(participant), "dds_create_waitset")) {
  const dds_entity_t cond = check(dds_create_readcondition(reader_.get(), DDS_ANY_STATE),
                                  "dds_create_readcondition(" + topic_name_ + ")");
  check(dds_waitset_attach(waitset_.get(), cond, 0), "dds_waitset_attach");
}

void UntypedReader::delete_reader() noexcept {
  // The waitset first, then the reader and its listener. dds_delete returns once no callback
  // runs any more; only then do reader_ and the listener arguments change.
  waitset_.reset();
  if (reader_) (void)dds_delete(reader_.get());
  handover();
  (void)reader_.release();
}

UntypedReader::~UntypedReader() { delete_reader(); }

UntypedReader::UntypedReader(UntypedReader&&) noexcept = default;
UntypedReader& UntypedReader::operator=(UntypedReader&& other) noexcept {
  if (this != &other) {
    delete_reader();
    topic_name_ = std::move(other.topic_name_);
    events_ = std::move(other.events_);
    on_data_ = std::move(other.on_data_);
    reader_ = std::move(other.reader_);
    waitset_ = std::move(other.waitset_);
  }
  return *this;
}

template <class TakeFn>
std::size_t UntypedReader::take_with(TakeFn take_fn, const Visitor& visit,
                                     const GoneVisitor& gone) {
  std::size_t valid = 0;
  for (;;) {
    LoanGuard loan(reader_.get());
    const dds_return_t n = take_fn(loan);
    if (n < 0) return valid;  // nothing to take (take_fn throws on real errors)
    for (std::int32_t i = 0; i < loan.count(); ++i) {
      const dds_sample_info_t& info = loan.info(i);
      if (info.valid_data) {
        ++valid;
        visit(loan.sample(i), info);
      }
      if (gone && info.instance_state != DDS_IST_ALIVE) gone(loan.sample(i), info);
    }
    if (loan.count() < LoanGuard::kMaxSamples) return valid;
  }
}

std::size_t UntypedReader::take(const Visitor& visit, const GoneVisitor& gone) {
  return take_with(
      [&](LoanGuard& loan) { return check(loan.take(), "dds_take(" + topic_name_ + ")"); }, visit,
      gone);
}

std::size_t UntypedReader::take_instance(dds_instance_handle_t instance, const Visitor& visit) {
  return take_with(
      [&](LoanGuard& loan) -> dds_return_t {
        const dds_return_t n = loan.take_instance(instance);
        // The instance may vanish between lookup and take (e.g. all its writers left).
        if (n == DDS_RETCODE_PRECONDITION_NOT_MET || n == DDS_RETCODE_BAD_PARAMETER) return -1;
        return check(n, "dds_take_instance(" + topic_name_ + ")");
      },
      visit, {});
}

dds_instance_handle_t UntypedReader::lookup_instance(const void* key_sample) const {
  return dds_lookup_instance(reader_.get(), key_sample);
}

bool UntypedReader::wait_for_data(std::chrono::nanoseconds timeout) {
  const dds_return_t n = dds_waitset_wait(waitset_.get(), nullptr, 0, timeout.count());
  check(n, "dds_waitset_wait(" + topic_name_ + ")");
  return n > 0;
}

void UntypedReader::on_data_available(std::function<void()> callback) {
  if (on_data_) throw std::logic_error("on_data_available already set on " + topic_name_);
  on_data_ = std::make_unique<std::function<void()>>(std::move(callback));
  handover();
  // Keep the listeners set at creation (liveliness, incompatible QoS) and add this one.
  dds_listener_t* listener = dds_create_listener(nullptr);
  dds_return_t rc = dds_get_listener(reader_.get(), listener);
  if (rc >= 0) rc = dds_lset_data_available_arg(listener, on_data, on_data_.get(), true);
  if (rc >= 0) rc = dds_set_listener(reader_.get(), listener);
  dds_delete_listener(listener);
  check(rc, "dds_set_listener(" + topic_name_ + ")");
}

LivelinessChanged UntypedReader::liveliness_changed() const {
  dds_liveliness_changed_status_t st{};
  check(dds_get_liveliness_changed_status(reader_.get(), &st),
        "dds_get_liveliness_changed_status(" + topic_name_ + ")");
  return {st.alive_count, st.not_alive_count, st.alive_count_change, st.not_alive_count_change};
}

IncompatibleQos UntypedReader::requested_incompatible_qos() const {
  dds_requested_incompatible_qos_status_t st{};
  check(dds_get_requested_incompatible_qos_status(reader_.get(), &st),
        "dds_get_requested_incompatible_qos_status(" + topic_name_ + ")");
  return {st.total_count, st.total_count_change,
          std::string(qos_policy_name(static_cast<dds_qos_policy_id_t>(st.last_policy_id)))};
}

MatchStatus UntypedReader::subscription_matched() const {
  dds_subscription_matched_status_t st{};
  check(dds_get_subscription_matched_status(reader_.get(), &st),
        "dds_get_subscription_matched_status(" + topic_name_ + ")");
  return {st.current_count, st.current_count_change, st.total_count};
}

SampleRejected UntypedReader::sample_rejected() const {
  dds_sample_rejected_status_t st{};
  check(dds_get_sample_rejected_status(reader_.get(), &st),
        "dds_get_sample_rejected_status(" + topic_name_ + ")");
  return {st.total_count, st.total_count_change};
}

}  // namespace vg::dds
