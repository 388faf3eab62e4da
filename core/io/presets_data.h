#pragma once
#include <string>
#include <utility>
#include <vector>

namespace rrr::detail {
//! (name, JSON text) of each preset in resources/robots, in menu order.
const std::vector<std::pair<std::string, std::string>>& presetTexts();
}  // namespace rrr::detail
