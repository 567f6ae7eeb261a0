// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/CommandLine.hpp"

#include "core/Error.hpp"
#include "core/Registry.hpp"

#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace po = boost::program_options;

namespace era {

CommandLine::CommandLine(std::string program, std::string description)
    : program_(std::move(program)), description_(std::move(description)), options_("Options") {
    options_.add_options()                                                                  //
        ("case", po::value<std::string>()->value_name("DIR"), "case directory (default: .)")  //
        ("help", "print this usage and exit")                                                //
        ("list", po::value<std::string>()->implicit_value("")->value_name("FAMILY"),
         "list the model families, or the keywords of FAMILY, and exit")  //
        ("strict", "treat warnings (e.g. unused dictionary keywords) as errors");
}

void CommandLine::addTimeSelection(bool noZero) {
    options_.add_options()                                                                           //
        ("time", po::value<std::string>()->value_name("RANGES"),
         "select times: '0.1:0.5', '0.1,0.2', ':0.3 0.5:', 'none'")  //
        ("latestTime", "select the latest time");
    if (noZero) options_.add_options()("noZero", "exclude the 0 directory");
}

void CommandLine::addFunctionObjectSwitch() {
    options_.add_options()("noFunctionObjects", "do not run the controlDict function objects");
}

void CommandLine::addSwitch(const std::string& name, const std::string& help) {
    options_.add_options()(name.c_str(), help.c_str());
}

void CommandLine::addOption(const std::string& name, const std::string& valueName, const std::string& help,
                            bool repeatable) {
    if (repeatable)
        options_.add_options()(name.c_str(), po::value<std::vector<std::string>>()->composing()->value_name(valueName),
                               help.c_str());
    else
        options_.add_options()(name.c_str(), po::value<std::string>()->value_name(valueName), help.c_str());
}

void CommandLine::printUsage(std::ostream& os) const {
    os << "Usage: " << program_ << " [OPTIONS]\n\n" << description_ << "\n\n";
    // Boost prints "--name"; our options are written with one dash.
    std::ostringstream text;
    text << options_;
    std::string s = text.str();
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s.compare(i, 3, " --") == 0) {
            out += " -";
            i += 2;
        } else {
            out += s[i];
        }
    }
    os << out << "\nOptions are written with one dash, as in OpenFOAM: -case DIR.\n";
}

void CommandLine::parse(int argc, char** argv) {
    setProgramName(program_);
    commandLine_.clear();
    for (int i = 0; i < argc; ++i) commandLine_ += (i ? " " : "") + std::string(argv[i]);

    const int style = (po::command_line_style::default_style | po::command_line_style::allow_long_disguise) &
                      ~po::command_line_style::allow_guessing;
    try {
        const po::positional_options_description noPositional;  // stray words are errors
        po::store(po::command_line_parser(argc, argv).options(options_).positional(noPositional).style(style).run(),
                  values_);
        po::notify(values_);
    } catch (const po::error& e) {
        std::string message = e.what();
        // Boost writes option names with two dashes; ours have one.
        for (std::size_t p; (p = message.find("'--")) != std::string::npos;) message.replace(p, 3, "'-");
        std::cerr << program_ << ": error: " << message << "\n\n";
        printUsage(std::cerr);
        std::exit(1);
    }

    if (found("help")) {
        printUsage(std::cout);
        std::exit(0);
    }
    if (found("list")) {
        const std::string family = value("list");
        const auto& index = RegistryIndex::instance();
        if (family.empty()) {
            std::cout << "Model families (list one with -list FAMILY):\n";
            for (const auto& f : index.families()) std::cout << "    " << f << "\n";
            std::exit(0);
        }
        const auto words = index.words(family);
        if (words.empty()) {
            std::cerr << program_ << ": error: unknown model family '" << family << "'; the families are "
                      << joinChoices(index.families()) << "\n";
            std::exit(1);
        }
        std::cout << "Valid " << family << " types:\n";
        for (const auto& w : words) std::cout << "    " << w << "\n";
        std::exit(0);
    }
    setStrict(found("strict"));
}

bool CommandLine::found(const std::string& name) const { return values_.count(name) > 0; }

std::string CommandLine::value(const std::string& name) const {
    if (!found(name)) return {};
    return values_[name].as<std::string>();
}

std::vector<std::string> CommandLine::values(const std::string& name) const {
    if (!found(name)) return {};
    return values_[name].as<std::vector<std::string>>();
}

std::filesystem::path CommandLine::caseDir() const {
    const std::string c = value("case");
    return std::filesystem::absolute(c.empty() ? std::filesystem::current_path() : std::filesystem::path(c))
        .lexically_normal();
}

void printHeader(std::ostream& os, const CommandLine& args) {
    const auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm local{};
    localtime_r(&now, &local);
    char host[256] = "unknown";
    gethostname(host, sizeof host);
    os << "/*---------------------------------------------------------------------------*\\\n"
       << "  eraSPH: smoothed particle hydrodynamics for impact and explosive problems\n"
       << "\\*---------------------------------------------------------------------------*/\n"
       << "Build  : eraSPH " << ERA_VERSION << "\n"
       << "Exec   : " << args.commandLine() << "\n"
       << "Date   : " << std::put_time(&local, "%b %d %Y") << "\n"
       << "Time   : " << std::put_time(&local, "%H:%M:%S") << "\n"
       << "Host   : " << host << "\n"
       << "PID    : " << getpid() << "\n"
       << "Case   : " << args.caseDir().string() << "\n"
       << "nProcs : 1\n"
       << "nThreads : " << omp_get_max_threads() << "\n"
       << "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n";
}

int runApplication(const std::string& program, const std::function<int()>& body) {
    setProgramName(program);
    try {
        return body();
    } catch (const Error& e) {
        std::cout.flush();
        std::cerr << "\n" << e.what() << "\n";
        return 1;
    } catch (const std::exception& e) {
        std::cout.flush();
        std::cerr << "\n" << program << ": internal error: " << e.what() << "\n";
        return 2;
    }
}

}  // namespace era
