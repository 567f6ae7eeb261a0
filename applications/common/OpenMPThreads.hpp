// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   How the utilities choose their OpenMP threads, and how a waiting thread waits.
///
///   Waiting. libgomp lets a thread that reaches a barrier first spin for about 3 ms
///   (GOMP_SPINCOUNT 300000) before it sleeps. When another process keeps a core busy, the
///   spinning thread holds its core while the thread it waits for queues behind that process for
///   a time slice, at every barrier of the step. Unless the environment sets OMP_WAIT_POLICY or
///   GOMP_SPINCOUNT, every utility therefore runs with OMP_WAIT_POLICY=passive (a waiting thread
///   sleeps at once; the OpenMP 5.2 specification, section 6.7). libgomp reads these variables
///   once, in its constructor, and has no call to change them later (nor has the OpenMP API), so
///   the program adds the variable and executes itself again (/proc/self/exe) from its
///   `.preinit_array` entry, which the dynamic loader runs before the constructor of any shared
///   library (System V ABI, "Initialization and Termination Functions"; glibc's _dl_init): the
///   second start repeats the dynamic loading only. If that exec fails, the run goes on with
///   libgomp's spinning and the log says so.
///
///   Count. OMP_NUM_THREADS when set; otherwise one thread a core (the OpenMP default), but
///   sphSolve uses no more threads than one per `particlesPerThread` particles of the case: with
///   waiting threads that sleep, a second thread made smaller cases slower even on a quiet
///   machine (README.md, "Threads", has the measurements).
///
/// Usage
///   std::cout << era::chooseThreads(particles) << "\n";   // sphSolve, after reading the case
///   std::cout << era::threadReport() << "\n";             // the other utilities

#include <string>

namespace era {

/// Below this many particles a thread, sphSolve uses fewer threads (when OMP_NUM_THREADS is unset).
inline constexpr long long particlesPerThread = 1000;

/// Set the thread count for a case of `particles` particles (unless OMP_NUM_THREADS is set) and
/// return the log line that says which count and wait policy the run uses, and why.
std::string chooseThreads(long long particles);

/// The log line of the thread count and wait policy, without choosing a count.
std::string threadReport();

/// The `-help` paragraph: how the thread count is chosen and set.
std::string threadHelp(bool bySize);

}  // namespace era
