#include "coupling_lib/core/codec.hpp"

#include "coupling_lib/core/errors.hpp"

namespace asperity::coupling {

std::string encode(wire::Envelope& m) {
  m.set_protocol_version(kProtocolVersion);
  std::string out;
  if (!m.SerializeToString(&out)) throw ProtocolError("cannot encode a coupling message");
  return out;
}

namespace {
void check_mesh(const wire::Mesh& mesh, const std::string& from) {
  auto bad = [&](const std::string& what) {
    throw ProtocolError("malformed mesh '" + mesh.name() + "' from '" + from + "': " + what);
  };
  if (mesh.name().empty()) bad("no name");
  if (mesh.dim() < 1 || mesh.dim() > 3) bad("dimension " + std::to_string(mesh.dim()));
  if (mesh.coords_size() % int(mesh.dim()) != 0) bad("coordinate count is not a multiple of dim");
  if (mesh.segments_size() % 2 != 0) bad("odd number of segment indices");
  const unsigned n = unsigned(mesh.coords_size()) / mesh.dim();
  for (unsigned s : mesh.segments())
    if (s >= n) bad("segment refers to node " + std::to_string(s) + " of " + std::to_string(n));
}
void check_fields(const google::protobuf::RepeatedPtrField<wire::DataField>& fields, const std::string& from) {
  for (const auto& f : fields) {
    if (f.name().empty()) throw ProtocolError("a data field from '" + from + "' has no name");
    if (f.values().size() % sizeof(double) != 0)
      throw ProtocolError("data '" + f.name() + "' from '" + from + "' has " + std::to_string(f.values().size()) +
                          " bytes, not a whole number of doubles");
  }
}
}  // namespace

wire::Envelope decode(const std::string& bytes, const std::string& transport_sender, const std::string& run_id,
                      std::size_t max_bytes) {
  const std::string from = transport_sender.empty() ? "an unknown peer" : transport_sender;
  if (bytes.size() > max_bytes)
    throw ProtocolError("message of " + std::to_string(bytes.size()) + " bytes from " + from +
                        " exceeds the limit of " + std::to_string(max_bytes) + " bytes");
  wire::Envelope m;
  if (!m.ParseFromString(bytes))
    throw ProtocolError("malformed or truncated message (" + std::to_string(bytes.size()) + " bytes) from " + from);
  if (m.protocol_version() != kProtocolVersion)
    throw ProtocolError("message from " + from + " speaks protocol version " + std::to_string(m.protocol_version()) +
                        ", this participant version " + std::to_string(kProtocolVersion) +
                        ": build all participants from the "
                        "same asperity version");
  if (m.run_id() != run_id)
    throw ProtocolError("message from " + from + " belongs to run '" + m.run_id() + "', not to this run '" + run_id +
                        "'");
  if (m.sender().empty()) throw ProtocolError("message from " + from + " names no sender");
  if (!transport_sender.empty() && m.sender() != transport_sender)
    throw ProtocolError("message claims to be from '" + m.sender() + "' but came from '" + transport_sender + "'");
  switch (m.body_case()) {
    case wire::Envelope::kHello:
      for (const auto& mesh : m.hello().meshes()) check_mesh(mesh, m.sender());
      check_fields(m.hello().initial_data(), m.sender());
      break;
    case wire::Envelope::kWelcome:
      for (const auto& mesh : m.welcome().meshes()) check_mesh(mesh, m.sender());
      check_fields(m.welcome().read_data(), m.sender());
      break;
    case wire::Envelope::kData:
      check_fields(m.data().fields(), m.sender());
      if (m.data().cutback_factor() < 0 || m.data().cutback_factor() >= 1)
        if (m.data().cutback_factor() != 0)
          throw ProtocolError("cut-back factor from '" + m.sender() + "' must be in (0, 1)");
      break;
    case wire::Envelope::kStatus:
      check_fields(m.status().fields(), m.sender());
      break;
    case wire::Envelope::kGoodbye:
      break;
    case wire::Envelope::BODY_NOT_SET:
      throw ProtocolError("message from '" + m.sender() + "' has no body");
  }
  return m;
}

static_assert(sizeof(double) == 8, "the wire format carries IEEE-754 binary64");

void set_values(wire::DataField& f, const double* values, std::size_t n) {
  // x86-64 and aarch64 Linux are little-endian, which is the wire order.
  f.set_values(reinterpret_cast<const char*>(values), n * sizeof(double));
}

std::size_t value_count(const wire::DataField& f) { return f.values().size() / sizeof(double); }

void copy_values(const wire::DataField& f, double* out) {
  std::memcpy(out, f.values().data(), value_count(f) * sizeof(double));
}

void check_field_size(const wire::DataField& f, std::size_t expected, const std::string& from) {
  if (value_count(f) != expected)
    throw ProtocolError("data '" + f.name() + "' from '" + from + "' has " + std::to_string(value_count(f)) +
                        " values, expected " + std::to_string(expected));
}

}  // namespace asperity::coupling
