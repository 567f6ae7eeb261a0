// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   The fields a time integrator advances and the rate fields that hold their time derivatives,
///   declared by the packages that need them: the density package declares (rho, drhodt), the
///   energy package (e, dedt). Positions and velocities (x by v, v by dvdt) belong to the
///   integrator itself. Rate fields are zeroed before every derivative evaluation and summed into
///   by every package that contributes.

#include <algorithm>
#include <string>
#include <vector>

namespace era {

struct EvolvedFields {
    struct Pair {
        std::string field;
        std::string rate;
    };
    std::vector<Pair> scalars;  ///< scalar field advanced by a scalar rate field
    std::vector<Pair> vectors;  ///< vector field advanced by a vector rate field (besides v)
    std::vector<Pair> tensors;  ///< tensor field advanced by a tensor rate field (deviatoric stress)

    void addScalar(const std::string& field, const std::string& rate) { add(scalars, field, rate); }
    void addVector(const std::string& field, const std::string& rate) { add(vectors, field, rate); }
    void addTensor(const std::string& field, const std::string& rate) { add(tensors, field, rate); }

private:
    static void add(std::vector<Pair>& list, const std::string& field, const std::string& rate) {
        if (std::none_of(list.begin(), list.end(), [&](const Pair& p) { return p.field == field; }))
            list.push_back({field, rate});
    }
};

}  // namespace era
