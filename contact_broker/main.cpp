// contact_broker: the contact participant (started by the orchestrator):
//   contact_broker CASE --participant NAME [--report FILE] [--set key=value]...
#include "app/standalone_main.hpp"
#include "contact_broker/broker_adapter.hpp"

int main(int argc, char** argv) {
  using namespace asperity;
  return app::program_main(
      argc, argv,
      {"contact_broker", "contact", "the contact interfaces", {}, app::run_participant<contact::BrokerAdapter>});
}
