#pragma once
// The JSONL form of an observation6 sample (docs/design.md 6): the header keys, `camera`,
// `state`, the single-view pose while tracking (`position_m`, `quaternion_wxyz`) and `points`,
// one object per identified LED: {"led":i,"model_m":[x,y,z],"normalised":[x,y],"sigma":s}.
#include "json_fields.hpp"

namespace vg::record::detail {

json encode_observation6(const Observation6Sample& s);
// Reads the keys of an observation6 line; validate() checks the values afterwards.
Observation6Sample decode_observation6(Fields& f);

}  // namespace vg::record::detail
