// Clean shutdown on SIGINT/SIGTERM: handlers only set a flag; loops poll it or wait on it.
// And the crash report: a fatal signal named with its thread before the process dies of it.
#pragma once
#include <chrono>
#include <string>

namespace bilateral::dds {

/// Installs SIGINT and SIGTERM handlers (idempotent).
void install_shutdown_handlers();
/// True once a termination signal arrived or request_shutdown() was called.
bool shutdown_requested();
void request_shutdown();
/// On a fatal signal (SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT): one line naming the signal and
/// the thread, and a backtrace on stderr, then the default action (exit status 128 + signal).
void install_crash_report();
/// Names the calling thread (at most 15 characters; threads it creates inherit the name).
void name_this_thread(const std::string& name);
/// Sleeps until shutdown is requested or the timeout passes; returns shutdown_requested().
bool wait_for_shutdown(std::chrono::milliseconds timeout);

}  // namespace bilateral::dds
