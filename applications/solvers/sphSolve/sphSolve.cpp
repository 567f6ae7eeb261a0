// SPDX-License-Identifier: GPL-3.0-or-later
/// sphSolve: run the SPH solver on a case (see physics/Solver.hpp for the dictionaries it reads).
///   sphSolve [-case DIR] [-latestTime | -time T] [-noFunctionObjects] [-strict]

#include "common/OpenMPThreads.hpp"
#include "core/CommandLine.hpp"
#include "physics/Solver.hpp"

#include <iostream>

int main(int argc, char** argv) {
    return era::runApplication("sphSolve", [&] {
        era::CommandLine args("sphSolve", "Solve the SPH equations of the packages a case declares, from its start "
                                          "time to its end time, writing time directories and VTK output.\n\n" +
                                              era::threadHelp(true));
        args.addTimeSelection(false);  // -time T / -latestTime: the time to start from
        args.addFunctionObjectSwitch();
        args.parse(argc, argv);
        era::printHeader(std::cout, args);

        era::SolverCase sphCase(args);
        long long particles = 0;
        for (const auto& set : sphCase.startInfo.sets) particles += set.size();
        std::cout << era::chooseThreads(particles) << "\n";
        switch (sphCase.startInfo.dimension) {
            case 1: return era::Solver<1>(sphCase, std::cout).run();
            case 2: return era::Solver<2>(sphCase, std::cout).run();
            case 3: return era::Solver<3>(sphCase, std::cout).run();
        }
        throw era::Error("unsupported dimension " + std::to_string(sphCase.startInfo.dimension));
    });
}
