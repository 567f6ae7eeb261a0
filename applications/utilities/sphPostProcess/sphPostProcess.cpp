// SPDX-License-Identifier: GPL-3.0-or-later
/// sphPostProcess: run function objects on stored time directories.
///   sphPostProcess [-case DIR] [-func NAME ...] [-time RANGES | -latestTime] [-noZero]
/// NAME is an entry of controlDict/functions or a function-object type (`-func vtk`); without
/// -func every function object of controlDict/functions runs.

#include "common/OpenMPThreads.hpp"
#include "core/CommandLine.hpp"
#include "core/Dictionary.hpp"
#include "io/CaseLayout.hpp"
#include "io/ParticleFieldIO.hpp"
#include "postProcessing/FunctionObject.hpp"
#include "time/Time.hpp"

#include <filesystem>
#include <iostream>

namespace {

template <int D>
void process(const era::CaseLayout& layout, const std::vector<era::TimeDirectory>& times,
             const era::Dictionary& functions, int writePrecision) {
    era::FunctionObjectContext context;
    context.layout = &layout;
    context.startTimeName = times.front().name;
    context.writePrecision = writePrecision;
    context.postProcess = true;
    era::FunctionObjectList<D> list(&functions, context);
    functions.reportUnused();  // typos inside the function-object dictionaries

    for (const auto& t : times) {
        std::cout << "Time = " << t.name << "\n";
        const std::filesystem::path dir = layout.timePath(t.name);
        era::ParticleStore<D> store;
        era::readParticleFields(dir, store);
        long long index = 0;
        if (std::filesystem::exists(dir / "uniform" / "time")) index = era::readTimeState(dir).index;
        list.step(store, era::SampleTime{t.value, index, true});
        std::cout << "    " << store.size() << " particles\n";
    }
    list.end();
}

}  // namespace

int main(int argc, char** argv) {
    return era::runApplication("sphPostProcess", [&] {
        era::CommandLine args("sphPostProcess",
                              "Run function objects (probes, setAverage, vtk, ...) on the stored time directories of a "
                              "case.\n\n" + era::threadHelp(false));
        args.addTimeSelection();
        args.addFunctionObjectSwitch();
        args.addOption("func", "NAME", "function object to run: an entry of controlDict/functions or a type", true);
        args.addSwitch("overwrite", "replace postProcessing/<name>/<startTime> output that already exists");
        args.parse(argc, argv);
        era::printHeader(std::cout, args);
        std::cout << era::threadReport() << "\n\n";

        const era::CaseLayout layout(args.caseDir());
        era::DictionaryReadOptions read;
        read.caseDir = layout.root();
        const era::Dictionary controlDict = era::Dictionary::readFile(layout.system("controlDict"), read);
        controlDict.markAllUsed();  // the solver's settings; only `functions` matters here

        const era::Dictionary* defined =
            args.found("noFunctionObjects") ? nullptr : controlDict.findDict("functions");
        era::Dictionary functions("system/controlDict/functions", layout.system("controlDict").string());
        const auto requested = args.values("func");
        if (requested.empty()) {
            if (!defined || defined->dictKeys().empty())
                throw era::Error("nothing to do: system/controlDict has no functions; name one with -func NAME "
                                 "(-list functionObject shows the types)");
            functions = *defined;
        } else {
            for (const auto& name : requested) {
                if (defined && defined->isDict(name)) {
                    functions.set(name, defined->subDict(name));
                } else if (era::FunctionObject<3>::Registry::contains(name)) {
                    functions.addDict(name).set("type", name);
                } else {
                    std::vector<std::string> known = era::FunctionObject<3>::Registry::words();
                    if (defined)
                        for (const auto& k : defined->dictKeys()) known.push_back(k);
                    throw era::Error("-func " + name + ": no such entry in system/controlDict/functions and no such "
                                     "function-object type; choices are " + era::joinChoices(known));
                }
            }
        }

        const auto all = layout.times();
        const auto times = era::selectTimes(all, args.value("time"), args.found("latestTime"), args.found("noZero"));
        if (times.empty()) throw era::Error("no time directories selected in " + layout.root().string());

        // A run's function-object histories are sampled every few steps; rewriting them from the
        // stored times would lose that, so existing output is replaced only when asked.
        if (!args.found("overwrite")) {
            std::vector<std::string> existing;
            for (const auto& name : functions.dictKeys()) {
                const auto& fo = functions.subDict(name);
                if (fo.found("type") && fo.get<std::string>("type") == "vtk") continue;
                const auto dir = layout.postProcessing() / name / times.front().name;
                if (std::filesystem::exists(dir)) existing.push_back(layout.relative(dir));
            }
            if (!existing.empty())
                throw era::Error("function-object output exists already in " + era::joinChoices(existing) +
                                 "; pass -overwrite to replace it, or select other times");
        }

        const int precision = static_cast<int>(controlDict.getOrDefault<long long>("writePrecision", 6));
        switch (era::readParticleSetsInfo(layout.timePath(times.front().name)).dimension) {
            case 1: process<1>(layout, times, functions, precision); break;
            case 2: process<2>(layout, times, functions, precision); break;
            case 3: process<3>(layout, times, functions, precision); break;
            default: throw era::Error("bad dimension in " + layout.relative(layout.timePath(times.front().name)));
        }
        std::cout << "\nEnd\n";
        return 0;
    });
}
