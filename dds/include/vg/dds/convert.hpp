#pragma once
// vg::record samples <-> IDL structs. On the wire a lost pose (or an invisible cursor) has
// zeros in its pose fields and the LOST state; back in C++ those fields are empty optionals.
// to_wire() rejects what record::validate() rejects (NaN, inf, absurd values, a device id
// longer than string<64>) by throwing record::InvalidSample; from_wire() throws it for a
// wire sample that breaks the same rules (e.g. a NaN from a foreign writer).
#include "vg/dds/topic_traits.hpp"
#include "vg/record/samples.hpp"
#include "vg/record/validate.hpp"

namespace vg::dds {

vg_msg_Pose6 to_wire(const record::Pose6Sample& s);
vg_msg_Pose4 to_wire(const record::Pose4Sample& s);
vg_msg_Trigger to_wire(const record::TriggerSample& s);
vg_msg_Cursor to_wire(const record::CursorSample& s);
vg_msg_Screen to_wire(const record::ScreenSample& s);
vg_msg_Status to_wire(const record::StatusSample& s);
vg_msg_Observation6 to_wire(const record::Observation6Sample& s);

record::Pose6Sample from_wire(const vg_msg_Pose6& w);
record::Pose4Sample from_wire(const vg_msg_Pose4& w);
record::TriggerSample from_wire(const vg_msg_Trigger& w);
record::CursorSample from_wire(const vg_msg_Cursor& w);
record::ScreenSample from_wire(const vg_msg_Screen& w);
record::StatusSample from_wire(const vg_msg_Status& w);
// A point_count over the 16 points the wire struct holds is refused (InvalidSample "points").
record::Observation6Sample from_wire(const vg_msg_Observation6& w);

}  // namespace vg::dds
