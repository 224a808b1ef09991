// libFuzzer target for what a DDS peer can send: any bytes are one CDR sample of one of the seven
// topic types, taken the way Cyclone DDS takes a received sample (dds_stream_normalize_data
// checks it against the type's ops, dds_stream_read turns it into the IDL struct), then
// dds::from_wire turns it into a record sample and checks it with record::validate.
// Input: byte 0 picks the topic (bits 0-2, modulo 7), byte-swapped data (bit 3) and XCDR2
// (bit 4); the rest is the CDR body.
// The contract: Cyclone refuses the body, or from_wire returns a sample or throws
// record::InvalidSample; every sample it returns can be recorded (to_jsonl) and published
// again (to_wire), and from_wire of that gives the same JSONL line. A crash, a sanitizer report,
// any other exception, a 10 s hang or 1 GB of memory is a finding.
//
// Seeds: with VG_FUZZ_SEEDS_FROM=<record.jsonl> and VG_FUZZ_SEEDS_TO=<dir>, the record's
// samples are written to <dir> as inputs of this format (both XCDR versions) before fuzzing.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <variant>
#include <vector>

#include <dds/ddsi/ddsi_cdrstream.h>

#include "vg/dds/convert.hpp"
#include "vg/record/jsonl_codec.hpp"
#include "vg/record/jsonl_reader.hpp"

namespace {

constexpr std::uint8_t kSwapBit = 0x08;
constexpr std::uint8_t kXcdr2Bit = 0x10;

// The topic types in input order (the index in byte 0).
using Wires = std::variant<vg_msg_Pose6, vg_msg_Pose4, vg_msg_Trigger, vg_msg_Cursor, vg_msg_Screen,
                           vg_msg_Status, vg_msg_Observation6>;
static_assert(std::variant_size_v<Wires> == std::variant_size_v<vg::record::Sample> &&
                  std::variant_size_v<Wires> <= 8,
              "one wire type per topic, in record::Sample's order, picked by 3 bits");

template <class Wire>
void check_accepted(const vg::record::Sample& sample) {
  const std::string line = vg::record::to_jsonl(sample);
  const auto& s = std::get<typename vg::dds::TopicTraits<Wire>::Sample>(sample);
  const vg::record::Sample again = vg::dds::from_wire(vg::dds::to_wire(s));
  if (vg::record::to_jsonl(again) != line) std::abort();
}

// Cyclone 0.10.2 checks an XCDR2 array of n 8-byte values against 4n bytes (its alignment, not
// its size): a body that ends inside such an array is accepted with an end offset beyond the
// body, its reader reads past it, and when byte-swapping it swaps up to 4n bytes past it (36 for
// Screen's homography[9]). That is Cyclone's own code (docs/reliability.md, "Not yet handled"): the body
// gets kSlack guard bytes after its end, such bodies are left out, and a write into the guard by
// any other body is a finding. (Cyclone is not built with ASan: the guard is what sees its writes.)
constexpr std::size_t kSlack = 64;

// Guard byte i (no two alike within 8 bytes, so a byte swap changes them).
unsigned char guard_byte(std::size_t i) { return static_cast<unsigned char>(0xA5 + 37 * i); }

template <class Wire>
void decode(std::vector<unsigned char>& body, bool swap, std::uint32_t xcdr) {
  const dds_topic_descriptor_t* desc = vg::dds::TopicTraits<Wire>::descriptor();
  std::uint32_t offset = 0;
  const auto size = static_cast<std::uint32_t>(body.size() - kSlack);
  if (!dds_stream_normalize_data(reinterpret_cast<char*>(body.data()), &offset, size, swap, xcdr,
                                 desc->m_ops))
    return;
  if (offset > size) return;
  for (std::size_t i = 0; i < kSlack; ++i)
    if (body[size + i] != guard_byte(i)) std::abort();
  Wire wire{};
  dds_istream_t in;
  dds_istream_init(&in, size, body.data(), xcdr);
  dds_stream_read(&in, reinterpret_cast<char*>(&wire), desc->m_ops);
  dds_istream_fini(&in);
  vg::record::Sample sample;
  try {
    sample = vg::dds::from_wire(wire);
  } catch (const vg::record::InvalidSample&) {
    return;
  }
  check_accepted<Wire>(sample);
}

template <std::size_t I = 0>
void decode_topic(std::size_t index, std::vector<unsigned char>& body, bool swap,
                  std::uint32_t xcdr) {
  if constexpr (I < std::variant_size_v<Wires>) {
    if (index == I) return decode<std::variant_alternative_t<I, Wires>>(body, swap, xcdr);
    decode_topic<I + 1>(index, body, swap, xcdr);
  }
}

// One seed file: the header byte and the sample's CDR body.
template <class S>
void write_seed(const S& sample, std::size_t topic, std::uint32_t xcdr, const std::string& path) {
  using Wire = vg::dds::WireOfT<S>;
  const Wire wire = vg::dds::to_wire(sample);
  dds_ostream_t out;
  dds_ostream_init(&out, 0, xcdr);
  dds_stream_write(&out, reinterpret_cast<const char*>(&wire),
                   vg::dds::TopicTraits<Wire>::descriptor()->m_ops);
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  const auto header =
      static_cast<char>(topic | (xcdr == CDR_ENC_VERSION_2 ? kXcdr2Bit : std::uint8_t{0}));
  file.put(header);
  file.write(reinterpret_cast<const char*>(out.m_buffer), out.m_index);
  dds_ostream_fini(&out);
}

void write_seeds(const char* jsonl, const std::string& dir) {
  std::size_t n = 0;
  for (const auto& sample : vg::record::JsonlReader::read_all(jsonl)) {
    for (const std::uint32_t xcdr : {CDR_ENC_VERSION_1, CDR_ENC_VERSION_2}) {
      const std::string path = dir + "/seed-" + std::to_string(n++);
      std::visit([&](const auto& s) { write_seed(s, sample.index(), xcdr, path); }, sample);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const char* from = std::getenv("VG_FUZZ_SEEDS_FROM");
  const char* to = std::getenv("VG_FUZZ_SEEDS_TO");
  if (from && to) write_seeds(from, to);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;  // Cyclone never normalises an empty body (no buffer to pass)
  const std::size_t topic = (data[0] & 0x07u) % std::variant_size_v<Wires>;
  const bool swap = (data[0] & kSwapBit) != 0;
  const std::uint32_t xcdr = (data[0] & kXcdr2Bit) ? CDR_ENC_VERSION_2 : CDR_ENC_VERSION_1;
  std::vector<unsigned char> body(data + 1, data + size);
  for (std::size_t i = 0; i < kSlack; ++i) body.push_back(guard_byte(i));
  decode_topic(topic, body, swap, xcdr);
  return 0;
}
