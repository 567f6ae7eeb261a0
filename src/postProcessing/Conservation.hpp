// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   `conservation`: the totals over all particles that the equations conserve,
///
///       mass M = sum m_i,  momentum P = sum m_i v_i,  kinetic K = sum m_i |v_i|^2 / 2,
///       internal U = sum m_i e_i,  total energy E = K + U,
///
///   written one row per sample to postProcessing/<name>/<startTime>/conservation.dat
///   (tab-separated, vectors padded to 3 components), with the relative change of E since the
///   first sample, (E - E_0) / E_0 (a restarted run keeps the E_0 of the run it continues). The sums are thread-count independent (fixed blocks). In a 2D
///   axisymmetric case m_i is a ring's mass: M and E are the 3D totals, P_z the axial momentum
///   (P_r has no meaning there). Without the field `e` (free motion), U = 0. Particles removed
///   at the domain box (physics/DomainBox.hpp) count with the totals they took away.
///
/// Usage
///   totals
///   {
///       type            conservation;
///       writeControl    timeStep;
///       writeInterval   10;
///   }

#include "postProcessing/FunctionObject.hpp"

#include <fstream>
#include <memory>
#include <vector>

namespace era {

template <int D>
class Conservation : public FunctionObject<D> {
public:
    Conservation(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context);

    /// M, P (D components), K, U.
    static std::vector<Real> totals(const ParticleStore<D>& store);

protected:
    void execute(const ParticleStore<D>& store, double time) override;
    void writeState(Dictionary& state) const override;
    void readState(const Dictionary& state) override;

private:
    std::unique_ptr<std::ofstream> file_;
    Real energy0_ = 0;
    bool haveEnergy0_ = false;  ///< E_0 taken (at the first sample, or restored on a restart)
};

}  // namespace era
