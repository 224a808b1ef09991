#pragma once
// What travels between nodes: an immutable, reference-counted item. An item stays valid for as
// long as any node holds it (thesis A.4.2: "references are incremented for that buffer"),
// whatever the buffer it came from does meanwhile.
#include <memory>

namespace vg::graph {

template <class T>
using Item = std::shared_ptr<const T>;

}  // namespace vg::graph
