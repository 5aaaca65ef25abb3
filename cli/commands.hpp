// commands.hpp - each subcommand registers itself on the app and returns the function to run.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace dt3::cli {

using Runner = std::function<int()>;  // returns the exit status

Runner add_generate(CLI::App& app);
Runner add_verify(CLI::App& app);
Runner add_triangulate(CLI::App& app);

// Makes SIGINT, SIGTERM and SIGHUP remove the temporaries of writes in progress before the
// process dies of the signal (interrupt.cpp). Call first in main, before any thread starts.
void install_interrupt_cleanup();

}  // namespace dt3::cli
