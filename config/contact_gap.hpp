#pragma once
// The closing gap and the complementarity parameter of a contact pair (docs/wet-contact.md): where the surfaces are closer than
// this, or in contact, the fluid has no film. The broker and the fluid both need it and must agree.
#include <yaml-cpp/yaml.h>

#include <string>

#include "config/case_file.hpp"

namespace asperity::cfg {

// The mean segment length of a body's boundary in the case's mesh (0 if it has none): the
// length scale of a contact pair's slave side (its default c_n and closing gap).
double mean_boundary_segment(const CaseFile& c, const std::string& body, const std::string& boundary);

// The interface's `closing_gap`, or 2e-2 of the slave boundary's mean segment length.
double contact_closing_gap(const CaseFile& c, const YAML::Node& interface);

// The interface's `c_n`, or E / h: E the smaller Young's modulus of its two bodies, h the slave
// boundary's mean segment length (the broker and the monolithic reference use the same).
double contact_c_n(const CaseFile& c, const YAML::Node& interface);

}  // namespace asperity::cfg
