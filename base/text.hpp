#pragma once
// Small text helpers for messages: edit distance, "did you mean", joining.
#include <string>
#include <vector>

namespace asperity {

int edit_distance(const std::string& a, const std::string& b);
// "; did you mean 'x'?" for the closest candidate within a small distance, else "".
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);
std::string join(const std::vector<std::string>& items, const std::string& sep = ", ");

}  // namespace asperity
