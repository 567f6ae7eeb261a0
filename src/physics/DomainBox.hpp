// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   The box a run's particles live in (`domain` in constant/sphProperties). At the start of each
///   step, particles whose position has left the box are removed from the run: a jet that leaves
///   through the far side of a target, fragments flying off, that the case no longer needs to
///   compute. The removals are logged at the solver's log lines (the count of each set since the
///   last one, and so far) and the totals the
///   removed particles take away (mass, momentum, kinetic and internal energy) are kept in the
///   store's ledger (ParticleStore::removedTotals), so that the conservation function object's
///   totals still include them. The ledger and the counts are written with each time directory
///   (uniform/removedParticles) and read back on restart. A particle with a non-finite position
///   is left alone: the solver's state check diagnoses it. Without a `domain` entry nothing is
///   removed. Boxes are inclusive (a particle on a face stays), components beyond the case
///   dimension are ignored.
///
/// Usage (constant/sphProperties)
///   domain { min (-0.03 -0.25 0) [m]; max (0.03 0.1 0) [m]; }

#include "core/Dictionary.hpp"
#include "particles/ParticleStore.hpp"

#include <filesystem>
#include <map>
#include <string>

namespace era {

template <int D>
class DomainBox {
public:
    using Vector = typename Dim<D>::Vector;

    /// The box of `domain` in sphProperties; inactive when the entry is absent.
    explicit DomainBox(const Dictionary& sphProperties);

    bool active() const { return active_; }

    /// Remove the particles outside the box. Returns how many.
    Index apply(ParticleStore<D>& store);
    /// The flags of the last apply() that removed particles (one per particle before it).
    const std::vector<char>& removed() const { return removed_; }

    /// The removals since the last report, as a log line (empty when none), counted by set:
    /// "Domain box: removed 12 particles since time 1e-05 (step 42): liner 2 (7 so far) ...".
    std::string report(const std::string& timeName, long long step);

    /// The ledger in timeDir/uniform/removedParticles (nothing when no particle was removed): the
    /// count removed from each set (`sets`) and the totals they took away (`totals`: mass, D
    /// momentum components, kinetic, internal energy).
    void write(const std::filesystem::path& timeDir, const ParticleStore<D>& store) const;
    /// The ledger of a start directory, into the store (none when the file is absent).
    void read(const std::filesystem::path& timeDir, ParticleStore<D>& store);

    /// Particles removed so far, by set.
    const std::map<std::string, long long>& removedBySet() const { return removedBySet_; }

private:
    bool active_ = false;
    Vector min_ = Vector::Zero(), max_ = Vector::Zero();
    std::map<std::string, long long> removedBySet_;
    std::vector<char> removed_;
    std::map<std::string, long long> pending_;  ///< removed since the last report
    std::string pendingSince_;                  ///< the time of the first removal since then
    long long pendingStep_ = 0;
};

}  // namespace era
