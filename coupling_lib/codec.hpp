#pragma once
// Encoding and checked decoding of wire messages. decode() never trusts its input: size, parse,
// protocol version, run id, sender and the internal consistency of meshes are checked, and any
// problem becomes a ProtocolError that says what was wrong.
#include <cstdint>
#include <string>

#include "coupling.pb.h"

namespace asperity::coupling {

constexpr std::uint32_t kProtocolVersion = 1;
constexpr std::size_t kDefaultMaxMessageBytes = std::size_t(1) << 30;

std::string encode(wire::Envelope& message);  // fills in the protocol version

// `transport_sender` is the identity the transport saw (empty if unknown).
wire::Envelope decode(const std::string& bytes, const std::string& transport_sender,
                      const std::string& run_id,
                      std::size_t max_bytes = kDefaultMaxMessageBytes);

// Checks that a received field has exactly `expected` values, all finite or not.
void check_field_size(const wire::DataField& f, std::size_t expected, const std::string& from);

}  // namespace asperity::coupling
