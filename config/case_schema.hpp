#pragma once
// The schema of a whole scene: what every case file may contain. docs/case-format.md is generated
// from it (build/bin/case_docs), and a test keeps the two in step.
#include "config/schema.hpp"

namespace asperity::cfg {

const Schema& case_schema();

}  // namespace asperity::cfg
