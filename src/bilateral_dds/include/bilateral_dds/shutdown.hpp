// Clean shutdown on SIGINT/SIGTERM: handlers only set a flag; loops poll it or wait on it.
#pragma once
#include <chrono>

namespace bilateral::dds {

/// Installs SIGINT and SIGTERM handlers (idempotent).
void install_shutdown_handlers();
/// True once a termination signal arrived or request_shutdown() was called.
bool shutdown_requested();
void request_shutdown();
/// Sleeps until shutdown is requested or the timeout passes; returns shutdown_requested().
bool wait_for_shutdown(std::chrono::milliseconds timeout);

}  // namespace bilateral::dds
