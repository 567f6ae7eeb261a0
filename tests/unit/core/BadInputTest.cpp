// SPDX-License-Identifier: GPL-3.0-or-later
// Bad input: every error shape of case-workflow.md 1.7 and the other reader errors. Each case
// asserts the message, the line and the entry path, and prints the full message once so that
// the test log shows what a user sees. data/badInput/README.md is the catalogue of these
// messages (input -> message); this test checks that it is current. To rewrite it after changing
// a message, run:  ERA_WRITE_BADINPUT_CATALOGUE=1 unit_core --gtest_filter='BadInput*'
#include "core/Dictionary.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>

using namespace era;

namespace {

const std::string catalogueFile = std::string(ERA_TEST_DATA) + "/badInput/README.md";

const std::vector<std::string> writeControls = {"none",       "timeStep", "runTime", "adjustable",
                                                "adjustableRunTime", "clockTime", "cpuTime"};

struct BadCase {
    std::string name;
    std::string input;                              ///< text of system/controlDict (or shown input)
    std::function<void(const Dictionary&)> use;     ///< what the program does; null = reading fails
    std::string message;                            ///< the exact message
    int line;
    std::string entryPath;
    int endLine = 0;
    std::function<void()> run = nullptr;            ///< replaces read + use when set
    DictionaryReadOptions options = {};
};

/// Sets strict mode for a scope.
struct StrictScope {
    StrictScope() { setStrict(true); }
    ~StrictScope() { setStrict(false); }
};

const std::string knownUnits =
    "Known units (combine with * / ^, e.g. [kg/m^3], [mm^3/us^2]) are 28(A GPa J K MJ MPa Mbar N Pa W bar cd cm g "
    "kJ kPa kbar kg km m mg mm mol ms ns s um us), or a dimension set [kg m s K mol A cd] of 5 or 7 integers";

std::vector<BadCase> cases() {
    const std::string cd = "system/controlDict";
    std::vector<BadCase> c;
    c.push_back({"Wrong token type", "application sphSolve;\nendTime abc;\n",
                 [](const Dictionary& d) { d.get<Real>("endTime"); },
                 "Wrong token type - expected scalar value, found on line 2: word 'abc'", 2, cd + "/endTime"});
    c.push_back({"Missing entry", "application sphSolve;\nstartTime 0;\ndeltaT 1e-6;\n",
                 [](const Dictionary& d) { d.get<Real>("endTime"); },
                 "Entry 'endTime' not found in dictionary \"system/controlDict\"", 1, cd, 3});
    c.push_back({"Missing entry with a near key", "endTim 1;\n", [](const Dictionary& d) { d.get<Real>("endTime"); },
                 "Entry 'endTime' not found in dictionary \"system/controlDict\" (did you mean 'endTim'?)", 1, cd,
                 1});
    c.push_back({"Wrong word", "writeControl bogus;\n",
                 [](const Dictionary& d) { d.getWord("writeControl", writeControls); },
                 "bogus is not in enumeration: 7(adjustable adjustableRunTime clockTime cpuTime none runTime timeStep)",
                 1, cd + "/writeControl"});
    c.push_back({"Wrong word close to a valid one", "writeControl timestep;\n",
                 [](const Dictionary& d) { d.getWord("writeControl", writeControls); },
                 "timestep is not in enumeration: 7(adjustable adjustableRunTime clockTime cpuTime none runTime "
                 "timeStep) (did you mean 'timeStep'?)",
                 1, cd + "/writeControl"});
    c.push_back({"Unexpected EOF in a sub-dictionary", "functions\n{\n    probes { type probes;\n", nullptr,
                 "Unexpected EOF while reading dictionary entry: the sub-dictionary 'probes' opened on line 3 is "
                 "not closed with '}'",
                 4, cd + "/functions/probes"});
    c.push_back({"Stray closing brace", "a 1;\n}\n", nullptr, "Unexpected '}' while reading dictionary entry", 2, cd});
    c.push_back({"Unclosed parenthesis (ill defined entry)", "a 1;\nb (1 2 3;\nc 2;\n", nullptr,
                 "ill defined primitiveEntry starting at keyword 'b' on line 2 and ending at line 4 (1 unclosed '(' "
                 "or '{')",
                 4, cd + "/b"});
    c.push_back({"Missing ';' at the end of the file", "a 1;\nb 2", nullptr,
                 "ill defined primitiveEntry starting at keyword 'b' on line 2 and ending at line 2 (is the ';' at "
                 "the end missing?)",
                 2, cd + "/b"});
    c.push_back({"Missing ';' gluing two lines", "a 1\nb 2;\n", [](const Dictionary& d) { d.get<Real>("a"); },
                 "Entry 'a' has 2 excess tokens, starting on line 2 with word 'b' (is a ';' missing at the end of "
                 "line 1? Without it the next line is read as part of this entry)",
                 2, cd + "/a"});
    c.push_back({"Missing ';' before '}'", "sub\n{\n    x 1\n}\n", nullptr,
                 "ill defined primitiveEntry starting at keyword 'x' on line 3: unexpected '}' on line 4 (too many "
                 "closing '}': was a ';' forgotten?)",
                 4, cd + "/sub/x"});
    c.push_back({"Vector with two components", "v (0 0);\n",
                 [](const Dictionary& d) { d.getVector("v", Dimensions::velocity()); },
                 "Wrong token type - expected scalar value, found on line 1: punctuation ')'", 1, cd + "/v"});
    c.push_back({"Missing include file", "a 1;\n#include \"nofile\"\n", nullptr,
                 "Cannot open include file \"system/nofile\" while reading dictionary \"system/controlDict\"", 2, cd});
    {
        BadCase e{"Missing etc file", "#includeEtc \"caseDicts/none.cfg\"\n", nullptr,
                  "Cannot open etc file \"caseDicts/none.cfg\" while reading dictionary \"system/controlDict\" "
                  "(searched: /nonexistent/user, /nonexistent/etc)",
                  1, cd};
        e.options.etcDirs = {"/nonexistent/user", "/nonexistent/etc"};
        c.push_back(e);
    }
    c.push_back({"Unknown directive", "#foo bar\n", nullptr,
                 "Unknown directive #foo\nValid directives: 9(#else #endif #ifeq #include #includeEtc "
                 "#includeIfPresent #inputMode #remove #sinclude)",
                 1, cd});
    c.push_back({"#calc", "a 2;\nmass #calc \"$a*2\";\n", nullptr,
                 "#calc is not supported by eraSPH: OpenFOAM compiles it as C++ code at read time (it needs a "
                 "compiler and wmake, is slow, and refuses to run as root). Write the value itself, or refer to "
                 "another entry with $var",
                 2, cd + "/mass"});
    c.push_back({"#codeStream", "#codeStream\n{\n    code #{ os << 1; #};\n}\n", nullptr,
                 "#codeStream is not supported by eraSPH: OpenFOAM compiles it as C++ code at read time (it needs a "
                 "compiler and wmake, is slow, and refuses to run as root). Write the value itself, or refer to "
                 "another entry with $var",
                 1, cd});
    c.push_back({"#eval", "mass #eval \"2*3\";\n", nullptr,
                 "#eval is not supported by eraSPH: it evaluates an expression at read time, and eraSPH "
                 "dictionaries hold plain values. Write the value itself, or refer to another entry with $var",
                 1, cd + "/mass"});
    c.push_back({"#includeFunc", "functions\n{\n    #includeFunc probes\n}\n", nullptr,
                 "#includeFunc is not supported by eraSPH: it pulls an OpenFOAM function-object template from "
                 "OpenFOAM's etc/caseDicts/postProcessing. Write the function object's dictionary in full, or "
                 "#includeEtc one of eraSPH's etc/caseDicts files",
                 3, cd + "/functions"});
    c.push_back({"Undefined variable", "rho0 1000;\nrho $rho1;\n", nullptr,
                 "Illegal dictionary entry or environment variable name \"rho1\" (did you mean 'rho0'?)\nKnown "
                 "dictionary entries: 1(rho0)",
                 2, cd + "/rho"});
    c.push_back({"'$x;' with a primitive entry", "prim 1 2 3;\nsub { $prim; }\n", nullptr,
                 "'$prim;' inside a dictionary copies the entries of a dictionary, but 'prim' is a primitive entry "
                 "(write 'key $prim;' to use its value)",
                 2, cd + "/sub"});
    c.push_back({"Dictionary variable inside a value", "fluid { rho 1; }\nv (1 $fluid);\n", nullptr,
                 "'$fluid' names a dictionary, which can only be copied whole: write 'key $fluid;' or '$fluid;' "
                 "inside a dictionary",
                 2, cd + "/v"});
    c.push_back({"Bad unit", "velocity 5 [furlong/s];\n",
                 [](const Dictionary& d) { d.getScalar("velocity", Dimensions::velocity()); },
                 "Bad unit [furlong/s]: unknown unit 'furlong'.\n" + knownUnits, 1, cd + "/velocity"});
    c.push_back({"Dimension mismatch", "velocity 5 [mm];\n",
                 [](const Dictionary& d) { d.getScalar("velocity", Dimensions::velocity()); },
                 "Entry 'velocity' is given in [mm] of dimensions [0 1 0 0 0 0 0] (m), but dimensions "
                 "[0 1 -1 0 0 0 0] (m/s) are expected: give the value in a unit of those dimensions",
                 1, cd + "/velocity"});
    c.push_back({"Unit on a plain number", "maxCo 0.3 [m];\n", [](const Dictionary& d) { d.get<Real>("maxCo"); },
                 "Entry 'maxCo' is given in [m] of dimensions [0 1 0 0 0 0 0] (m), but a dimensionless number is "
                 "expected: write the value without a unit (or with a dimensionless one)",
                 1, cd + "/maxCo"});
    c.push_back({"Duplicate entry with #inputMode error", "#inputMode error\na 1;\na 2;\n", nullptr,
                 "duplicate entry: a (first given on line 2; #inputMode error forbids repeating it)", 3, cd + "/a"});
    c.push_back({"Bad #inputMode", "#inputMode replace\n", nullptr,
                 "replace is not in enumeration: 6(default error merge overwrite protect warn)", 1, cd});
    c.push_back({"#else without #ifeq", "a 1;\n#else\n", nullptr, "#else without #ifeq", 2, cd});
    c.push_back({"Missing #endif", "type solid;\n#ifeq $type fluid\nx 1;\n", nullptr,
                 "Missing #endif for the #ifeq on line 2", 2, cd});
    c.push_back({"Newline inside a string", "title \"first\nsecond\";\n", nullptr,
                 "found '\\n' while reading string \"first...\" (a line break in a string must be escaped with '\\')",
                 1, cd + "/title"});
    c.push_back({"Unterminated comment", "a 1;\n/* comment\nb 2;\n", nullptr,
                 "Unterminated /* comment starting on line 2", 2, cd});
    c.push_back({"Bad number", "a 1.2.3;\n", nullptr, "Bad number '1.2.3'", 1, cd + "/a"});
    c.push_back({"Unbalanced parenthesis in a word", "scheme div(phi,U;\n", nullptr,
                 "Missing 1 closing ')' in 'div(phi,U' (parentheses inside a word must balance)", 1,
                 cd + "/scheme"});
    c.push_back({"Value where a keyword should be", "(1 2 3);\n", nullptr,
                 "ill defined entry: expected a keyword, found punctuation '('", 1, cd});
    c.push_back({"Out of range", "maxCo 3;\n",
                 [](const Dictionary& d) { d.getScalarInRange("maxCo", Dimensions::none(), 0, 1); },
                 "Entry 'maxCo' = 3 is out of range [0, 1]", 1, cd + "/maxCo"});
    c.push_back({"Primitive where a sub-dictionary is expected", "functions 1;\n",
                 [](const Dictionary& d) { d.subDict("functions"); },
                 "Entry 'functions' in dictionary \"system/controlDict\" is not a sub-dictionary { ... }", 1,
                 cd + "/functions"});
    c.push_back({"Sub-dictionary where a value is expected", "endTime { value 1; }\n",
                 [](const Dictionary& d) { d.get<Real>("endTime"); },
                 "Entry 'endTime' is a dictionary, but a value is expected", 1, cd + "/endTime", 1});
    c.push_back({"Bad switch", "adjustTimeStep maybe;\n", [](const Dictionary& d) { d.getSwitch("adjustTimeStep"); },
                 "maybe is not a switch: expected one of on|off yes|no true|false y|n t|f none|any", 1,
                 cd + "/adjustTimeStep"});
    c.push_back({"List size mismatch", "ids 3(1 2);\n", [](const Dictionary& d) { d.get<std::vector<Real>>("ids"); },
                 "List announces 3 elements but holds 2 (list closed on line 1)", 1, cd + "/ids"});
    c.push_back({"Never-read keyword (strict mode)", "writeFormatt binary;\nwriteInterval 1;\n",
                 [](const Dictionary& d) {
                     d.getWordOrDefault("writeFormat", {"ascii", "binary"}, "ascii");
                     d.get<Real>("writeInterval");
                     StrictScope strict;
                     d.reportUnused();
                 },
                 "keyword 'writeFormatt' in system/controlDict is never read by sphSolve; did you mean "
                 "'writeFormat'? (strict mode: warnings are errors)",
                 1, cd + "/writeFormatt"});
    {
        BadCase e{"Missing FoamFile header (field file)", "3(1 2 3)\n", nullptr,
                  "problem while reading header: expected 'FoamFile { ... }' before the data, found number 3", 1,
                  "0/particles/rho"};
        e.run = [] {
            std::size_t offset;
            int line;
            Dictionary::readHeader("3(1 2 3)\n", "0/particles/rho", offset, line);
        };
        c.push_back(e);
    }
    {
        BadCase e{"Missing file", "(no file 0/U)", nullptr, "cannot find file \"/nonexistent/case/0/U\"", 0, ""};
        e.run = [] { Dictionary::readFile("/nonexistent/case/0/U"); };
        c.push_back(e);
    }
    return c;
}

class BadInput : public ::testing::Test {
protected:
    void SetUp() override {
        previousName_ = programName();
        setProgramName("sphSolve");
    }
    void TearDown() override { setProgramName(previousName_); }
    std::string previousName_;
};

/// The full printed message of a case (what a user sees), or a failure.
std::string runCase(const BadCase& c) {
    try {
        if (c.run) {
            c.run();
        } else {
            const Dictionary d = Dictionary::readString(c.input, "system/controlDict", c.options);
            if (c.use) c.use(d);
        }
    } catch (const Error& e) {
        EXPECT_EQ(e.message(), c.message) << c.name;
        EXPECT_EQ(e.where().line, c.line) << c.name;
        EXPECT_EQ(e.where().endLine, c.endLine) << c.name;
        EXPECT_EQ(e.where().entryPath, c.entryPath) << c.name;
        return e.what();
    }
    ADD_FAILURE() << c.name << ": no error";
    return {};
}

std::string catalogue(const std::vector<std::pair<BadCase, std::string>>& results) {
    std::ostringstream os;
    os << "# Catalogue of dictionary input errors\n\n"
       << "What eraSPH prints for bad dictionary input (each application prints the message to stderr and\n"
       << "exits with status 1). The input is the text of `system/controlDict` read from a case, unless\n"
       << "said otherwise. Generated by `tests/unit/core/BadInputTest.cpp`, which asserts every message,\n"
       << "line and entry path below; rewrite it with\n"
       << "`ERA_WRITE_BADINPUT_CATALOGUE=1 unit_core --gtest_filter='BadInput*'`.\n";
    for (const auto& [c, what] : results) {
        os << "\n## " << c.name << "\n\nInput:\n\n```\n" << c.input << (c.input.back() == '\n' ? "" : "\n") << "```\n\n";
        os << "Message:\n\n```\n" << what << "\n```\n";
    }
    return os.str();
}

TEST_F(BadInput, EveryCaseGivesItsMessageLineAndEntryPath) {
    std::vector<std::pair<BadCase, std::string>> results;
    for (const BadCase& c : cases()) {
        const std::string what = runCase(c);
        std::cout << "---- " << c.name << "\n" << what << "\n";
        results.emplace_back(c, what);
    }
    const std::string text = catalogue(results);
    if (std::getenv("ERA_WRITE_BADINPUT_CATALOGUE")) {
        std::ofstream(catalogueFile) << text;
        std::cout << "wrote " << catalogueFile << "\n";
    }
    std::ifstream is(catalogueFile);
    std::stringstream ss;
    ss << is.rdbuf();
    EXPECT_EQ(ss.str(), text) << catalogueFile
                              << " is out of date: rewrite it with ERA_WRITE_BADINPUT_CATALOGUE=1 (see the top of "
                                 "BadInputTest.cpp)";
}

TEST_F(BadInput, ErrorsNameTheIncludedFile) {
    // An error inside an included file names that file and its line, with the including entry path.
    const std::string dir = std::string(ERA_TEST_DATA) + "/badInput";
    try {
        Dictionary::readString("a 1;\nsub\n{\n    #include \"brokenFragment\"\n}\n", dir + "/controlDict");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.message(), "Unexpected '}' while reading dictionary entry");
        EXPECT_EQ(e.where().file, dir + "/brokenFragment");
        EXPECT_EQ(e.where().line, 3);
        EXPECT_EQ(e.where().entryPath, dir + "/controlDict/sub");
        std::cout << e.what() << "\n";
    }
}

}  // namespace
