// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   `setAverage`: mass-weighted averages of particle fields over one particle set,
///
///       <f> = sum_i m_i f_i / sum_i m_i     (i over the set's particles, m the field "m"),
///
///   plus the set's total mass sum_i m_i and its particle count, written one row per sample to
///   postProcessing/<name>/<startTime>/setAverage.dat (tab-separated, like OpenFOAM's .dat files):
///
///       # setAverage of set plate: mass-weighted sum(m f)/sum(m)
///       # Time	v_x	v_y	v_z	rho	mass	count
///       1e-06	412.5	-3.1	0	7850.2	0.125	800
///
///   Vector fields give three columns `<f>_x <f>_y <f>_z` (padded to 3D with zeros); numbers in
///   general format with writePrecision digits. An empty set (or one of zero mass) writes `nan`
///   averages. Rows are flushed as written. The sums are taken over fixed blocks of particles and
///   the blocks added in order, so the result does not depend on the number of OpenMP threads.
///   Typical use: plate-velocity histories (Gurney, flyer plates). An optional `region` box
///   restricts each sample to the set's particles inside it then (the middle of a plate, away
///   from its ends); `count` is then the number inside.
///
/// Usage
///   plate
///   {
///       type            setAverage;
///       set             plate;
///       fields          (v rho);        // scalar or vector fields
///       region          { min (-0.01 -1 0) [m]; max (0.01 1 0) [m]; }   // optional
///       writeControl    runTime;
///       writeInterval   1e-7;
///   }

#include "postProcessing/FunctionObject.hpp"

#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace era {

/// An axis-aligned box (components beyond the case dimension ignored).
struct BoundingBox3 {
    Vector3 min = Vector3::Zero(), max = Vector3::Zero();
};

template <int D>
class SetAverage : public FunctionObject<D> {
public:
    SetAverage(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context);

    const std::string& setName() const { return setName_; }

    /// The averages of `fields` over `set` (vectors as D components each), then sum(m), then the
    /// count: the numbers of one output row after the time.
    static std::vector<Real> average(const ParticleStore<D>& store, const ParticleSet& set,
                                     const std::vector<std::string>& fields, const BoundingBox3* region = nullptr);

protected:
    void prepare(const ParticleStore<D>& store) override;
    void execute(const ParticleStore<D>& store, double time) override;

private:
    std::string setName_;
    SourceLocation setWhere_;
    std::vector<std::string> fieldNames_;
    std::vector<FieldType> fieldTypes_;
    SourceLocation fieldsWhere_;
    std::unique_ptr<std::ofstream> file_;
    std::optional<BoundingBox3> region_;
};

}  // namespace era
