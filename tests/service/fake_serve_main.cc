// `slopesph serve` with the fake contract and runner (fake_contract.h): the same serving code,
// options, signals and recovery, without the solver. The HTTP tests run against it.
#include <cstdio>
#include <stdexcept>

#include "server/command_line.h"
#include "server/service/serve_options.h"
#include "server/service/service_runtime.h"
#include "tests/service/fake_contract.h"

int main(int argc, char** argv) {
  using namespace slopesph::service;
  CLI::App fake_serve("slopesph serve with a fake solver", "fake_serve");
  ServeOptions options;
  add_serve_options(fake_serve, options);
  try {
    fake_serve.parse(argc, argv);
  } catch (const CLI::ParseError& stop) {
    return slopesph::cli::exit_after(fake_serve, stop);
  }
  try {
    static testing::FakeRunLog log;
    return run_service(options, testing::fake_contract(), testing::fake_runner(log));
  } catch (const std::exception& error) {
    std::fprintf(stderr, "fake_serve: %s\n", error.what());
    return 2;
  }
}
