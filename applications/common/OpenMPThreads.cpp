// SPDX-License-Identifier: GPL-3.0-or-later
#include "common/OpenMPThreads.hpp"

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>

namespace era {

namespace {

/// Set, beside OMP_WAIT_POLICY, when the wait policy is eraSPH's default rather than the user's.
constexpr const char* defaultMarker = "ERA_OMP_WAIT_POLICY_DEFAULT";

bool inEnvironment(char** envp, const char* name) {
    const std::size_t n = std::strlen(name);
    for (char** e = envp; e != nullptr && *e != nullptr; ++e)
        if (std::strncmp(*e, name, n) == 0 && (*e)[n] == '=') return true;
    return false;
}

/// The `.preinit_array` entry: before any shared library's constructor (libgomp's reads the
/// wait policy), execute this program again with OMP_WAIT_POLICY=passive unless the environment
/// chooses the policy. Plain C only: libstdc++ is not initialised yet.
void passiveWaitingByDefault(int, char** argv, char** envp) {
    if (inEnvironment(envp, "OMP_WAIT_POLICY") || inEnvironment(envp, "GOMP_SPINCOUNT") ||
        inEnvironment(envp, defaultMarker))
        return;
    std::size_t n = 0;
    while (envp != nullptr && envp[n] != nullptr) ++n;
    auto** env = static_cast<char**>(std::malloc((n + 3) * sizeof(char*)));
    if (env == nullptr) return;
    std::copy(envp, envp + n, env);
    env[n] = const_cast<char*>("OMP_WAIT_POLICY=passive");
    env[n + 1] = const_cast<char*>("ERA_OMP_WAIT_POLICY_DEFAULT=1");
    env[n + 2] = nullptr;
    ::execve("/proc/self/exe", argv, env);
    std::free(env);  // the exec failed: the run goes on with libgomp's default, and says so
}

[[gnu::used, gnu::section(".preinit_array")]] void (*preinitEntry)(int, char**, char**) = passiveWaitingByDefault;

std::string variable(const char* name) {
    const char* value = std::getenv(name);
    return value == nullptr ? std::string() : std::string(value);
}

std::string waitReport() {
    const std::string policy = variable("OMP_WAIT_POLICY"), spin = variable("GOMP_SPINCOUNT");
    if (!variable(defaultMarker).empty() && policy == "passive" && spin.empty())
        return "a waiting thread sleeps (OMP_WAIT_POLICY=passive, eraSPH's default)";
    if (policy.empty() && spin.empty())
        return "a waiting thread spins first (libgomp's default: eraSPH could not set OMP_WAIT_POLICY=passive)";
    std::string set;
    if (!policy.empty()) set += "OMP_WAIT_POLICY=" + policy;
    if (!spin.empty()) set += (set.empty() ? "" : " ") + std::string("GOMP_SPINCOUNT=") + spin;
    return "waiting as the environment sets it (" + set + ")";
}

std::string countReport(int threads, const std::string& why) {
    return "Threads: " + std::to_string(threads) + " (" + why + "); " + waitReport();
}

}  // namespace

std::string chooseThreads(long long particles) {
    const std::string fixed = variable("OMP_NUM_THREADS");
    if (!fixed.empty()) return countReport(omp_get_max_threads(), "OMP_NUM_THREADS=" + fixed);
    const int cores = omp_get_max_threads();
    const long long bySize = std::max(1LL, particles / particlesPerThread);
    const int threads = static_cast<int>(std::min<long long>(cores, bySize));
    if (threads == cores) return countReport(threads, "one a core; OMP_NUM_THREADS sets the count");
    omp_set_num_threads(threads);
    return countReport(threads, std::to_string(particles) + " particles, one thread per " +
                                    std::to_string(particlesPerThread) + ", of " + std::to_string(cores) +
                                    " cores; OMP_NUM_THREADS sets the count");
}

std::string threadReport() {
    const std::string fixed = variable("OMP_NUM_THREADS");
    return countReport(omp_get_max_threads(),
                       fixed.empty() ? "one a core; OMP_NUM_THREADS sets the count" : "OMP_NUM_THREADS=" + fixed);
}

std::string threadHelp(bool bySize) {
    std::string s = "Threads: OpenMP, OMP_NUM_THREADS of them when set, else one a core";
    if (bySize)
        s += ", but no more than one per " + std::to_string(particlesPerThread) +
             " particles (a case of fewer than " + std::to_string(2 * particlesPerThread) + " runs on one)";
    s += ". A waiting thread sleeps (OMP_WAIT_POLICY=passive) unless OMP_WAIT_POLICY or GOMP_SPINCOUNT is set: "
         "libgomp's spinning is faster for small cases on an idle machine and many times slower when another "
         "process keeps a core busy. The log's 'Threads:' line gives the choice.";
    return s;
}

}  // namespace era
