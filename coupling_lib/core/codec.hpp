#pragma once
// Encoding and checked decoding of wire messages. decode() never trusts its input: size, parse,
// protocol version, run id, sender and the internal consistency of meshes are checked, and any
// problem becomes a ProtocolError that says what was wrong.
#include <cstdint>
#include <cstring>
#include <string>

#include "coupling.pb.h"

namespace asperity::coupling {

constexpr std::uint32_t kProtocolVersion = 1;
constexpr std::size_t kDefaultMaxMessageBytes = std::size_t(1) << 30;

std::string encode(wire::Envelope& message);  // fills in the protocol version

// `transport_sender` is the identity the transport saw (empty if unknown).
wire::Envelope decode(const std::string& bytes, const std::string& transport_sender, const std::string& run_id,
                      std::size_t max_bytes = kDefaultMaxMessageBytes);

// Raw double payload of a data field.
void set_values(wire::DataField& f, const double* values, std::size_t n);
std::size_t value_count(const wire::DataField& f);
void copy_values(const wire::DataField& f, double* out);  // value_count(f) doubles

// Checks that a received field has exactly `expected` values.
void check_field_size(const wire::DataField& f, std::size_t expected, const std::string& from);

}  // namespace asperity::coupling
