#pragma once
// The per-topic entities of SamplePublisher and SampleSubscriber: one optional Writer<W> (or
// Reader<W>) per topic, in the order of record::Sample's alternatives, which is also the order
// of TopicKind, and the one place that finds the slot of a TopicKind.
#include <cstddef>
#include <optional>
#include <tuple>
#include <type_traits>
#include <utility>
#include <variant>

#include "vg/dds/topic_traits.hpp"
#include "vg/record/samples.hpp"

namespace vg::dds::detail {

template <template <class> class Entity, class SampleVariant>
struct SlotsOf;
template <template <class> class Entity, class... S>
struct SlotsOf<Entity, std::variant<S...>> {
  using type = std::tuple<std::optional<Entity<WireOfT<S>>>...>;
};

// std::tuple<std::optional<Entity<vg_msg_Pose6>>, ..., std::optional<Entity<vg_msg_Status>>>
template <template <class> class Entity>
using TopicSlots = typename SlotsOf<Entity, record::Sample>::type;

template <std::size_t... I>
constexpr bool kinds_follow_sample_order(std::index_sequence<I...>) {
  return ((TopicTraits<WireOfT<std::variant_alternative_t<I, record::Sample>>>::kind ==
           static_cast<TopicKind>(I)) &&
          ...);
}
static_assert(
    kinds_follow_sample_order(std::make_index_sequence<std::variant_size_v<record::Sample>>{}),
    "TopicKind must list the topics in the order of record::Sample's alternatives");

template <std::size_t I, class Slots, class F>
decltype(auto) visit_slot_from(Slots& slots, std::size_t index, F& f) {
  if constexpr (I + 1 == std::tuple_size_v<std::remove_const_t<Slots>>) {
    return f(std::get<I>(slots));
  } else {
    if (index == I) return f(std::get<I>(slots));
    return visit_slot_from<I + 1>(slots, index, f);
  }
}

// Calls f(slot) with the slot of `kind` (an std::optional<Entity<Wire>>&) and returns its result.
template <class Slots, class F>
decltype(auto) visit_slot(Slots& slots, TopicKind kind, F&& f) {
  return visit_slot_from<0>(slots, static_cast<std::size_t>(kind), f);
}

}  // namespace vg::dds::detail
