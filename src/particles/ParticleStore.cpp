// SPDX-License-Identifier: GPL-3.0-or-later
#include "particles/ParticleStore.hpp"

#include "core/Error.hpp"

#include <algorithm>

namespace era {

std::string fieldTypeName(FieldType type) {
    switch (type) {
        case FieldType::Scalar: return "scalar";
        case FieldType::Vector: return "vector";
        case FieldType::Tensor: return "tensor";
        case FieldType::Label: return "label";
    }
    return "unknown";
}

template <int D>
template <class T>
std::vector<T>& ParticleStore<D>::add(Storage<T>& storage, FieldType type, const std::string& name,
                                      const Dimensions& dims, bool write, const std::string& description) {
    for (const auto& info : infos_) {
        if (info.name != name) continue;
        if (info.type != type)
            throw Error(str() << "Field '" << name << "' is registered as " << fieldTypeName(info.type)
                              << " and requested as " << fieldTypeName(type));
        if (info.dims != dims)
            throw Error(str() << "Field '" << name << "' is registered with dimensions " << info.dims.toString()
                              << " and requested with " << dims.toString());
        return *find(storage, name);
    }
    infos_.push_back(FieldInfo{name, type, dims, write, description});
    storage.names.push_back(name);
    T zero;
    if constexpr (std::is_arithmetic_v<T>)
        zero = T(0);
    else
        zero = T::Zero();
    storage.arrays.push_back(std::make_unique<std::vector<T>>(static_cast<std::size_t>(size_), zero));
    return *storage.arrays.back();
}

template <int D>
template <class T>
std::vector<T>* ParticleStore<D>::find(const Storage<T>& storage, const std::string& name) const {
    for (std::size_t k = 0; k < storage.names.size(); ++k)
        if (storage.names[k] == name) return storage.arrays[k].get();
    return nullptr;
}

template <int D>
void ParticleStore<D>::missing(const std::string& name, FieldType type) const {
    std::vector<std::string> names;
    for (const auto& info : infos_) names.push_back(info.name + ":" + fieldTypeName(info.type));
    throw Error(str() << "No " << fieldTypeName(type) << " particle field '" << name
                      << "'; registered fields are " << joinChoices(names));
}

template <int D>
template <class F>
void ParticleStore<D>::forEachArray(F&& f) {
    for (auto& a : scalars_.arrays) f(*a, Real(0));
    for (auto& a : vectors_.arrays) f(*a, Vector(Vector::Zero()));
    for (auto& a : tensors_.arrays) f(*a, Tensor(Tensor::Zero()));
    for (auto& a : labels_.arrays) f(*a, Label(0));
}

template <int D>
std::vector<Real>& ParticleStore<D>::addScalarField(const std::string& name, const Dimensions& dims, bool write,
                                                    const std::string& description) {
    return add(scalars_, FieldType::Scalar, name, dims, write, description);
}
template <int D>
std::vector<typename ParticleStore<D>::Vector>& ParticleStore<D>::addVectorField(const std::string& name,
                                                                                  const Dimensions& dims, bool write,
                                                                                  const std::string& description) {
    return add(vectors_, FieldType::Vector, name, dims, write, description);
}
template <int D>
std::vector<typename ParticleStore<D>::Tensor>& ParticleStore<D>::addTensorField(const std::string& name,
                                                                                  const Dimensions& dims, bool write,
                                                                                  const std::string& description) {
    return add(tensors_, FieldType::Tensor, name, dims, write, description);
}
template <int D>
std::vector<typename ParticleStore<D>::Label>& ParticleStore<D>::addLabelField(const std::string& name, bool write,
                                                                                const std::string& description) {
    return add(labels_, FieldType::Label, name, Dimensions::none(), write, description);
}

template <int D>
bool ParticleStore<D>::has(const std::string& name) const {
    return std::any_of(infos_.begin(), infos_.end(), [&](const FieldInfo& i) { return i.name == name; });
}

template <int D>
const FieldInfo& ParticleStore<D>::info(const std::string& name) const {
    for (const auto& i : infos_)
        if (i.name == name) return i;
    std::vector<std::string> names;
    for (const auto& i : infos_) names.push_back(i.name);
    throw Error(str() << "No particle field '" << name << "'; registered fields are " << joinChoices(names));
}

#define ERA_STORE_ACCESSOR(Type, fn, storage, kind)                                     \
    template <int D>                                                                    \
    std::vector<Type>& ParticleStore<D>::fn(const std::string& name) {                  \
        if (auto* a = find(storage, name)) return *a;                                   \
        missing(name, kind);                                                            \
    }                                                                                   \
    template <int D>                                                                    \
    const std::vector<Type>& ParticleStore<D>::fn(const std::string& name) const {      \
        if (auto* a = find(storage, name)) return *a;                                   \
        missing(name, kind);                                                            \
    }
ERA_STORE_ACCESSOR(Real, scalar, scalars_, FieldType::Scalar)
ERA_STORE_ACCESSOR(typename ParticleStore<D>::Vector, vector, vectors_, FieldType::Vector)
ERA_STORE_ACCESSOR(typename ParticleStore<D>::Tensor, tensor, tensors_, FieldType::Tensor)
ERA_STORE_ACCESSOR(typename ParticleStore<D>::Label, label, labels_, FieldType::Label)
#undef ERA_STORE_ACCESSOR

template <int D>
Index ParticleStore<D>::addSet(const std::string& name, const std::string& material, Index count) {
    if (count < 0) throw Error(str() << "Particle set '" << name << "' with negative size " << count);
    if (findSet(name)) throw Error(str() << "Particle set '" << name << "' is defined twice");
    const Index begin = size_;
    size_ += count;
    forEachArray([&](auto& array, auto zero) { array.resize(static_cast<std::size_t>(size_), zero); });
    sets_.push_back(ParticleSet{name, material, begin, size_});
    return begin;
}

template <int D>
const ParticleSet* ParticleStore<D>::findSet(const std::string& name) const {
    for (const auto& s : sets_)
        if (s.name == name) return &s;
    return nullptr;
}

template <int D>
const ParticleSet& ParticleStore<D>::set(const std::string& name) const {
    if (const auto* s = findSet(name)) return *s;
    std::vector<std::string> names;
    for (const auto& s : sets_) names.push_back(s.name);
    std::string msg = "No particle set '" + name + "'";
    const std::string near = closestMatch(name, names);
    if (!near.empty()) msg += " (did you mean '" + near + "'?)";
    throw Error(msg + "; the sets are " + joinChoices(names));
}

template <int D>
std::size_t ParticleStore<D>::setOf(Index i) const {
    auto it = std::upper_bound(sets_.begin(), sets_.end(), i,
                               [](Index value, const ParticleSet& s) { return value < s.end; });
    if (it == sets_.end() || i < it->begin) throw Error(str() << "Particle index " << i << " is in no set");
    return static_cast<std::size_t>(it - sets_.begin());
}

template <int D>
void ParticleStore<D>::permute(const std::vector<Index>& perm) {
    if (static_cast<Index>(perm.size()) != size_)
        throw Error(str() << "Permutation of " << perm.size() << " entries for " << size_ << " particles");
    std::vector<char> seen(static_cast<std::size_t>(size_), 0);
    for (const auto& s : sets_)
        for (Index k = s.begin; k < s.end; ++k) {
            if (perm[k] < s.begin || perm[k] >= s.end)
                throw Error(str() << "Permutation moves particle " << perm[k] << " out of set '" << s.name << "'");
            if (seen[perm[k]]++) throw Error(str() << "Permutation takes particle " << perm[k] << " twice");
        }
    forEachArray([&](auto& array, auto) {
        auto copy = array;
        for (Index k = 0; k < size_; ++k) array[k] = copy[perm[k]];
    });
}

template <int D>
void ParticleStore<D>::remove(const std::vector<char>& flags) {
    if (static_cast<Index>(flags.size()) != size_)
        throw Error(str() << "Removal flags for " << flags.size() << " of " << size_ << " particles");
    std::vector<Index> keep;
    keep.reserve(size_);
    for (auto& s : sets_) {
        const Index newBegin = static_cast<Index>(keep.size());
        for (Index k = s.begin; k < s.end; ++k)
            if (!flags[k]) keep.push_back(k);
        s.begin = newBegin;
        s.end = static_cast<Index>(keep.size());
    }
    forEachArray([&](auto& array, auto) {
        for (std::size_t k = 0; k < keep.size(); ++k) array[k] = array[keep[k]];
        array.resize(keep.size());
    });
    size_ = static_cast<Index>(keep.size());
}

template <int D>
std::size_t ParticleStore<D>::bytesPerParticle() const {
    return scalars_.arrays.size() * sizeof(Real) + vectors_.arrays.size() * sizeof(Vector) +
           tensors_.arrays.size() * sizeof(Tensor) + labels_.arrays.size() * sizeof(Label);
}

template class ParticleStore<1>;
template class ParticleStore<2>;
template class ParticleStore<3>;

}  // namespace era
