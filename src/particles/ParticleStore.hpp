// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Structure-of-arrays storage of all particles of a run, with a field registry. A field exists
///   only because a package (or the solver core) asked for it with `add*Field`; asking twice for
///   the same name and type returns the same array. Particle sets (one per body / material) are
///   contiguous index ranges [begin, end) of the one store, in the order they were added.
///
///   Standard labels (architecture guide section 5): x v m rho e p cs h S epsP lambda, and the
///   label field `id` (index of the particle at set-up, kept through re-sorting).
///
/// Usage
///   ParticleStore<2> store;
///   store.addVectorField("x", Dimensions::length());
///   auto& rho = store.addScalarField("rho", Dimensions::density());
///   Index first = store.addSet("plate", "steel4340", 1000);   // appends 1000 particles
///   for (Index i = set.begin; i < set.end; ++i) ...

#include "core/Types.hpp"
#include "core/Units.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace era {

enum class FieldType { Scalar, Vector, Tensor, Label };

/// "scalar", "vector", "tensor", "label"
std::string fieldTypeName(FieldType type);

struct FieldInfo {
    std::string name;
    FieldType type = FieldType::Scalar;
    Dimensions dims;
    bool write = true;    ///< written to time directories and VTK output
    std::string description;
};

struct ParticleSet {
    std::string name;      ///< e.g. "liner", "upperPlate"
    std::string material;  ///< material keyword, e.g. "copper"
    Index begin = 0;
    Index end = 0;
    Index size() const { return end - begin; }
};

template <int D>
class ParticleStore {
public:
    using Vector = typename Dim<D>::Vector;
    using Tensor = typename Dim<D>::Tensor;
    using Label = std::int64_t;
    static constexpr int dim = D;

    Index size() const { return size_; }

    // ---- Field registry ---------------------------------------------------------------------
    std::vector<Real>& addScalarField(const std::string& name, const Dimensions& dims, bool write = true,
                                      const std::string& description = {});
    std::vector<Vector>& addVectorField(const std::string& name, const Dimensions& dims, bool write = true,
                                        const std::string& description = {});
    std::vector<Tensor>& addTensorField(const std::string& name, const Dimensions& dims, bool write = true,
                                        const std::string& description = {});
    std::vector<Label>& addLabelField(const std::string& name, bool write = true,
                                      const std::string& description = {});

    bool has(const std::string& name) const;
    const FieldInfo& info(const std::string& name) const;  ///< Error if absent
    const std::vector<FieldInfo>& fields() const { return infos_; }

    /// Access by name; Error naming the field, the requested type and the registered fields if absent.
    std::vector<Real>& scalar(const std::string& name);
    const std::vector<Real>& scalar(const std::string& name) const;
    std::vector<Vector>& vector(const std::string& name);
    const std::vector<Vector>& vector(const std::string& name) const;
    std::vector<Tensor>& tensor(const std::string& name);
    const std::vector<Tensor>& tensor(const std::string& name) const;
    std::vector<Label>& label(const std::string& name);
    const std::vector<Label>& label(const std::string& name) const;

    // ---- Particle sets ----------------------------------------------------------------------
    /// Append `count` particles as a new set (fields are extended with zeros). Returns its begin.
    Index addSet(const std::string& name, const std::string& material, Index count);
    const std::vector<ParticleSet>& sets() const { return sets_; }
    const ParticleSet& set(const std::string& name) const;  ///< Error listing the sets if absent
    const ParticleSet* findSet(const std::string& name) const;
    /// Index of the set holding particle i.
    std::size_t setOf(Index i) const;

    /// Reorder every field by one permutation: new[k] = old[perm[k]]. The permutation must map
    /// each set's range onto itself (checked), so sets stay contiguous.
    void permute(const std::vector<Index>& perm);

    /// Remove the particles flagged true (compacting each set in place; sets may become empty).
    void remove(const std::vector<char>& flags);

    /// Bytes of field storage per particle (for the memory report).
    std::size_t bytesPerParticle() const;

    /// The totals (M, P (D components), K, U: the layout of the conservation function object)
    /// of particles removed from the run (physics/DomainBox.hpp); empty when none was.
    std::vector<Real>& removedTotals() { return removedTotals_; }
    const std::vector<Real>& removedTotals() const { return removedTotals_; }

private:
    template <class T>
    struct Storage {
        std::vector<std::string> names;
        std::vector<std::unique_ptr<std::vector<T>>> arrays;
    };

    template <class T>
    std::vector<T>& add(Storage<T>& storage, FieldType type, const std::string& name, const Dimensions& dims,
                        bool write, const std::string& description);
    template <class T>
    std::vector<T>* find(const Storage<T>& storage, const std::string& name) const;
    [[noreturn]] void missing(const std::string& name, FieldType type) const;
    template <class F>
    void forEachArray(F&& f);

    Index size_ = 0;
    std::vector<FieldInfo> infos_;
    std::vector<ParticleSet> sets_;
    Storage<Real> scalars_;
    Storage<Vector> vectors_;
    Storage<Tensor> tensors_;
    Storage<Label> labels_;
    std::vector<Real> removedTotals_;
};

extern template class ParticleStore<1>;
extern template class ParticleStore<2>;
extern template class ParticleStore<3>;

}  // namespace era
