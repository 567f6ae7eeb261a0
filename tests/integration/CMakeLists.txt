# SPDX-License-Identifier: GPL-3.0-or-later
# Integration tests drive the built utilities on temporary case directories outside the tree.
# One OpenMP thread per test: ctest runs two tests at once on the two cores, and oversubscribed
# OpenMP barriers are slow. Tests of threading set their own thread counts.
set(eraEnvironment "ERA_BUILD_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY};ERA_SOURCE_DIR=${PROJECT_SOURCE_DIR};OMP_NUM_THREADS=1")

# Every tutorial with a validation/validate script: copied outside the repository, run with its
# own Allrun, then validated (without the ParaView rendering, which ./Allrun does). A tutorial
# whose run takes more than a few minutes says so in validation/long (one line: its wall time);
# its test has the label `long`, which ./Alltest leaves out unless given --long.
file(GLOB tutorialValidations CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tutorials/*/*/validation/validate)
foreach(validate ${tutorialValidations})
    get_filename_component(validationDir ${validate} DIRECTORY)
    get_filename_component(tutorialDir ${validationDir} DIRECTORY)
    file(RELATIVE_PATH name ${PROJECT_SOURCE_DIR}/tutorials ${tutorialDir})
    string(REPLACE "/" "." name ${name})
    set(labels tutorial)
    set(timeout 900)
    if(EXISTS ${validationDir}/long)
        set(labels "tutorial;long")
        set(timeout 3600)
    endif()
    add_test(NAME tutorial.${name} COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/runTutorial ${tutorialDir})
    set_tests_properties(tutorial.${name} PROPERTIES LABELS "${labels}" ENVIRONMENT "${eraEnvironment}"
                         TIMEOUT ${timeout})
    # validation/cost (optional): the test's measured seconds, first on its line; ctest -j 2 starts
    # the costliest tests first, so that the longest one does not run alone at the end
    if(EXISTS ${validationDir}/cost)
        file(STRINGS ${validationDir}/cost costLine LIMIT_COUNT 1)
        string(REGEX MATCH "^[0-9]+" cost "${costLine}")
        set_tests_properties(tutorial.${name} PROPERTIES COST ${cost})
    endif()
endforeach()

add_test(NAME integration.utilities.commandLineAndBadInput
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/utilities/testUtilities.py)
set_tests_properties(integration.utilities.commandLineAndBadInput PROPERTIES
                     LABELS integration ENVIRONMENT "${eraEnvironment}" TIMEOUT 600)

# Exact restart with all physics on, kill -9 in a write, diagnosed instabilities (~15 s); the
# catalogue of bad input (~7 s); the thread choice in the log and the VTK compressions (~5 s)
foreach(name reliability badInputCatalogue threadsAndOutput)
    string(SUBSTRING ${name} 0 1 first)
    string(TOUPPER ${first} first)
    string(SUBSTRING ${name} 1 -1 rest)
    add_test(NAME integration.utilities.${name}
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/utilities/test${first}${rest}.py)
    set_tests_properties(integration.utilities.${name} PROPERTIES
                         LABELS integration ENVIRONMENT "${eraEnvironment}" TIMEOUT 600)
endforeach()

# Toro's left blast in a tube with free ends, to t = 0.012: the neighbour list's skin per pair and
# the star region against the exact Riemann solution (~5 s)
add_test(NAME integration.leftBlastFreeEnds
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/leftBlastFreeEnds/checkLeftBlast.py)
set_tests_properties(integration.leftBlastFreeEnds PROPERTIES
                     LABELS integration ENVIRONMENT "${eraEnvironment}" TIMEOUT 300)

# The performance benchmark runs (bench/performance -quick: every scene at 1e4 particles, 5 steps,
# once); its numbers are the docs' (docs/performance.md), not a test's.
add_test(NAME integration.bench.performanceRuns
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/bench/performance -quick -out ${CMAKE_CURRENT_BINARY_DIR}/benchPerformance)
set_tests_properties(integration.bench.performanceRuns PROPERTIES LABELS integration TIMEOUT 300
                     ENVIRONMENT "${eraEnvironment};PATH=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}:$ENV{PATH}")
