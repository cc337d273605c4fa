// contact_broker: the contact participant (started by the orchestrator):
//   contact_broker CASE --participant NAME [--report FILE] [--set key=value]...
#include "app/standalone_main.hpp"
#include "contact_broker/broker_adapter.hpp"

int main(int argc, char** argv) {
  asperity::app::SolverProgram p;
  p.name = "contact_broker";
  p.tag = "contact";
  p.what = "the contact interfaces";
  p.participant = asperity::app::run_participant<asperity::contact::BrokerAdapter>;
  return asperity::app::program_main(argc, argv, p);
}
