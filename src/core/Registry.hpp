// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Run-time selection of models by keyword, in the manner of OpenFOAM's run-time selection
///   tables. A model family (a base class) owns one `Registry<Base, Args...>`; each implementation
///   registers a factory under its keyword from its own .cpp:
///
///       ERA_REGISTER(FunctionObject, Probes, "probes");   // in Probes.cpp
///
///   `Registry<Base>::create(word, where, args...)` builds one, or fails with the sorted list of
///   valid words. All families are listed by name for `-list FAMILY`.
///
///   Templated bases (one per dimension) register per D with the same keyword.

#include "Error.hpp"

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace era {

/// Names of all families and their keywords, for `-list`.
class RegistryIndex {
public:
    static RegistryIndex& instance();
    void add(const std::string& family, const std::string& word);
    std::vector<std::string> families() const;
    std::vector<std::string> words(const std::string& family) const;  ///< empty if unknown family

private:
    std::map<std::string, std::vector<std::string>> families_;
};

template <class Base, class... Args>
class Registry {
public:
    using BaseType = Base;
    using Factory = std::function<std::unique_ptr<Base>(Args...)>;

    static bool add(const std::string& word, Factory factory) {
        table()[word] = std::move(factory);
        RegistryIndex::instance().add(Base::familyName(), word);
        return true;
    }

    static bool contains(const std::string& word) { return table().count(word) > 0; }

    static std::vector<std::string> words() {
        std::vector<std::string> w;
        for (const auto& [k, f] : table()) w.push_back(k);
        return w;
    }

    /// Build the model registered as `word`; on an unknown word, an Error at `where` listing the
    /// valid words of the family.
    static std::unique_ptr<Base> create(const std::string& word, const SourceLocation& where, Args... args) {
        auto it = table().find(word);
        if (it == table().end()) {
            std::string msg = "Unknown " + std::string(Base::familyName()) + " '" + word + "'";
            const std::string near = closestMatch(word, words());
            if (!near.empty()) msg += " (did you mean '" + near + "'?)";
            msg += "\nValid " + std::string(Base::familyName()) + " types are " + joinChoices(words());
            throw Error(msg, where);
        }
        return it->second(std::forward<Args>(args)...);
    }

private:
    static std::map<std::string, Factory>& table() {
        static std::map<std::string, Factory> t;
        return t;
    }
};

}  // namespace era

#define ERA_REGISTRY_CONCAT_(a, b) a##b
#define ERA_REGISTRY_CONCAT(a, b) ERA_REGISTRY_CONCAT_(a, b)

/// Register `Derived` (constructible from the family's Args) under `word` in `Base`'s registry.
/// Use at namespace scope in the implementation's .cpp. `Base` may be a template instance, e.g.
/// `FunctionObject<2>`; pass it in parentheses if it contains a comma.
#define ERA_REGISTER(RegistryType, Derived, word)                                                       \
    namespace {                                                                                         \
    [[maybe_unused]] const bool ERA_REGISTRY_CONCAT(eraRegistered_, __COUNTER__) = RegistryType::add(      \
        word, [](auto&&... args) -> std::unique_ptr<typename RegistryType::BaseType> {                 \
            return std::make_unique<Derived>(std::forward<decltype(args)>(args)...);                    \
        });                                                                                             \
    }

/// Register a class template for D = 1, 2, 3 in the registries of a templated family:
/// `ERA_REGISTER_DIMS(Package, Gravity, "gravity")` registers Gravity<D> in Package<D>::Registry.
#define ERA_REGISTER_DIMS(Family, Derived, word)          \
    ERA_REGISTER(Family<1>::Registry, Derived<1>, word)   \
    ERA_REGISTER(Family<2>::Registry, Derived<2>, word)   \
    ERA_REGISTER(Family<3>::Registry, Derived<3>, word)
