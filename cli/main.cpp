// dt3 - exact parallel 3D Delaunay triangulation, command-line front end.
// Errors: one line on stderr, exit status = dt3::ErrorCode (docs/exit-codes.md).
#include <cstdio>
#include <exception>
#include <new>
#include <stdexcept>

#include "commands.hpp"
#include "dt3/error.hpp"

int main(int argc, char** argv) {
  dt3::cli::install_interrupt_cleanup();
  CLI::App app{"dt3: exact parallel 3D Delaunay triangulation"};
  app.require_subcommand(1);
  dt3::cli::Runner generate = dt3::cli::add_generate(app);
  dt3::cli::Runner verify = dt3::cli::add_verify(app);
  dt3::cli::Runner triangulate = dt3::cli::add_triangulate(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "dt3: %s (see dt3 --help)\n", e.what());
    return static_cast<int>(dt3::ErrorCode::kUsage);
  }
  try {
    if (app.got_subcommand("generate")) return generate();
    if (app.got_subcommand("verify")) return verify();
    if (app.got_subcommand("triangulate")) return triangulate();
  } catch (const dt3::Error& e) {
    std::fprintf(stderr, "dt3: %s\n", e.what());
    return e.exit_code();
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr,
                 "dt3: out of memory (an allocation failed): try fewer points or more memory\n");
    return static_cast<int>(dt3::ErrorCode::kResources);
  } catch (const std::length_error& e) {
    std::fprintf(stderr, "dt3: out of memory: a size beyond what can be allocated (%s)\n",
                 e.what());
    return static_cast<int>(dt3::ErrorCode::kResources);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dt3: internal error: %s\n", e.what());
    return static_cast<int>(dt3::ErrorCode::kInternal);
  }
  return static_cast<int>(dt3::ErrorCode::kUsage);
}
