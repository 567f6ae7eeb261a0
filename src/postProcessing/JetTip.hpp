// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   `jetTip`: the head of a jet, one row per sample in postProcessing/<name>/<startTime>/jetTip.dat:
///   the head's position along the jet axis, its velocity along the axis, the fastest axial
///   velocity in the sets, and the count of the particles that make up the jet.
///
///   The axis is the line through `origin` along `direction`. The jet is the particles of `sets`
///   within `radius` of the axis moving forward faster than `minimumSpeed`. The head is the
///   foremost particle of the jet that is not a stray: one with at least `minimumNeighbours`
///   other jet particles within 2 h of it (a particle shed ahead of the jet, alone, does not
///   count). Its position is that particle's axial coordinate (from `origin`), its velocity the
///   mean axial velocity of the jet particles within 2 h of it (itself included). The residual
///   velocity of a jet after a target is the head velocity once it has left the target.
///   A sample without a head (no jet yet) writes `nan`.
///
/// Usage
///   jet
///   {
///       type              jetTip;
///       sets              (chargeLiner);
///       origin            (0 0 0) [m];      // a point of the axis (default the origin)
///       direction         (0 1 0);          // the jet's direction (made unit)
///       radius            5 [mm];           // the jet: within this of the axis (default: any)
///       minimumSpeed      1000 [m/s];       // ... and faster than this forward (default 0)
///       minimumNeighbours 2;                // the head is not a stray (default 2)
///       writeControl      runTime;
///       writeInterval     0.5e-6;
///   }

#include "postProcessing/FunctionObject.hpp"

#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace era {

/// The head of a jet at one sample (JetTip::measure).
struct JetHead {
    bool found = false;
    Real position = 0;  ///< along the axis, from the origin
    Real velocity = 0;  ///< mean axial velocity within 2 h of the head
    Real fastest = 0;   ///< fastest axial velocity of the jet particles
    Index count = 0;    ///< jet particles
};

template <int D>
class JetTip : public FunctionObject<D> {
public:
    using Vector = typename Dim<D>::Vector;

    JetTip(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context);

    JetHead measure(const ParticleStore<D>& store) const;

protected:
    void prepare(const ParticleStore<D>& store) override;
    void execute(const ParticleStore<D>& store, double time) override;

private:
    std::vector<std::string> sets_;
    SourceLocation setsWhere_;
    Vector origin_ = Vector::Zero(), direction_ = Vector::Zero();
    Real radius_ = great, minimumSpeed_ = 0;
    long long minimumNeighbours_ = 2;
    std::unique_ptr<std::ofstream> file_;
};

}  // namespace era
