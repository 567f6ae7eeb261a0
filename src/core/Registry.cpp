// SPDX-License-Identifier: GPL-3.0-or-later
#include "Registry.hpp"

#include <algorithm>

namespace era {

RegistryIndex& RegistryIndex::instance() {
    static RegistryIndex index;
    return index;
}

void RegistryIndex::add(const std::string& family, const std::string& word) {
    auto& w = families_[family];
    if (std::find(w.begin(), w.end(), word) == w.end()) {
        w.push_back(word);
        std::sort(w.begin(), w.end());
    }
}

std::vector<std::string> RegistryIndex::families() const {
    std::vector<std::string> f;
    for (const auto& [k, v] : families_) f.push_back(k);
    return f;
}

std::vector<std::string> RegistryIndex::words(const std::string& family) const {
    auto it = families_.find(family);
    return it == families_.end() ? std::vector<std::string>{} : it->second;
}

}  // namespace era
