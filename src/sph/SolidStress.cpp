// SPDX-License-Identifier: GPL-3.0-or-later
#include "sph/SolidStress.hpp"

#include "core/ThreadShare.hpp"
#include "sph/TensilePart.hpp"

#include <algorithm>
#include <cmath>

namespace era {

namespace {

/// cs = sqrt(c^2 + 4/3 G/rho), the longitudinal wave speed (a loop the compiler vectorises).
void longitudinalSpeed(Real* __restrict c, const Real* __restrict rho, const Real* __restrict g, Index begin,
                       Index end) {
    for (Index i = begin; i < end; ++i) c[i] = std::sqrt(c[i] * c[i] + (4.0 / 3.0) * g[i] / rho[i]);
}

/// R = -epsilon T(sigma) / rho^2, sigma = S - p I (TensilePart).
template <class Tensor>
void setArtificialStress(Tensor* __restrict R, const Tensor* __restrict S, const Real* __restrict p,
                      const Real* __restrict rho, Real epsilon, Index begin, Index end) {
    constexpr int D = Tensor::RowsAtCompileTime;
    if (epsilon == 0) {
        std::fill(R + begin, R + end, Tensor::Zero());
        return;
    }
    for (Index i = begin; i < end; ++i) {
        Tensor sigma = S[i];
        sigma.diagonal().array() -= p[i];
        R[i] = (-epsilon / (rho[i] * rho[i])) * tensilePart<D>(sigma);
    }
}

}  // namespace

template <int D>
bool SolidStress<D>::declared(const Dictionary& materials) {
    for (const auto& key : materials.dictKeys()) {
        const Dictionary& m = materials.subDict(key);
        if (m.found("strength") && m.get<std::string>("strength") != "none") return true;
    }
    return false;
}

template <int D>
SolidStress<D>::SolidStress(const Dictionary& materials, bool axisymmetric)
    : materials_(materials), axisymmetric_(axisymmetric) {
    for (const auto& key : materials.dictKeys()) {
        const Dictionary& m = materials.subDict(key);
        if (m.found("artificialStress")) artificialStress_ = true;
        if (m.found("failure") && m.get<std::string>("failure") != "none") failure_ = true;
    }
}

template <int D>
void SolidStress<D>::registerFields(ParticleStore<D>& store, EvolvedFields& evolved) {
    store.addTensorField("S", Dimensions::pressure(), true, "deviatoric stress");
    store.addTensorField("dSdt", Dimensions::make(1, -1, -3), true, "rate of deviatoric stress (Jaumann)");
    evolved.addTensor("S", "dSdt");
    store.addScalarField("epsP", Dimensions::none(), true, "equivalent plastic strain");
    store.addScalarField("epsDot", Dimensions::rate(), true, "equivalent strain rate sqrt(2/3 D':D')");
    store.addScalarField("vonMises", Dimensions::pressure(), true, "von Mises stress sqrt(3 J2)");
    if (D < 3)
        store.addScalarField("Szz", Dimensions::pressure(), true,
                             D == 1 ? "out-of-plane deviatoric stress S_yy = S_zz = -S_xx/2"
                                    : "out-of-plane deviatoric stress -(S_xx + S_yy): plane-strain S_zz, r-z hoop S_thth");
    if (failure_) store.addScalarField("damage", Dimensions::none(), true, "damage (1: failed)");
    if (artificialStress_)
        store.addTensorField("artificialStress", Dimensions::make(-1, 5, -2), false,
                             "artificial stress R (Monaghan 2000), per unit density squared");
}

template <int D>
void SolidStress<D>::initialise(const ParticleStore<D>& store) {
    for (const auto& set : store.sets()) {
        const Dictionary& m = materials_.subDict(set.material);
        strength_.push_back(StrengthModel::New(m));
        failureModel_.push_back(FailureModel::New(m));
        Real epsilon = 0, n = 0;
        if (const Dictionary* a = m.findDict("artificialStress")) {
            epsilon = a->getScalarOrDefault("epsilon", Dimensions::none(), 0.3);
            n = a->getScalarOrDefault("n", Dimensions::none(), 4);
            if (!(epsilon >= 0 && epsilon < 1)) throw Error("artificialStress epsilon must be in [0, 1)", a->where("epsilon"));
            if (!(n > 0)) throw Error("artificialStress n must be > 0", a->where("n"));
        } else if (m.found("artificialStress")) {
            throw Error("artificialStress must be a dictionary { epsilon 0.3; n 4; }", m.where("artificialStress"));
        }
        epsilon_.push_back(epsilon);
        exponent_.push_back(n);
    }
}

template <int D>
Real SolidStress<D>::outOfPlane(const Tensor& S) {
    if constexpr (D == 3) return 0;
    else if constexpr (D == 2) return -S.trace();
    else return -0.5 * S(0, 0);
}

template <int D>
Real SolidStress<D>::vonMises(const Tensor& S) {
    Real ss = S.squaredNorm();
    const Real s3 = outOfPlane(S);
    if constexpr (D == 2) ss += s3 * s3;
    if constexpr (D == 1) ss += 2 * s3 * s3;
    return std::sqrt(1.5 * ss);
}

template <int D>
void SolidStress<D>::afterEquationOfState(ParticleStore<D>& store) const {
    auto& p = store.scalar("p");
    auto& c = store.scalar("cs");
    const auto& rho = store.scalar("rho");
    const auto& S = store.tensor("S");
    const Real* damage = failure_ ? store.scalar("damage").data() : nullptr;
    Tensor* R = artificialStress_ ? store.tensor("artificialStress").data() : nullptr;
    const auto& e = store.scalar("e");
    shear_.resize(store.size());
    // one parallel region; each thread takes its share of each set: G (the model's loop on the
    // share where G varies), the failed particles' pressure, cs, R
    forEachThread(store.size(), [&] {
        for (std::size_t k = 0; k < store.sets().size(); ++k) {
            const auto [begin, end] = threadShare(store.sets()[k].begin, store.sets()[k].end);
            const StrengthModel& model = *strength_[k];
            if (model.shearModulusVaries())
                model.shearModulus(begin, end, rho.data(), p.data(), e.data(), shear_.data());
            else std::fill(shear_.begin() + begin, shear_.begin() + end, model.shearModulus());
            if (damage)
                for (Index i = begin; i < end; ++i)
                    if (damage[i] >= 1) p[i] = std::max<Real>(p[i], 0);
            longitudinalSpeed(c.data(), rho.data(), shear_.data(), begin, end);
            if (R) setArtificialStress(R, S.data(), p.data(), rho.data(), epsilon_[k], begin, end);
        }
    });
}

template <int D>
void SolidStress<D>::referenceKernel(const ParticleStore<D>& store, const std::vector<Real>& pairMass,
                                     const Kernel<D>& kernel, std::vector<Real>& out) const {
    const auto& rho = store.scalar("rho");
    const auto& h = store.scalar("h");
    const Index n = store.size();
    out.resize(n);
#pragma omp parallel for schedule(static) if (n > 4096)
    for (Index i = 0; i < n; ++i) out[i] = kernel.W(spacing(pairMass[i] / rho[i]), h[i]);
}

template <int D>
void SolidStress<D>::endStep(ParticleStore<D>& store) const {
    auto& S = store.tensor("S");
    auto& epsP = store.scalar("epsP");
    auto& vm = store.scalar("vonMises");
    const auto& epsDot = store.scalar("epsDot");
    const auto& e = store.scalar("e");
    const auto& p = store.scalar("p");
    const auto& rho = store.scalar("rho");
    Real* damage = failure_ ? store.scalar("damage").data() : nullptr;
    Real* outOfPlaneStress = D < 3 ? store.scalar("Szz").data() : nullptr;
    const Index n = store.size();
    yield_.resize(n);
    dEpsP_.resize(n);
    shear_.resize(n);  // G of a model whose G varies (the constant otherwise)
    // one parallel region; each thread takes its share of each set in blocks that stay in cache:
    // the model's sigma_y (and G) of the block, the return mapping, the damage, S_33
    forEachThread(n, [&] {
        for (std::size_t k = 0; k < store.sets().size(); ++k) {
            const StrengthModel& model = *strength_[k];
            const FailureModel& failure = *failureModel_[k];
            const bool varies = model.shearModulusVaries();
            const bool failing = damage && failure.active();
            const Real g0 = model.shearModulus();
            const auto [first, last] = threadShare(store.sets()[k].begin, store.sets()[k].end);
            for (Index begin = first; begin < last; begin += cacheBlock) {
                const Index end = std::min(last, begin + cacheBlock);
                model.yieldStress(begin, end, epsP.data(), epsDot.data(), e.data(), rho.data(), p.data(),
                                  yield_.data());
                if (varies) model.shearModulus(begin, end, rho.data(), p.data(), e.data(), shear_.data());
                for (Index i = begin; i < end; ++i) {
                    const Real g = varies ? shear_[i] : g0;
                    dEpsP_[i] = 0;
                    if (g == 0 || (damage && damage[i] >= 1)) {
                        S[i].setZero();
                        vm[i] = 0;
                        continue;
                    }
                    const Real trial = vonMises(S[i]);
                    if (trial > yield_[i]) {
                        S[i] *= yield_[i] / trial;
                        dEpsP_[i] = (trial - yield_[i]) / (3 * g);
                        epsP[i] += dEpsP_[i];
                        vm[i] = yield_[i];
                    } else {
                        vm[i] = trial;
                    }
                }
                if (failing) {
                    failure.accumulate(begin, end, p.data(), vm.data(), dEpsP_.data(), epsDot.data(), e.data(),
                                       damage);
                    for (Index i = begin; i < end; ++i)
                        if (damage[i] >= 1) {
                            S[i].setZero();
                            vm[i] = 0;
                        }
                }
                if (outOfPlaneStress)
                    for (Index i = begin; i < end; ++i) outOfPlaneStress[i] = outOfPlane(S[i]);
            }
        }
    });
}

template class SolidStress<1>;
template class SolidStress<2>;
template class SolidStress<3>;

}  // namespace era
