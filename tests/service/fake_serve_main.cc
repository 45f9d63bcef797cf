// `slopesph serve` with the fake contract and runner (fake_contract.h): the same serving code,
// options, signals and recovery, without the solver. The HTTP tests run against it.
#include <cstdio>
#include <stdexcept>

#include "server/service/serve_options.h"
#include "server/service/service_runtime.h"
#include "tests/service/fake_contract.h"

int main(int argc, char** argv) {
  using namespace slopesph::service;
  try {
    const ServeOptions options = parse_serve_options({argv + 1, argv + argc});
    static testing::FakeRunLog log;
    return run_service(options, testing::fake_contract(), testing::fake_runner(log));
  } catch (const std::exception& error) {
    std::fprintf(stderr, "fake_serve: %s\n", error.what());
    return 2;
  }
}
