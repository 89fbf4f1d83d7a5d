#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace fovea {

/// Edit distance (insertions, deletions, substitutions, adjacent swaps).
std::size_t editDistance(std::string_view a, std::string_view b);

/// The closest candidate if it is close enough to be a plausible typo, else empty.
std::string closestMatch(std::string_view word, const std::vector<std::string>& candidates);

/// " (did you mean 'x'?)" or "".
std::string didYouMean(std::string_view word, const std::vector<std::string>& candidates);

std::string join(const std::vector<std::string>& parts, std::string_view separator);

}  // namespace fovea
