// SPDX-License-Identifier: GPL-3.0-or-later
/// eraCaseSetup: fill the bodies of system/caseSetupDict with particles and write them as the
/// initial time directory 0/ (see caseSetup/ParticleGenerator.hpp for the dictionary).
///   eraCaseSetup [-case DIR] [-force] [-strict]

#include "common/OpenMPThreads.hpp"
#include "core/CommandLine.hpp"
#include "core/Dictionary.hpp"
#include "caseSetup/CaseRemap.hpp"
#include "caseSetup/ParticleGenerator.hpp"
#include "io/AtomicDirectory.hpp"
#include "io/CaseLayout.hpp"
#include "io/ParticleFieldIO.hpp"
#include "time/Time.hpp"

#include <iomanip>
#include <iostream>

namespace {

template <int D>
void setUp(const era::CaseLayout& layout, const era::Dictionary& setupDict, const era::Dictionary& controlDict) {
    // controlDict is read here only for the write format; its other entries are sphSolve's.
    std::vector<era::BodySummary> bodies;
    era::ParticleStore<D> store = era::generateParticles<D>(setupDict, &bodies);
    const std::string geometry = D == 2 ? setupDict.getWordOrDefault("geometry", {"planar", "axisymmetric"}, "planar")
                                        : std::string();
    std::vector<era::RemapSummary> remapped;
    if constexpr (D > 1) era::remapParticles<D>(setupDict, layout.root(), geometry == "axisymmetric", store, &remapped);
    else if (setupDict.found("remap"))
        throw era::Error("'remap' needs a 2D or 3D case", setupDict.where("remap"));

    std::cout << "Bodies:\n";
    for (const auto& b : bodies)
        std::cout << "    " << std::left << std::setw(16) << b.name << " " << std::setw(14) << b.material
                  << std::right << std::setw(10) << b.particles << " particles  dx " << b.dx << " m  mass " << b.mass
                  << " kg" << (D == 1 ? " per m^2" : D == 2 && geometry != "axisymmetric" ? " per m depth" : "") << "\n";
    if (!remapped.empty()) std::cout << "Remapped:\n";
    for (const auto& r : remapped)
        std::cout << "    " << std::left << std::setw(16) << r.name << " " << std::setw(14) << r.material << std::right
                  << std::setw(10) << r.particles << " particles  mass " << r.mass << " kg"
                  << (D == 2 && geometry != "axisymmetric" ? " per m depth" : "") << ", from " << r.sourceParticles
                  << " particles of " << r.source << " (mass " << r.sourceMass << " kg)\n";
    std::cout << "Total: " << store.size() << " particles, dimension " << D
              << (geometry.empty() ? "" : " (" + geometry + ")") << "\n";

    era::FieldWriteOptions options;
    const std::string format = controlDict.getWordOrDefault("writeFormat", {"ascii", "binary"}, "ascii");
    options.format = format == "binary" ? era::WriteFormat::binary : era::WriteFormat::ascii;
    // The initial state is written exactly whatever writePrecision says (a restart-grade 0/).
    options.precision = 17;
    options.location = "0";

    // Every keyword must have been read before anything is written (-strict fails here).
    controlDict.markAllUsed();
    setupDict.reportUnused();

    era::AtomicDirectory dir(layout.timePath("0"));
    era::writeParticleFields(dir.path(), store, options, geometry);
    era::TimeState state;
    state.value = 0;
    state.name = "0";
    state.index = 0;
    state.deltaT = controlDict.getScalar("deltaT", era::Dimensions::time());
    state.deltaT0 = state.deltaT;
    era::writeTimeState(dir.path(), state);
    dir.commit();
    std::cout << "Wrote " << layout.relative(layout.timePath("0")) << "/\n";
}

}  // namespace

int main(int argc, char** argv) {
    return era::runApplication("eraCaseSetup", [&] {
        era::CommandLine args("eraCaseSetup",
                              "Fill the bodies of system/caseSetupDict with particle lattices and write the initial "
                              "fields to the time directory 0/.\n\n" + era::threadHelp(false));
        args.addSwitch("force", "write 0/ even if the case already holds later time directories (results)");
        args.addTimeSelection();
        args.addFunctionObjectSwitch();
        args.parse(argc, argv);
        for (const char* option : {"time", "latestTime", "noZero", "noFunctionObjects"})
            if (args.found(option))
                throw era::Error(std::string("-") + option + " is not meaningful for eraCaseSetup: it writes the initial "
                                 "time 0/ from system/caseSetupDict and runs no function objects");
        era::printHeader(std::cout, args);
        std::cout << era::threadReport() << "\n\n";

        const era::CaseLayout layout(args.caseDir());
        era::DictionaryReadOptions read;
        read.caseDir = layout.root();
        const era::Dictionary controlDict = era::Dictionary::readFile(layout.system("controlDict"), read);
        const era::Dictionary setupDict = era::Dictionary::readFile(layout.system("caseSetupDict"), read);

        // New initial fields would no longer match the results already computed from the old ones.
        std::vector<std::string> results;
        for (const auto& t : layout.times())
            if (t.value != 0) results.push_back(t.name);
        if (!results.empty() && !args.found("force"))
            throw era::Error("the case holds results in time directories " + era::joinChoices(results) +
                             "; remove them (Allclean / cleanCase) or pass -force to write 0/ anyway");

        switch (era::caseDimension(setupDict)) {
            case 1: setUp<1>(layout, setupDict, controlDict); break;
            case 2: setUp<2>(layout, setupDict, controlDict); break;
            case 3: setUp<3>(layout, setupDict, controlDict); break;
        }
        std::cout << "\nEnd\n";
        return 0;
    });
}
