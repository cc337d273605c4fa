#pragma once
// Where participants run: a hosts file (`orchestrator run --hosts FILE`) or the case's `hosts:`
// section, which holds the same. docs/hosts.md explains it with examples.
#include "config/schema.hpp"

namespace asperity::cfg {

SchemaPtr hosts_schema();           // the section (and the whole hosts file)
const Schema& hosts_file_schema();  // a hosts file on its own

}  // namespace asperity::cfg
