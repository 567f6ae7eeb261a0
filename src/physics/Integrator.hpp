// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Time integrators, chosen by `integrator` in `system/sphSchemes` through the `integrator`
///   registry. An integrator owns x, v and the acceleration dvdt, advances them and every field
///   declared in EvolvedFields by one step, calling `evaluate()` (all stages of all packages) as
///   its scheme requires.

#include "core/Dictionary.hpp"
#include "core/Registry.hpp"
#include "particles/ParticleStore.hpp"
#include "particles/EvolvedFields.hpp"
#include "core/ThreadShare.hpp"

#include <algorithm>
#include <functional>
#include <memory>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

namespace era {

/// The fields an integrator advances, x and v among them, as flat arrays of Reals (D per
/// particle for a vector, D*D for a tensor), each with its rate and one saved copy, so that a
/// step advances all of them in one parallel pass over the particles (`forEachBlock`: each thread
/// takes its block of particles through every field) instead of one pass and one parallel region
/// per field.
template <int D>
class EvolvedArrays {
public:
    struct Field {
        Real* value;
        const Real* rate;
        Real* saved;
        Index width;  ///< Reals per particle
    };

    /// The store's x, v, dvdt and the pairs of `evolved` (again every step: the store may have
    /// grown or re-sorted), with saved copies of n particles (of x too with `savePosition`).
    void bind(ParticleStore<D>& store, const EvolvedFields& evolved, bool savePosition = false) {
        const Index n = store.size();
        fields_.clear();
        std::size_t k = 0;
        auto add = [&](auto& field, const auto& rate, Index width) {
            if (saved_.size() <= k) saved_.emplace_back();
            saved_[k].resize(n * width);
            fields_.push_back({flat(field), flat(rate), saved_[k].data(), width});
            ++k;
        };
        add(store.vector("v"), store.vector("dvdt"), D);  // fields_[0]: v, the rate of x
        position_ = flat(store.vector("x"));
        for (const auto& p : evolved.scalars) add(store.scalar(p.field), store.scalar(p.rate), 1);
        for (const auto& p : evolved.vectors) add(store.vector(p.field), store.vector(p.rate), D);
        for (const auto& p : evolved.tensors) add(store.tensor(p.field), store.tensor(p.rate), D * D);
        if (savePosition) positionSaved_.resize(n * D);
    }

    /// Every evolved field, v first.
    const std::vector<Field>& fields() const { return fields_; }
    const Field& velocity() const { return fields_.front(); }
    Real* position() const { return position_; }
    Real* positionSaved() { return positionSaved_.data(); }  ///< bound with savePosition
    /// The evolved fields other than x and v.
    std::span<const Field> others() const { return std::span<const Field>(fields_).subspan(1); }

    /// f(begin, end) on each thread for its block [begin, end) of the n particles, in one parallel
    /// region (ThreadShare).
    template <class F>
    static void forEachBlock(Index n, F&& f) {
        forEachThread(n, [&] {
            const auto [begin, end] = threadShare(0, n);
            f(begin, end);
        });
    }

private:
    static_assert(sizeof(typename Dim<D>::Vector) == D * sizeof(Real) &&
                  sizeof(typename Dim<D>::Tensor) == D * D * sizeof(Real), "flat arrays of Reals");
    template <class T>
    static Real* flat(std::vector<T>& field) {
        if constexpr (std::is_same_v<T, Real>) return field.data();
        else return field.empty() ? nullptr : field.front().data();
    }
    template <class T>
    static const Real* flat(const std::vector<T>& field) {
        return flat(const_cast<std::vector<T>&>(field));
    }

    std::vector<Field> fields_;
    std::vector<std::vector<Real>> saved_;
    std::vector<Real> positionSaved_;
    Real* position_ = nullptr;
};

/// Zero dvdt and every rate field of `evolved`, as before each derivative evaluation, in one
/// parallel pass.
template <int D>
void zeroRates(ParticleStore<D>& store, const EvolvedFields& evolved) {
    if (store.size() == 0) return;
    std::vector<std::pair<Real*, Index>> rates;  // flat array, Reals per particle
    rates.emplace_back(store.vector("dvdt").data()->data(), D);
    for (const auto& p : evolved.scalars) rates.emplace_back(store.scalar(p.rate).data(), 1);
    for (const auto& p : evolved.vectors) rates.emplace_back(store.vector(p.rate).data()->data(), D);
    for (const auto& p : evolved.tensors) rates.emplace_back(store.tensor(p.rate).data()->data(), D * D);
    EvolvedArrays<D>::forEachBlock(store.size(), [&](Index begin, Index end) {
        for (const auto& [rate, width] : rates) std::fill(rate + begin * width, rate + end * width, Real(0));
    });
}

template <int D>
class Integrator {
public:
    using Registry = era::Registry<Integrator<D>, const Dictionary&>;
    static const char* familyName() { return "integrator"; }

    virtual ~Integrator() = default;
    static std::unique_ptr<Integrator> New(const Dictionary& sphSchemes);

    /// x, v, dvdt (dvdt is written with the fields so that a restart resumes exactly).
    virtual void registerFields(ParticleStore<D>& store, EvolvedFields& evolved);

    /// True when, after a step, the rate fields are the derivatives of the new state (so that
    /// rates read back on a restart can be used as they are); false for schemes that leave the
    /// rates of an intermediate stage.
    virtual bool leavesCurrentRates() const { return true; }

    /// Advance by dt. `ratesCurrent` says whether the rate fields hold the derivatives of the
    /// present state (true after a step, or after a restart that read them back).
    virtual void step(ParticleStore<D>& store, const EvolvedFields& evolved, double t, double dt,
                      const std::function<void(double)>& evaluate, bool& ratesCurrent) = 0;
};

}  // namespace era
